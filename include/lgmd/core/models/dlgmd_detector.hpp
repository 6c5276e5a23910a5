// The LGMD with spatial-temporal distributed presynaptic connections (Zhao, Wang, Bellotto, Hu, Peng, Yue, IEEE TNNLS
// 34(5), 2023), model = "dlgmd". Equations and choices: docs/models/dlgmd.md.
#pragma once

#include "lgmd/core/models/model_detector.hpp"

namespace lgmd {

/// The D-LGMD. Layer maps: p = P_f (signed), i = I_f, s = S_f, ce = Ce_f, g = G~_f, all in 0-1 luminance units
/// except p.
class DlgmdDetector : public ModelBase {
 public:
  /// Floats of workspace needed for frames of `size` (about 13 maps of width * height at 640 x 480, 23 at 99 x 72).
  static std::size_t workspace_floats(Size size);
  /// Checks the size and the parameters (model dlgmd), then builds a detector in its reset state that runs `path`
  /// (docs/models/dlgmd.md says how the two differ).
  static Expected<DlgmdDetector> create(Size size, const Params& params, std::span<float> workspace,
                                        ModelPath path = ModelPath::fast);

  DlgmdDetector() = default;
  /// Runs one frame through the network. Fails only if the frame's size differs or its data is null.
  Expected<Record> step(const FrameView& frame);
  /// Forgets all history: the next frame is frame 0 again.
  void reset();
  /// Replaces the parameters (live tuning) and rebuilds the kernels from them; history is kept.
  Expected<bool> set_params(const Params& params);

 private:
  void make_kernels();
  Expected<Record> step_reference(const FrameView& frame);
  Expected<Record> step_fast(const FrameView& frame);

  // |P_f|, |P_{f-1}|, |P_{f-2}| in 0-1 units: packed on the reference path, padded (radius 3) on the fast path.
  float* abs_p_[3] = {};
  float* i_plane_ = nullptr;  // fast: I and S, padded
  float* s_plane_ = nullptr;
  float* rings_ = nullptr;  // fast: the kernels' horizontal sums of the last 7 rows
  // The excitation (D2, on |P_f|) and the near and far inhibition rings (D3, on |P_{f-1}| and |P_{f-2}|) in
  // separable form, made from the parameters when they are set, not per frame.
  detail::SeparableKernel kernels_[3] = {};
};

}  // namespace lgmd
