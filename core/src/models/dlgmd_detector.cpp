// docs/models/dlgmd.md (D1-D6).
#include "lgmd/core/models/dlgmd_detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "../reference_layers.hpp"
#include "model_passes.hpp"

namespace lgmd {

namespace {

constexpr int kRadius = 3;  // 7 x 7 neighbourhood
// The own planes: |P| for three frames, then the fast path's I and S (padded, radius 3), then its rings.
constexpr int kOwnPlanes = 5;
static_assert(detail::kDlgmdRadius == kRadius, "the fast path's padding is the kernels' radius");

detail::PaddedLayout layout_of(Size size) {
  return detail::PaddedLayout(size, detail::kDlgmdRadius);
}

// The 1-D factor of the 7 x 7 Gaussian normalised to sum 1: g(i, j) = a(i) a(j), a(d) = e^(-d^2 / (2 sigma^2)) /
// sum_(|d| <= 3) e^(-d^2 / (2 sigma^2)); out[d] = a(d) for d = 0..3.
void gaussian_factor(double sigma, double out[kRadius + 1]) {
  double sum = 0.0;
  for (int d = -kRadius; d <= kRadius; ++d) sum += std::exp(-(d * d) / (2.0 * sigma * sigma));
  for (int d = 0; d <= kRadius; ++d) out[d] = std::exp(-(d * d) / (2.0 * sigma * sigma)) / sum;
}

// H_d(x, y) of kernel k on a packed plane, 0 for a row outside the frame (detail::SeparableKernel).
float horizontal_sum(const float* plane, Size size, const detail::SeparableKernel& k, int d, int x, int y) {
  if (y < 0 || y >= size.height) {
    return 0.0f;
  }
  const float* row = plane + static_cast<std::ptrdiff_t>(y) * size.width;
  const auto at = [&](int c) { return c >= 0 && c < size.width ? row[c] : 0.0f; };
  float sum = 0.0f;
  for (int j = kRadius; j >= 1; --j) {
    if (((k.mask[d] >> j) & 1U) != 0) {
      sum += k.h[j] * (at(x - j) + at(x + j));
    }
  }
  if ((k.mask[d] & 1U) != 0) {
    sum += k.h[0] * row[x];
  }
  return sum;
}

// The kernel's sum at (x, y): its rows' horizontal sums, weighted, in order of d.
float separable_sum(const float* plane, Size size, const detail::SeparableKernel& k, int x, int y) {
  float sum = 0.0f;
  if (k.mask[0] != 0) {
    sum += k.v[0] * horizontal_sum(plane, size, k, 0, x, y);
  }
  for (int d = 1; d <= kRadius; ++d) {
    if (k.mask[d] != 0) {
      sum += k.v[d] * (horizontal_sum(plane, size, k, d, x, y - d) + horizontal_sum(plane, size, k, d, x, y + d));
    }
  }
  return sum;
}

}  // namespace

void DlgmdDetector::make_kernels() {
  const Params& p = params_;
  double e[kRadius + 1];
  double i[kRadius + 1];
  gaussian_factor(p.dlgmd_sigma_e, e);
  gaussian_factor(p.dlgmd_sigma_i, i);
  detail::SeparableKernel& excitation = kernels_[0];
  detail::SeparableKernel& near = kernels_[1];
  detail::SeparableKernel& far = kernels_[2];
  for (int d = 0; d <= kRadius; ++d) {
    excitation.h[d] = excitation.v[d] = static_cast<float>(e[d]);
    near.h[d] = far.h[d] = static_cast<float>(i[d]);
    near.v[d] = far.v[d] = static_cast<float>(p.dlgmd_a * i[d]);
    excitation.mask[d] = 0xF;  // every row the same mask: one buffer on the fast path (detail::kDlgmdSlots)
    near.mask[d] = far.mask[d] = 0;
    // The rings by distance r = sqrt(j^2 + d^2): near on rho1 <= r < rho2, far on r >= rho2.
    for (int j = 0; j <= kRadius; ++j) {
      const double r = std::sqrt(static_cast<double>(j * j + d * d));
      const auto bit = static_cast<std::uint8_t>(1U << j);
      if (r >= p.dlgmd_rho2) {
        far.mask[d] |= bit;
      } else if (r >= p.dlgmd_rho1) {
        near.mask[d] |= bit;
      }
    }
  }
}

Expected<bool> DlgmdDetector::set_params(const Params& params) {
  Expected<bool> ok = ModelBase::set_params(params);
  if (ok) {
    make_kernels();
  }
  return ok;
}

std::size_t DlgmdDetector::workspace_floats(Size size) {
  const detail::PaddedLayout layout = layout_of(size);
  return base_floats(size) + kOwnPlanes * layout.plane_cells() + detail::dlgmd_ring_floats(layout);
}

Expected<DlgmdDetector> DlgmdDetector::create(Size size, const Params& params, std::span<float> workspace,
                                              ModelPath path) {
  DlgmdDetector d;
  Expected<float*> own = d.bind(size, params, Model::dlgmd, workspace, workspace_floats(size), path);
  if (!own) {
    return own.error();
  }
  const std::size_t plane = layout_of(size).plane_cells();
  float* at = *own;
  for (float** m : {&d.abs_p_[0], &d.abs_p_[1], &d.abs_p_[2], &d.i_plane_, &d.s_plane_}) {
    *m = at;
    at += plane;
  }
  d.rings_ = at;
  d.make_kernels();
  d.reset();
  return d;
}

void DlgmdDetector::reset() {
  reset_base();
  std::fill(start_ + base_floats(size_), start_ + workspace_floats(size_), 0.0f);
}

Expected<Record> DlgmdDetector::step(const FrameView& frame) {
  if (Expected<bool> ok = check_frame(frame); !ok) {
    return ok.error();
  }
  return path_ == ModelPath::reference ? step_reference(frame) : step_fast(frame);
}

// The fast path (core/src/models/model_passes.cpp): the reference's operations per cell, and K and its halves in a
// fixed order that gives the reference's bits whenever every partial sum is exact: every term is at least the
// threshold T >= 2^e, a float, hence a multiple of q = 2^(e-23) (the middle column's halves of q / 2), so while K
// stays below 2^52 q every sum of them is exact in double, in any order. Otherwise (T = 0, or a huge K) they are
// added in the reference's order.
Expected<Record> DlgmdDetector::step_fast(const FrameView& frame) {
  const Params& prm = params_;
  Record record;
  record.ffi = read_frame(frame);
  std::rotate(abs_p_, abs_p_ + 2, abs_p_ + 3);  // the oldest plane receives |P_f|
  const auto threshold = static_cast<float>(std::min(prm.dlgmd_T_g_max, prm.dlgmd_T_g * p_abs_mean_ / 255.0));
  detail::DlgmdPass pass{};
  pass.p = layer(ModelLayer::p);
  for (int q = 0; q < 3; ++q) pass.abs[q] = abs_p_[q];
  pass.kernels = kernels_;
  pass.rings = rings_;
  pass.i_plane = i_plane_;
  pass.s_plane = s_plane_;
  pass.inh = layer(ModelLayer::i);
  pass.s = layer(ModelLayer::s);
  pass.ce = layer(ModelLayer::ce);
  pass.g = layer(ModelLayer::g);
  pass.threshold = threshold;
  double k_sum = 0.0;
  detail::dlgmd_pass(layout_of(size_), pass, k_sum, record.K_left, record.K_right);
  const bool exact = threshold > 0.0f && k_sum < std::ldexp(1.0, 52 + std::ilogb(threshold) - 23);
  if (!exact) {
    const float* g = layer(ModelLayer::g);
    k_sum = 0.0;
    for (std::size_t k = 0; k < cells(); ++k) k_sum += static_cast<double>(g[k]);
    detail::reference_halves(g, size_, 0.0f, record.K_left, record.K_right);
  }
  record.K = k_sum;
  // D6: kappa from the mean G~ per cell.
  record.kappa = std::tanh(k_sum / (static_cast<double>(cells()) * prm.dlgmd_k));
  return finish(record);
}

// The reference path: plain loops over packed maps, one layer after the other.
Expected<Record> DlgmdDetector::step_reference(const FrameView& frame) {
  const Params& prm = params_;
  const std::size_t n = cells();
  Record record;
  record.ffi = read_frame(frame);
  // D1: |P| in 0-1 units into a ring of the last three frames.
  std::rotate(abs_p_, abs_p_ + 2, abs_p_ + 3);  // the oldest plane receives |P_f|
  const float* p = layer(ModelLayer::p);
  for (std::size_t k = 0; k < n; ++k) abs_p_[0][k] = std::fabs(p[k]) * (1.0f / 255.0f);
  // D2: excitation; D3: inhibition from |P_{f-1}| on the near ring and |P_{f-2}| on the far ring.
  // D4: S = max(0, E - I).
  float* inh = layer(ModelLayer::i);
  float* s = layer(ModelLayer::s);
  for (int y = 0; y < size_.height; ++y) {
    for (int x = 0; x < size_.width; ++x) {
      const std::size_t k =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(size_.width) + static_cast<std::size_t>(x);
      const float e = separable_sum(abs_p_[0], size_, kernels_[0], x, y);
      inh[k] = separable_sum(abs_p_[1], size_, kernels_[1], x, y) + separable_sum(abs_p_[2], size_, kernels_[2], x, y);
      s[k] = std::max(0.0f, e - inh[k]);
    }
  }
  // D5: G = S * Ce, kept where it reaches the FFI-scaled threshold, and saturated at 1.
  float* ce = layer(ModelLayer::ce);
  float* g = layer(ModelLayer::g);
  (void)detail::reference_grouping_coefficient(s, ce, size_);
  const auto threshold = static_cast<float>(std::min(prm.dlgmd_T_g_max, prm.dlgmd_T_g * p_abs_mean_ / 255.0));
  double k_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const float v = s[k] * ce[k];
    g[k] = v >= threshold && v > 0.0f ? std::min(v, 1.0f) : 0.0f;
    k_sum += static_cast<double>(g[k]);
  }
  record.K = k_sum;
  detail::reference_halves(g, size_, 0.0f, record.K_left, record.K_right);
  // D6: kappa from the mean G~ per cell.
  record.kappa = std::tanh(k_sum / (static_cast<double>(n) * prm.dlgmd_k));
  return finish(record);
}

}  // namespace lgmd
