// What the opt-in models of docs/models/ share: the same contract as Detector (caller-owned workspace, no heap and no
// exceptions in step(), layer maps), the paper's FFI and the decision stage of lgmd/core/decision.hpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "lgmd/core/decision.hpp"
#include "lgmd/core/error.hpp"
#include "lgmd/core/frame_view.hpp"
#include "lgmd/core/params.hpp"
#include "lgmd/core/record.hpp"

namespace lgmd {

namespace detail {
/// One tap of a sparse kernel: out(x, y) += weight * in(x + dx, y + dy) (core/src/models/convolution.hpp).
struct Tap {
  int dx = 0;
  int dy = 0;
  float weight = 0.0f;
};
/// A D-LGMD kernel over the 7 x 7 in separable form (docs/models/dlgmd.md, "Choices"): out(x, y) = sum over the
/// rows d = 0..3 with mask[d] != 0 of v[d] * (H_d(x, y - d) + H_d(x, y + d)) (d = 0: H_0(x, y) once), where
/// H_d(x, y) = sum over the j = 3..0 in mask[d] (bit j) of h[j] * (in(x - j, y) + in(x + j, y)) (j = 0: in(x, y)
/// once), each sum in that order (from the outermost column in); cells outside the frame are 0.
struct SeparableKernel {
  float h[4] = {};
  float v[4] = {};
  std::uint8_t mask[4] = {};
};
}  // namespace detail

/// Which implementation of a model's step() a detector runs. `fast` (the default, what Detector runs) streams rows
/// through padded planes in loops built for the CPU's vector unit; `reference` is the plain scalar loops the fast
/// path is tested against (tests/core/model_fast_path_test.cpp). Each model's page says where they may differ.
enum class ModelPath : std::uint8_t { fast = 0, reference };

/// The layer maps a model shows (docs/models/): what each holds is on the model's page.
enum class ModelLayer : std::uint8_t { p = 0, i, s, ce, g };
inline constexpr int kModelLayerCount = 5;

/// The part every model has: luminance history, the paper's FFI (mean |P_{f-1}|), the decision state and the layer
/// maps, in the first floats of the workspace. A model derives from it and adds its own layers after them.
class ModelBase {
 public:
  /// Floats of workspace this part takes for frames of `size`.
  static std::size_t base_floats(Size size);

  [[nodiscard]] const Params& params() const { return params_; }
  [[nodiscard]] Size size() const { return size_; }
  /// Frames processed since construction or reset().
  [[nodiscard]] std::uint32_t frames() const { return frame_index_; }
  /// The layer map `layer` of the last step (all zero before the first).
  [[nodiscard]] MapView map(ModelLayer layer) const { return MapView{maps_[static_cast<int>(layer)], size_}; }

  /// Replaces the parameters (live tuning); history is kept. Rejects invalid parameters and a change of model.
  Expected<bool> set_params(const Params& params);

 protected:
  /// Checks the size, the parameters (which must select `model`) and the workspace (`need` floats); binds the base
  /// part and returns the floats that follow it for the model's own state.
  Expected<float*> bind(Size size, const Params& params, Model model, std::span<float> workspace, std::size_t need,
                        ModelPath path);
  void reset_base();
  /// Checks a frame for step(): its data and its size.
  [[nodiscard]] Expected<bool> check_frame(const FrameView& frame) const;
  /// Reads L_f into the luminance map and P_f = L_f - L_{f-1} into map(p) (0 on frame 0); returns F_f, the paper's
  /// FFI: mean |P_{f-1}|.
  double read_frame(const FrameView& frame);
  /// Fills the decision fields of a record whose K, kappa and ffi are set, and counts the frame.
  Record finish(Record record);
  [[nodiscard]] std::size_t cells() const {
    return static_cast<std::size_t>(size_.width) * static_cast<std::size_t>(size_.height);
  }
  float* layer(ModelLayer layer) { return maps_[static_cast<int>(layer)]; }

  Params params_{};
  Size size_{};
  ModelPath path_ = ModelPath::fast;
  float* start_ = nullptr;      // the workspace's first float (the planes below swap)
  float* luma_ = nullptr;       // L_{f-1}, then L_f
  float* luma_prev_ = nullptr;  // L_{f-1} once read_frame() has run
  float* maps_[kModelLayerCount] = {};
  double p_abs_mean_ = 0.0;  // mean |P_f| of the last frame: the next frame's FFI
  std::uint32_t frame_index_ = 0;
  DecisionState decision_{};
};

}  // namespace lgmd
