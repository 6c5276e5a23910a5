// Float reference path of the LGMD network, one function per layer, in model.md's order.
#include "lgmd/core/detector.hpp"

#include <algorithm>
#include <cmath>

#include "inhibition_kernel.hpp"

namespace lgmd {

namespace {

constexpr int kMaps = 7;

// P_f = L_f - L_{f-1}; L_{f-1} is replaced by L_f. Frame 0 (first = true) gives P = 0.
void photoreceptor(const FrameView& frame, float* luma_prev, float* p, bool first) {
  const int w = frame.size.width;
  for (int y = 0; y < frame.size.height; ++y) {
    const std::uint8_t* row = frame.data + static_cast<std::ptrdiff_t>(y) * frame.row_pitch;
    float* prev = luma_prev + static_cast<std::ptrdiff_t>(y) * w;
    float* out = p + static_cast<std::ptrdiff_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      const float luma = row[static_cast<std::ptrdiff_t>(x) * frame.pixel_stride];
      out[x] = first ? 0.0f : luma - prev[x];
      prev[x] = luma;
    }
  }
}

// I_f = P_{f-1} conv w_I, zero padding [choice]: out-of-frame cells contribute nothing.
void inhibition(const float* p_prev, float* inh, Size size) {
  const int w = size.width;
  const int h = size.height;
  for (int y = 0; y < h; ++y) {
    const int j0 = std::max(-2, -y);
    const int j1 = std::min(2, h - 1 - y);
    for (int x = 0; x < w; ++x) {
      const int i0 = std::max(-2, -x);
      const int i1 = std::min(2, w - 1 - x);
      float sum = 0.0f;
      for (int j = j0; j <= j1; ++j) {
        const float* row = p_prev + static_cast<std::ptrdiff_t>(y + j) * w + x;
        for (int i = i0; i <= i1; ++i) {
          sum += row[i] * detail::kInhibition[j + 2][i + 2];
        }
      }
      inh[static_cast<std::ptrdiff_t>(y) * w + x] = sum;
    }
  }
}

// S_f (eqs. 6-7). literal: E - W_I*I where E*I > 0; rectified: sign(E) * max(0, |E| - W_I*|I|).
void summation(const float* e, const float* inh, float* s, std::size_t cells, float w_i, SRule rule) {
  for (std::size_t k = 0; k < cells; ++k) {
    const float ek = e[k];
    const float ik = inh[k];
    if (ek * ik <= 0.0f) {
      s[k] = ek;
    } else if (rule == SRule::literal) {
      s[k] = ek - w_i * ik;
    } else {
      const float magnitude = std::max(0.0f, std::fabs(ek) - w_i * std::fabs(ik));
      s[k] = ek > 0.0f ? magnitude : -magnitude;
    }
  }
}

// Ce_f = S_f conv ones(3,3)/9 with zero padding; returns max |Ce_f|.
float grouping_coefficient(const float* s, float* ce, Size size) {
  const int w = size.width;
  const int h = size.height;
  float max_abs = 0.0f;
  for (int y = 0; y < h; ++y) {
    const int j0 = std::max(-1, -y);
    const int j1 = std::min(1, h - 1 - y);
    for (int x = 0; x < w; ++x) {
      const int i0 = std::max(-1, -x);
      const int i1 = std::min(1, w - 1 - x);
      float sum = 0.0f;
      for (int j = j0; j <= j1; ++j) {
        const float* row = s + static_cast<std::ptrdiff_t>(y + j) * w + x;
        for (int i = i0; i <= i1; ++i) {
          sum += row[i];
        }
      }
      const float value = sum * (1.0f / 9.0f);
      ce[static_cast<std::ptrdiff_t>(y) * w + x] = value;
      max_abs = std::max(max_abs, std::fabs(value));
    }
  }
  return max_abs;
}

// G_f = S_f * Ce_f / omega_f; returns K_f = sum |G~_f| with G~ = G where G >= T_de (signed test).
double grouping(const float* s, const float* ce, float* g, std::size_t cells, float omega, float t_de) {
  double k_sum = 0.0;
  const float inv_omega = 1.0f / omega;
  for (std::size_t k = 0; k < cells; ++k) {
    const float gk = s[k] * ce[k] * inv_omega;
    g[k] = gk;
    if (gk >= t_de) {
      k_sum += static_cast<double>(std::fabs(gk));
    }
  }
  return k_sum;
}

double mean_abs(const float* values, std::size_t cells) {
  double sum = 0.0;
  for (std::size_t k = 0; k < cells; ++k) {
    sum += static_cast<double>(std::fabs(values[k]));
  }
  return sum / static_cast<double>(cells);
}

std::size_t cells_of(Size size) {
  return static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
}

}  // namespace

std::size_t Detector::workspace_floats(Size size) {
  return kMaps * cells_of(size);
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
  for (int m = 0; m < kMapCount; ++m) {
    detector.maps_[m] = workspace.data() + static_cast<std::size_t>(m) * n;
  }
  detector.reset();
  return detector;
}

void Detector::reset() {
  std::fill(maps_[0], maps_[0] + kMapCount * cells_of(size_), 0.0f);
  frame_index_ = 0;
  spike_run_ = 0;
}

Expected<bool> Detector::set_params(const Params& params) {
  if (Expected<bool> ok = validate(params); !ok) {
    return ok;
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
  // Delay lines: this frame's I and FFI read P_{f-1}, so keep last frame's P before replacing it.
  std::swap(maps_[kP], maps_[kPPrev]);
  photoreceptor(frame, mut(kLuma), mut(kP), frame_index_ == 0);

  Record record;
  record.frame = frame_index_;
  record.ffi = mean_abs(maps_[kPPrev], n);
  inhibition(maps_[kPPrev], mut(kI), size_);
  // E_f = P_f (step 2), so P is passed as E.
  summation(maps_[kP], maps_[kI], mut(kS), n, static_cast<float>(params_.W_I), params_.s_rule);
  const float max_ce = grouping_coefficient(maps_[kS], mut(kCe), size_);
  const float omega = 0.01f + max_ce / static_cast<float>(params_.C_w);
  record.K = grouping(maps_[kS], maps_[kCe], mut(kG), n, omega, static_cast<float>(params_.T_de));

  // [choice] kappa = max(0, tanh((sqrt(K * n_ref / n) - C1) / C2)), so T_s applies at any resolution.
  const double scaled = std::sqrt(record.K * params_.n_ref / static_cast<double>(n));
  record.kappa = std::max(0.0, std::tanh((scaled - params_.C1) / params_.C2));
  record.ffi_alarm = record.ffi >= params_.T_FFI;
  // [choice] T_s is on the 0-100 scale; FFI inhibits spiking in the same frame (eq. 18).
  record.spike = 100.0 * record.kappa >= params_.T_s && !record.ffi_alarm;
  spike_run_ = record.spike ? std::min(spike_run_ + 1, params_.n_sp) : 0;
  record.collision = spike_run_ >= params_.n_sp;
  record.command = record.ffi_alarm ? Command::slowdown : record.collision ? Command::avoid : Command::cruise;
  ++frame_index_;
  return record;
}

}  // namespace lgmd
