// The LGMD collision-detection network of Zhao et al. (2018), float reference path (docs/model.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "lgmd/core/decision.hpp"
#include "lgmd/core/error.hpp"
#include "lgmd/core/frame_view.hpp"
#include "lgmd/core/models/dlgmd_detector.hpp"
#include "lgmd/core/models/horn_detector.hpp"
#include "lgmd/core/models/lplc2_detector.hpp"
#include "lgmd/core/models/onoff_detector.hpp"
#include "lgmd/core/params.hpp"
#include "lgmd/core/record.hpp"

namespace lgmd {

/// Smallest accepted frame side (the 5 x 5 inhibition kernel must fit).
inline constexpr int kMinFrameSide = 5;
/// Largest accepted frame side; bounds the workspace a bad header can ask for.
inline constexpr int kMaxFrameSide = 8192;

/// How long the pixels of a frame given to Detector::step stay valid and unchanged.
enum class FrameLifetime {
  until_return,     ///< only during the call: the detector keeps a copy of the frame for the next step
  until_next_step,  ///< until the next step() returns: the detector reads L_{f-1} there instead of a copy
};

/// The detector for frames of one size. It keeps no heap memory of its own: the caller supplies
/// a workspace of workspace_floats(size, params) floats (a static array on a microcontroller, a vector
/// on a host) that must outlive the detector. step() allocates nothing and never throws.
/// With model = paper (the default) its records are bit-identical to ReferenceDetector's (reference_detector.hpp);
/// step() streams rows through small buffers and does not write the layer maps (see below). With another model
/// (docs/models/) it runs that model's detector (OnOffDetector, DlgmdDetector, HornDetector, Lplc2Detector) in the same
/// workspace.
class Detector {
 public:
  /// Floats of workspace needed for frames of `size` with the model params.model selects (paper: about 7.5 maps
  /// of width * height; a step touches about 2.5 of them, the rest holds the layer maps when they are asked for).
  static std::size_t workspace_floats(Size size, const Params& params = Params{});

  /// The build of step()'s fast path this CPU runs: "x86-64-v4" (hand-written AVX-512 kernels), "x86-64-v3"
  /// (AVX2) or "x86-64", picked when the program loads on x86-64 Linux; the build's own elsewhere ("portable"
  /// off x86-64). The records are the same bits with every one.
  static const char* instruction_set();

  /// Checks the size and the parameters, then builds a detector in its reset state.
  static Expected<Detector> create(Size size, const Params& params, std::span<float> workspace);

  Detector() = default;

  /// Runs one frame through the network. Fails only if the frame's size differs from the
  /// detector's or its data is null. With FrameLifetime::until_next_step the caller promises that the
  /// frame's pixels stay valid and unchanged until the next step() returns (as a memory-mapped file's or
  /// a sequence held in memory do): the next step then reads L_{f-1} from them, and this one copies nothing.
  /// The records are the same bits either way. Frames with pixel_stride != 1 are copied regardless.
  Expected<Record> step(const FrameView& frame, FrameLifetime lifetime = FrameLifetime::until_return);

  /// Forgets all history: the next frame is frame 0 again.
  void reset();

  /// Replaces the parameters (live tuning); history is kept. Rejects invalid parameters and a change of model.
  Expected<bool> set_params(const Params& params);

  [[nodiscard]] const Params& params() const { return params_; }
  [[nodiscard]] Size size() const { return size_; }
  /// Frames processed since construction or reset().
  [[nodiscard]] std::uint32_t frames() const;

  // Layer maps of the last step, for visualisation (all zero before the first step). The first
  // access after a step computes all of them from the kept frames with the reference layers, so
  // these const accessors write the workspace: do not call them from two threads at once.
  // The other models' maps are their own (each model's page says what they hold).
  [[nodiscard]] MapView p() const { return map(kP); }    ///< P_f = L_f - L_{f-1}
  [[nodiscard]] MapView i() const { return map(kI); }    ///< I_f, from P_{f-1}
  [[nodiscard]] MapView s() const { return map(kS); }    ///< S_f
  [[nodiscard]] MapView ce() const { return map(kCe); }  ///< Ce_f
  [[nodiscard]] MapView g() const { return map(kG); }    ///< G_f before the T_de threshold

 private:
  enum MapIndex : int { kP = 0, kPPrev, kI, kS, kCe, kG, kMapCount };

  [[nodiscard]] MapView map(int index) const {
    if (params_.model != Model::paper) {
      return model_map(index);
    }
    if (!maps_current_) {
      materialise_maps();
    }
    return MapView{maps_[index], size_};
  }
  // Fills the P..G maps for the last step (they double as step()'s scratch until then).
  void materialise_maps() const;
  [[nodiscard]] MapView model_map(int index) const;

  // The detector of the other models; only the one params_.model names is created.
  OnOffDetector onoff_;
  DlgmdDetector dlgmd_;
  HornDetector horn_;
  Lplc2Detector lplc2_;

  Params params_{};
  Size size_{};
  float* maps_[kMapCount] = {};
  // L_{f-1} and the plane for L_f, 8-bit with zero padding (fast_pass.hpp's layout), and likewise P_{f-1}
  // and the plane for P_f, 16-bit.
  std::uint8_t* luma_[2] = {};
  FrameView kept_{};  // L_{f-1} where the caller keeps it (FrameLifetime::until_next_step); else null, luma_[0]
  std::int16_t* p_planes_[2] = {};
  std::uint64_t abs_p_sum_ = 0;  // sum |P_{f-1}| for the next step's FFI
  float* product_ = nullptr;     // S * Ce of the last step, padded; holds the G map after map accessors
  void* ranges_ = nullptr;       // pass 1's row ranges of the product plane
  void* scratch_ = nullptr;      // pass 1's band buffers; holds the maps P..Ce after map accessors
  std::uint32_t frame_index_ = 0;
  DecisionState decision_{};
  mutable bool maps_current_ = true;
};

}  // namespace lgmd
