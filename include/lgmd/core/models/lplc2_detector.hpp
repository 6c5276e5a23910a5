// Looming detection by radial motion opponency (model = "lplc2"), after the LPLC2 neurons of the fly: Klapoetke,
// Nern, Peek, Rogers, Breads, Rubin, Reiser, Card, "Ultra-selective looming detection from radial motion
// opponency", Nature 551, 2017; its motion inputs are Hassenstein-Reichardt correlators. Equations and choices:
// docs/models/lplc2.md.
#pragma once

#include "lgmd/core/models/model_detector.hpp"

namespace lgmd {

/// The radial-motion-opponency detector. Record::K is the best unit's response: the smallest of its four outward
/// motions (right half moving right, left half left, lower half down, upper half up), each net of the inward motion
/// there, per pixel of the unit; K_left and K_right the best unit centred in each half. Layer maps: p = P,
/// i = the blurred frame B, s = its temporal change H = B_f - B_{f-1}, ce = the horizontal correlator output R_x
/// (> 0: rightward), g = the vertical one R_y (> 0: downward).
class Lplc2Detector : public ModelBase {
 public:
  /// Floats of workspace needed for frames of `size`.
  static std::size_t workspace_floats(Size size);
  /// Checks the size and the parameters (model lplc2), then builds a detector in its reset state. `path` is
  /// accepted for the common interface; both paths run the same loops (docs/models/lplc2.md).
  static Expected<Lplc2Detector> create(Size size, const Params& params, std::span<float> workspace,
                                        ModelPath path = ModelPath::fast);

  Lplc2Detector() = default;
  /// Runs one frame. Fails only if the frame's size differs or its data is null.
  Expected<Record> step(const FrameView& frame);
  /// Forgets all history: the next frame is frame 0 again.
  void reset();
  /// Replaces the parameters (live tuning) and rebuilds the blur's weights from them; history is kept.
  Expected<bool> set_params(const Params& params);

  /// The blur's largest reach, in pixels (docs/models/lplc2.md L1).
  static constexpr int kMaxBlurRadius = 8;

 private:
  void make_blur_weights();

  float* blur_prev_ = nullptr;    // B_{f-1}
  float* change_prev_ = nullptr;  // H_{f-1}
  float* scratch_ = nullptr;      // the horizontal pass of the blur
  float* sums_ = nullptr;         // two summed-area tables of doubles, stored bytewise in floats
  float blur_weight_[kMaxBlurRadius + 1] = {};
  int blur_radius_ = 1;
};

}  // namespace lgmd
