// docs/models/onoff.md (O1-O8) and docs/models/adaptive.md (A1-A3).
#include "lgmd/core/models/onoff_detector.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "../reference_layers.hpp"
#include "convolution.hpp"
#include "model_passes.hpp"

namespace lgmd {

namespace {

// O3: the 3 x 3 inhibition kernel; the centre is the cell's own delayed self-inhibition.
constexpr float kKernel[3][3] = {{0.125f, 0.25f, 0.125f}, {0.25f, 1.0f, 0.25f}, {0.125f, 0.25f, 0.125f}};

// The taps of I = sum_(i,j) w(i,j) * (alpha_d * X_f + (1 - alpha_d) * X_{f-1}), d = |i| + |j|: `now` weighs X_f,
// `before` X_{f-1}. alpha_d = 1 / (1 + tau * (d + 1)): centre tau, nearest 2 tau, diagonal 3 tau.
void inhibition_taps(double tau, detail::Tap now[9], detail::Tap before[9]) {
  int k = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx, ++k) {
      const int d = std::abs(dx) + std::abs(dy);
      const double alpha = 1.0 / (1.0 + tau * (d + 1));
      const double w = kKernel[dy + 1][dx + 1];
      now[k] = {dx, dy, static_cast<float>(w * alpha)};
      before[k] = {dx, dy, static_cast<float>(w * (1.0 - alpha))};
    }
  }
}

// The own planes: ON x2, OFF x2, then S^ON, S^OFF, I^OFF (reference) or S, S * Ce and I (fast, padded), G_{f-1}
// (packed), the fast path's Ce (padded), each of FastLayout's plane size; then the fast path's row ranges.
constexpr int kOwnPlanes = 9;

std::size_t plane_floats(Size size) {
  return detail::FastLayout(size).plane_cells();
}

std::size_t range_floats(Size size) {
  const std::size_t bytes = static_cast<std::size_t>(detail::FastLayout(size).ranges()) * sizeof(detail::ProductRange);
  return (bytes + sizeof(float) - 1) / sizeof(float);
}

}  // namespace

std::size_t OnOffDetector::workspace_floats(Size size) {
  return base_floats(size) + kOwnPlanes * plane_floats(size) + range_floats(size);
}

Expected<OnOffDetector> OnOffDetector::create(Size size, const Params& params, std::span<float> workspace,
                                              ModelPath path) {
  OnOffDetector d;
  const Model model = params.model == Model::adaptive ? Model::adaptive : Model::onoff;
  Expected<float*> own = d.bind(size, params, model, workspace, workspace_floats(size), path);
  if (!own) {
    return own.error();
  }
  const std::size_t n = plane_floats(size);
  float* at = *own;
  for (float** m :
       {&d.on_[0], &d.on_[1], &d.off_[0], &d.off_[1], &d.s_on_, &d.s_off_, &d.i_off_, &d.g_prev_, &d.ce_plane_}) {
    *m = at;
    at += n;
  }
  d.ranges_ = at;
  d.make_taps();
  d.reset();
  return d;
}

void OnOffDetector::make_taps() {
  inhibition_taps(params_.onoff_tau, now_, before_);
  for (int k = 0; k < 9; ++k) {
    now_w_[k] = now_[k].weight;
    before_w_[k] = before_[k].weight;
  }
}

Expected<bool> OnOffDetector::set_params(const Params& params) {
  Expected<bool> ok = ModelBase::set_params(params);
  if (ok) {
    make_taps();
  }
  return ok;
}

void OnOffDetector::reset() {
  reset_base();
  std::fill(start_ + base_floats(size_), start_ + workspace_floats(size_), 0.0f);
  smp_ = 0.5;
  sfa_ = 0.5;
  ffi_level_ = 0.0;
}

Expected<Record> OnOffDetector::step(const FrameView& frame) {
  if (Expected<bool> ok = check_frame(frame); !ok) {
    return ok.error();
  }
  return path_ == ModelPath::reference ? step_reference(frame) : step_fast(frame);
}

OnOffDetector::Biases OnOffDetector::adapt() {
  const Params& prm = params_;
  Biases b{prm.onoff_w_on, prm.onoff_w_off, 1.0};
  if (prm.model == Model::adaptive) {
    // A1: F-bar_f, a low-pass of this frame's mean |P|, sets the inhibition biases and the latency.
    const double beta = 1.0 / (1.0 + prm.adapt_tau_ffi);
    ffi_level_ = beta * p_abs_mean_ + (1.0 - beta) * ffi_level_;
    b.w_on = std::max(b.w_on, ffi_level_ / prm.adapt_T);
    b.w_off = std::max(b.w_off, ffi_level_ / prm.adapt_T);
    b.sigma = std::max(0.0, 1.0 - ffi_level_ / prm.adapt_T);
  }
  return b;
}

void OnOffDetector::output(Record& record, double k_sum) {
  const Params& prm = params_;
  record.K = k_sum;
  // O7: sigmoid of the mean G~ per cell; O8: spike-frequency adaptation, a high-pass that passes rises.
  const double smp = 1.0 / (1.0 + std::exp(-k_sum / (static_cast<double>(cells()) * prm.onoff_c_sig)));
  const double h = prm.sfa_tau / (prm.sfa_tau + 1.0);
  const double rise = smp - smp_;
  sfa_ = std::max(0.5, rise <= prm.sfa_T ? h * (sfa_ + rise) : h * smp);
  smp_ = smp;
  record.kappa = std::clamp(2.0 * (sfa_ - 0.5), 0.0, 1.0);
}

// The fast path (core/src/models/model_passes.cpp): the same operations per cell as step_reference, on padded
// planes; K and its halves as fast_pass2 and fast_halves add the paper's (the reference's bits), but for the
// adaptive model, whose latency makes every cell count: there in threshold_latency_sums' fixed order.
Expected<Record> OnOffDetector::step_fast(const FrameView& frame) {
  const Params& prm = params_;
  const detail::FastLayout layout(size_);
  Record record;
  record.ffi = read_frame(frame);  // O1: P_f; the paper's FFI for the decision stage
  const Biases b = adapt();
  std::swap(on_[0], on_[1]);
  std::swap(off_[0], off_[1]);
  auto* ranges = static_cast<detail::ProductRange*>(ranges_);
  const detail::OnOffPass pass{layer(ModelLayer::p),
                               on_[0],
                               on_[1],
                               off_[0],
                               off_[1],
                               now_w_,
                               before_w_,
                               static_cast<float>(prm.onoff_dc),
                               static_cast<float>(b.w_on),
                               static_cast<float>(b.w_off),
                               static_cast<float>(prm.onoff_w_onoff),
                               s_on_,
                               i_off_,
                               ce_plane_,
                               layer(ModelLayer::i),
                               layer(ModelLayer::s),
                               layer(ModelLayer::ce),
                               s_off_,
                               ranges};
  const detail::OnOffSums sums = detail::onoff_pass1(layout, pass);
  // O6: omega, G and the T_de threshold, as reference_grouping computes them.
  const float inv_omega = 1.0f / detail::omega_of(sums.max_abs_ce, prm);
  const auto t_de = static_cast<float>(prm.T_de);
  float* g = layer(ModelLayer::g);
  double k_sum = 0.0;
  if (prm.model == Model::adaptive) {
    // A2: the grouping layer's latency, shorter as F-bar rises (with the threshold, in one pass).
    const auto alpha = static_cast<float>(1.0 / (1.0 + prm.adapt_tau_e * b.sigma));
    detail::threshold_latency_sums(layout, s_off_, inv_omega, t_de, g, g_prev_, alpha, k_sum, record.K_left,
                                   record.K_right);
  } else {
    detail::threshold_products(layout, s_off_, inv_omega, t_de, g);
    k_sum = detail::fast_pass2(layout, s_off_, ranges, sums.ranges, inv_omega, t_de);
    detail::fast_halves(layout, s_off_, ranges, sums.ranges, inv_omega, t_de, k_sum, record.K_left, record.K_right);
  }
  output(record, k_sum);
  return finish(record);
}

// The reference path: plain loops over packed maps, one layer after the other.
Expected<Record> OnOffDetector::step_reference(const FrameView& frame) {
  const Params& prm = params_;
  const bool adaptive = prm.model == Model::adaptive;
  const std::size_t n = cells();
  Record record;
  record.ffi = read_frame(frame);  // O1: P_f; the paper's FFI for the decision stage
  const Biases b = adapt();
  // O2: half-wave rectification with a residual of the last frame's signal.
  std::swap(on_[0], on_[1]);
  std::swap(off_[0], off_[1]);
  const float* p = layer(ModelLayer::p);
  const auto dc = static_cast<float>(prm.onoff_dc);
  for (std::size_t k = 0; k < n; ++k) {
    on_[0][k] = std::max(p[k], 0.0f) + dc * on_[1][k];
    off_[0][k] = std::max(-p[k], 0.0f) + dc * off_[1][k];
  }
  // O3: delayed lateral and self-inhibition in each pathway; O4: S per pathway, then their sum (O5).
  float* i_on = layer(ModelLayer::i);
  float* i_off = i_off_;
  detail::convolve(on_[0], size_, now_, 9, i_on, false);
  detail::convolve(on_[1], size_, before_, 9, i_on, true);
  detail::convolve(off_[0], size_, now_, 9, i_off, false);
  detail::convolve(off_[1], size_, before_, 9, i_off, true);
  float* s = layer(ModelLayer::s);
  const auto won = static_cast<float>(b.w_on);
  const auto woff = static_cast<float>(b.w_off);
  const auto wonoff = static_cast<float>(prm.onoff_w_onoff);
  for (std::size_t k = 0; k < n; ++k) {
    const float son = std::max(0.0f, on_[0][k] - won * i_on[k]);
    const float soff = std::max(0.0f, off_[0][k] - woff * i_off[k]);
    s_on_[k] = son;
    s_off_[k] = soff;
    s[k] = son + soff + wonoff * son * soff;
    i_on[k] += i_off[k];  // the map i shows both pathways' inhibition
  }
  // O6: the paper's grouping layer (M5-M8): Ce, omega, G and the T_de threshold.
  float* ce = layer(ModelLayer::ce);
  float* g = layer(ModelLayer::g);
  const float max_ce = detail::reference_grouping_coefficient(s, ce, size_);
  double k_sum = detail::reference_grouping(s, ce, g, n, detail::omega_of(max_ce, prm), static_cast<float>(prm.T_de));
  float threshold = static_cast<float>(prm.T_de);
  for (std::size_t k = 0; k < n; ++k) {
    g[k] = g[k] >= threshold ? g[k] : 0.0f;  // the map holds G~
  }
  if (adaptive) {
    // A2: the grouping layer's latency, shorter as F-bar rises.
    const auto alpha = static_cast<float>(1.0 / (1.0 + prm.adapt_tau_e * b.sigma));
    k_sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      g[k] = alpha * g[k] + (1.0f - alpha) * g_prev_[k];
      g_prev_[k] = g[k];
      k_sum += static_cast<double>(g[k]);
    }
  }
  threshold = 0.0f;  // g holds G~ now: every nonzero cell counts
  detail::reference_halves(g, size_, threshold, record.K_left, record.K_right);
  output(record, k_sum);
  return finish(record);
}

}  // namespace lgmd
