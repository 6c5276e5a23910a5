// docs/models/lplc2.md (L1-L5).
#include "lgmd/core/models/lplc2_detector.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "model_passes.hpp"

namespace lgmd {

namespace {

// L4's unit radii in pixels (docs/models/lplc2.md): four sizes, each on a grid of half its radius (at least 2).
constexpr int kRadii[] = {8, 12, 18, 27};
std::size_t table_cells(Size size) {
  return static_cast<std::size_t>(size.width + 1) * static_cast<std::size_t>(size.height + 1);
}

// A summed-area table of doubles kept in float storage (detail::lplc2_table).
struct Table {
  const float* at;
  int stride;  // width + 1
  [[nodiscard]] double get(int y, int x) const {
    return detail::load_double(
        at + 2 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(stride) + static_cast<std::size_t>(x)));
  }
  // Sum over rows [y0, y1) and columns [x0, x1).
  [[nodiscard]] double box(int y0, int y1, int x0, int x1) const {
    return get(y1, x1) - get(y0, x1) - get(y1, x0) + get(y0, x0);
  }
};

}  // namespace

std::size_t Lplc2Detector::workspace_floats(Size size) {
  const std::size_t n = static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
  return base_floats(size) + 3 * n + 2 * 2 * table_cells(size);  // B_{f-1}, H_{f-1}, scratch; 2 tables of doubles
}

Expected<Lplc2Detector> Lplc2Detector::create(Size size, const Params& params, std::span<float> workspace,
                                              ModelPath path) {
  Lplc2Detector d;
  Expected<float*> own = d.bind(size, params, Model::lplc2, workspace, workspace_floats(size), path);
  if (!own) {
    return own.error();
  }
  const std::size_t n = d.cells();
  d.blur_prev_ = *own;
  d.change_prev_ = d.blur_prev_ + n;
  d.scratch_ = d.change_prev_ + n;
  d.sums_ = d.scratch_ + n;
  d.make_blur_weights();
  d.reset();
  return d;
}

// L1's weights: taps to round(2 sigma) (1 to kMaxBlurRadius), e^(-k^2 / 2 sigma^2) normalised to sum 1.
void Lplc2Detector::make_blur_weights() {
  const double sigma = params_.lplc_sigma;
  blur_radius_ = std::clamp(static_cast<int>(std::lround(2.0 * sigma)), 1, kMaxBlurRadius);
  double total = 0.0;
  for (int k = 0; k <= blur_radius_; ++k) total += (k == 0 ? 1.0 : 2.0) * std::exp(-0.5 * k * k / (sigma * sigma));
  for (int k = 0; k <= blur_radius_; ++k)
    blur_weight_[k] = static_cast<float>(std::exp(-0.5 * k * k / (sigma * sigma)) / total);
}

Expected<bool> Lplc2Detector::set_params(const Params& params) {
  Expected<bool> ok = ModelBase::set_params(params);
  if (ok) {
    make_blur_weights();
  }
  return ok;
}

void Lplc2Detector::reset() {
  reset_base();
  std::fill(start_ + base_floats(size_), start_ + workspace_floats(size_), 0.0f);
}

Expected<Record> Lplc2Detector::step(const FrameView& frame) {
  if (Expected<bool> ok = check_frame(frame); !ok) {
    return ok.error();
  }
  Record record;
  const bool first = frame_index_ == 0;
  record.ffi = read_frame(frame);
  const int w = size_.width;
  const int h = size_.height;
  const std::size_t n = cells();
  // B_{f-1} and H_{f-1} were the maps i and s; their planes now receive B_f and H_f.
  std::swap(maps_[static_cast<int>(ModelLayer::i)], blur_prev_);
  std::swap(maps_[static_cast<int>(ModelLayer::s)], change_prev_);
  float* b = layer(ModelLayer::i);
  float* change = layer(ModelLayer::s);
  float* rx = layer(ModelLayer::ce);
  float* ry = layer(ModelLayer::g);
  // L1-L2: B_f, and H_f = B_f - B_{f-1} (0 on frame 0: B_{-1} = B_0).
  detail::lplc2_blur(luma_, scratch_, b, size_, blur_weight_, blur_radius_);
  if (first) std::copy(b, b + n, blur_prev_);
  for (std::size_t k = 0; k < n; ++k) change[k] = b[k] - blur_prev_[k];
  // L3: Hassenstein-Reichardt correlators between pixels lplc_base apart, one frame's delay.
  detail::lplc2_correlators(change, change_prev_, rx, ry, size_, params_.lplc_base);
  // L4: every unit's four outward motions, net of the inward ones, from summed-area tables.
  float* const table_y = sums_ + 2 * table_cells(size_);
  detail::lplc2_table(rx, sums_, size_);
  detail::lplc2_table(ry, table_y, size_);
  const Table tx{sums_, w + 1};
  const Table ty{table_y, w + 1};
  double best = 0.0;
  double best_half[2] = {0.0, 0.0};
  for (const int r : kRadii) {
    const int step = std::max(2, r / 2);
    for (int cy = r / 2; cy <= h - r / 2; cy += step) {
      for (int cx = r / 2; cx <= w - r / 2; cx += step) {
        const int y0 = std::max(0, cy - r);
        const int y1 = std::min(h, cy + r);
        const int x0 = std::max(0, cx - r);
        const int x1 = std::min(w, cx + r);
        const double right = tx.box(y0, y1, cx, x1);
        const double left = -tx.box(y0, y1, x0, cx);
        const double down = ty.box(cy, y1, x0, x1);
        const double up = -ty.box(y0, cy, x0, x1);
        const double u = std::min(std::min(right, left), std::min(down, up)) / (4.0 * r * r);
        best = std::max(best, u);
        double& half = best_half[2 * cx < w ? 0 : 1];
        half = std::max(half, u);
      }
    }
  }
  // L5.
  record.K = best;
  record.K_left = best_half[0];
  record.K_right = best_half[1];
  record.kappa = std::tanh(best / params_.lplc_k);
  return finish(record);
}

}  // namespace lgmd
