// The float path of the LGMD network: two streaming passes per frame (fast_pass.cpp) that give the reference's
// records bit for bit (reference_detector.cpp), plus the layer maps on demand for visualisation.
//
// Workspace (7 maps of n = width * height floats, as the reference needs), in this order:
//   kLuma     three packed 8-bit planes L_{f-1}, L_{f-2}, L_{f-3} (3n of its 4n bytes)
//   kG        during step(): S * Ce per cell; after a map accessor: G
//   kP..kCe   during step(): pass 1's ring buffers and the per-row maxima (19 * (w + 4) + h floats; for frames
//             under ~20 rows that is more than 5n, and workspace_floats adds the difference at the end);
//             after a map accessor: the maps P, P_{f-1}, I, S, Ce
#include "lgmd/core/detector.hpp"

#include <algorithm>

#include "fast_pass.hpp"
#include "record_logic.hpp"
#include "reference_layers.hpp"

namespace lgmd {

using detail::cells_of;

std::size_t Detector::workspace_floats(Size size) {
  // The maps P..Ce double as pass 1's scratch; only frames a few rows high need more than 7 maps.
  const std::size_t n = cells_of(size);
  const std::size_t scratch = detail::fast_scratch_floats(size) + static_cast<std::size_t>(size.height);
  return 2 * n + std::max<std::size_t>(5 * n, scratch);
}

Expected<Detector> Detector::create(Size size, const Params& params, std::span<float> workspace) {
  if (size.width < kMinFrameSide || size.height < kMinFrameSide) {
    return Error{"frame size", "must be at least 5 x 5"};
  }
  if (size.width > kMaxFrameSide || size.height > kMaxFrameSide) {
    return Error{"frame size", "must be at most 8192 x 8192"};
  }
  if (Expected<bool> ok = validate(params); !ok) {
    return ok.error();
  }
  if (workspace.size() < workspace_floats(size)) {
    return Error{"workspace", "is smaller than Detector::workspace_floats(size)"};
  }
  Detector detector;
  detector.params_ = params;
  detector.size_ = size;
  const std::size_t n = cells_of(size);
  // G first, so that P..Ce are contiguous and end the workspace (pass 1's scratch may run past 7n).
  constexpr int kOrder[kMapCount] = {kLuma, kG, kP, kPPrev, kI, kS, kCe};
  for (int slot = 0; slot < kMapCount; ++slot) {
    detector.maps_[kOrder[slot]] = workspace.data() + static_cast<std::size_t>(slot) * n;
  }
  // unsigned char may alias any storage; the planes use 3n of the kLuma map's 4n bytes.
  auto* bytes = reinterpret_cast<std::uint8_t*>(detector.maps_[kLuma]);
  for (int k = 0; k < 3; ++k) {
    detector.luma_[k] = bytes + static_cast<std::size_t>(k) * n;
  }
  detector.reset();
  return detector;
}

void Detector::reset() {
  std::fill(maps_[0], maps_[0] + kMapCount * cells_of(size_), 0.0f);
  frame_index_ = 0;
  spike_run_ = 0;
  maps_current_ = true;
}

Expected<bool> Detector::set_params(const Params& params) {
  if (Expected<bool> ok = validate(params); !ok) {
    return ok;
  }
  if (!maps_current_) {
    materialise_maps();  // with the parameters the last step used
  }
  params_ = params;
  return true;
}

Expected<Record> Detector::step(const FrameView& frame) {
  if (frame.data == nullptr) {
    return Error{"frame", "has no pixel data"};
  }
  if (frame.size != size_) {
    return Error{"frame", "size differs from the detector's"};
  }
  const std::size_t n = cells_of(size_);
  maps_current_ = false;
  if (frame_index_ == 0) {
    // No predecessor: with L_{-1} = L_{-2} = L_0, P_0 = P_{-1} = 0 as model.md requires.
    detail::copy_luma(frame, luma_[0]);
    detail::copy_luma(frame, luma_[1]);
  }
  float* scratch = maps_[kP];
  float* row_max = scratch + detail::fast_scratch_floats(size_);
  const detail::FastFrame in{frame,         luma_[0], luma_[1], luma_[2],
                             maps_[kG],     row_max,  scratch,  static_cast<float>(params_.W_I),
                             params_.s_rule};
  const detail::FastSums sums = detail::fast_pass1(in);
  const float omega = detail::omega_of(sums.max_abs_ce, params_);
  const double k = detail::fast_pass2(maps_[kG], row_max, size_, 1.0f / omega, static_cast<float>(params_.T_de));
  // L_f becomes L_{f-1}; the oldest plane is next frame's output.
  std::uint8_t* const oldest = luma_[1];
  luma_[1] = luma_[0];
  luma_[0] = luma_[2];
  luma_[2] = oldest;
  // P is integral, so this is exactly the reference's double sum of |P_{f-1}| / n.
  const double ffi = static_cast<double>(sums.abs_p_prev) / static_cast<double>(n);
  Record record = detail::finish_record(frame_index_, k, ffi, params_, n, spike_run_);
  ++frame_index_;
  return record;
}

void Detector::materialise_maps() const {
  const std::size_t n = cells_of(size_);
  // After step f: luma_[0] = L_f, luma_[1] = L_{f-1}, luma_[2] = L_{f-2} (all L_0 after frame 0).
  float* p = maps_[kP];
  float* p_prev = maps_[kPPrev];
  for (std::size_t k = 0; k < n; ++k) {
    p[k] = static_cast<float>(luma_[0][k]) - static_cast<float>(luma_[1][k]);
    p_prev[k] = static_cast<float>(luma_[1][k]) - static_cast<float>(luma_[2][k]);
  }
  detail::reference_inhibition(p_prev, maps_[kI], size_);
  detail::reference_summation(p, maps_[kI], maps_[kS], n, static_cast<float>(params_.W_I), params_.s_rule);
  const float max_ce = detail::reference_grouping_coefficient(maps_[kS], maps_[kCe], size_);
  (void)detail::reference_grouping(maps_[kS], maps_[kCe], maps_[kG], n, detail::omega_of(max_ce, params_),
                                   static_cast<float>(params_.T_de));
  maps_current_ = true;
}

}  // namespace lgmd
