#include "lgmd/core/params.hpp"

#include <cmath>
#include <cstring>
#include <iterator>
#include <type_traits>

namespace lgmd {

namespace {

constexpr const char* kSRuleNames[] = {"literal", "rectified"};
constexpr const char* kModelNames[] = {"paper", "onoff", "adaptive", "dlgmd", "horn", "lplc2"};
constexpr const char* kDecisionNames[] = {"consecutive", "window", "leaky"};
static_assert(std::size(kModelNames) == kModelCount);

constexpr std::uint8_t bit(Model m) {
  return static_cast<std::uint8_t>(1U << static_cast<int>(m));
}
constexpr std::uint8_t kAll = (1U << kModelCount) - 1;
constexpr std::uint8_t kPaper = bit(Model::paper);
constexpr std::uint8_t kOnOff = bit(Model::onoff) | bit(Model::adaptive);
constexpr std::uint8_t kAdaptive = bit(Model::adaptive);
constexpr std::uint8_t kDlgmd = bit(Model::dlgmd);
constexpr std::uint8_t kHorn = bit(Model::horn);
constexpr std::uint8_t kLplc2 = bit(Model::lplc2);
// The grouping layer (omega and the T_de threshold) is the paper's in the ON/OFF models too.
constexpr std::uint8_t kGrouping = kPaper | kOnOff;

// Order is the parameter id used by the link protocol: append only, never reorder.
constexpr ParamInfo kTable[] = {
    {"W_I", "inhibition coefficient (S = E - W_I * I)", ParamKind::real, 0.0, 1e6, false, nullptr, 0, kPaper},
    {"C_w", "grouping decay (omega = 0.01 + max|Ce| / C_w)", ParamKind::real, 0.0, 1e9, true, nullptr, 0, kGrouping},
    {"T_FFI", "FFI threshold: mean |luminance change| of the previous frame, 0-255 units", ParamKind::real, 0.0, 255.0,
     false, nullptr, 0, kAll},
    {"T_de", "grouping-layer threshold on G", ParamKind::real, 0.0, 1e12, false, nullptr, 0, kGrouping},
    {"T_s", "spiking threshold on the 0-100 scale of 100 * kappa", ParamKind::real, 0.0, 100.0, false, nullptr, 0,
     kAll},
    {"n_ref", "reference cell count (the paper's n_cell, 72 x 99 = 7128)", ParamKind::real, 0.0, 1e9, true, nullptr, 0,
     kPaper},
    {"n_sp", "spikes for a collision (consecutive, in the window, or the leaky level)", ParamKind::integer, 1.0, 1e6,
     false, nullptr, 0, kAll},
    {"C1", "normalisation offset: kappa = tanh((sqrt(K * n_ref / n) - C1) / C2)", ParamKind::real, -1e9, 1e9, false,
     nullptr, 0, kPaper},
    {"C2", "normalisation scale", ParamKind::real, 0.0, 1e9, true, nullptr, 0, kPaper},
    {"s_rule", "S where E and I agree in sign: literal (E - W_I*I) or rectified (no sign change)", ParamKind::choice,
     0.0, 1.0, false, kSRuleNames, 2, kPaper},
    {"model", "the network: paper (Table 1), onoff, adaptive, dlgmd, horn or lplc2 (docs/models/)", ParamKind::choice,
     0.0, kModelCount - 1, false, kModelNames, kModelCount, kAll},
    {"decision", "collision rule: consecutive (paper), window (n_sp of n_window) or leaky", ParamKind::choice, 0.0, 2.0,
     false, kDecisionNames, 3, kAll},
    {"n_window", "window rule: frames looked back over (at most 64)", ParamKind::integer, 1.0, 64.0, false, nullptr, 0,
     kAll},
    {"spike_decay", "leaky rule: v = spike_decay * v + spike, collision when v >= n_sp", ParamKind::real, 0.0, 0.999,
     false, nullptr, 0, kAll},
    {"onoff_dc", "residual of the previous frame's ON/OFF signal", ParamKind::real, 0.0, 0.99, false, nullptr, 0,
     kOnOff},
    {"onoff_w_on", "inhibition bias of the ON pathway", ParamKind::real, 0.0, 100.0, false, nullptr, 0, kOnOff},
    {"onoff_w_off", "inhibition bias of the OFF pathway", ParamKind::real, 0.0, 100.0, false, nullptr, 0, kOnOff},
    {"onoff_tau", "delay time constant of the centre inhibition, frames (nearest 2x, diagonal 3x)", ParamKind::real,
     0.0, 1000.0, false, nullptr, 0, kOnOff},
    {"onoff_w_onoff", "supralinear ON x OFF term of S", ParamKind::real, 0.0, 100.0, false, nullptr, 0, kOnOff},
    {"onoff_c_sig", "sigmoid scale: smp = 1 / (1 + exp(-K / (n * onoff_c_sig)))", ParamKind::real, 0.0, 1e9, true,
     nullptr, 0, kOnOff},
    {"sfa_tau", "spike-frequency adaptation time constant, frames", ParamKind::real, 0.0, 1e6, false, nullptr, 0,
     kOnOff},
    {"sfa_T", "rise of smp above which adaptation passes it through", ParamKind::real, 0.0, 1.0, false, nullptr, 0,
     kOnOff},
    {"adapt_T", "FFI level (0-255 units) at which the adaptive inhibition bias reaches 1", ParamKind::real, 0.0, 255.0,
     true, nullptr, 0, kAdaptive},
    {"adapt_tau_ffi", "low-pass time constant of the FFI level, frames", ParamKind::real, 0.0, 1e6, false, nullptr, 0,
     kAdaptive},
    {"adapt_tau_e", "latency of the grouping layer at rest, frames", ParamKind::real, 0.0, 1e6, false, nullptr, 0,
     kAdaptive},
    {"dlgmd_sigma_e", "Gaussian width of the excitation, pixels", ParamKind::real, 0.1, 3.0, false, nullptr, 0, kDlgmd},
    {"dlgmd_sigma_i", "Gaussian width of the inhibition, pixels", ParamKind::real, 0.1, 3.0, false, nullptr, 0, kDlgmd},
    {"dlgmd_a", "inhibition gain", ParamKind::real, 0.0, 100.0, false, nullptr, 0, kDlgmd},
    {"dlgmd_rho1", "distance from which inhibition acts, delayed one frame, pixels", ParamKind::real, 0.0, 4.25, false,
     nullptr, 0, kDlgmd},
    {"dlgmd_rho2", "distance from which inhibition is delayed two frames, pixels", ParamKind::real, 0.0, 4.25, false,
     nullptr, 0, kDlgmd},
    {"dlgmd_T_g", "G threshold per unit of mean |P| (0-1 units)", ParamKind::real, 0.0, 1e6, false, nullptr, 0, kDlgmd},
    {"dlgmd_T_g_max", "largest G threshold", ParamKind::real, 0.0, 1.0, false, nullptr, 0, kDlgmd},
    {"dlgmd_k", "kappa = tanh(mean G per cell / dlgmd_k)", ParamKind::real, 0.0, 1e6, true, nullptr, 0, kDlgmd},
    {"horn_tau", "kappa = clamp(horn_tau / TTC, 0, 1), TTC in frames", ParamKind::real, 0.0, 1e6, true, nullptr, 0,
     kHorn},
    {"lplc_sigma", "Gaussian blur before the motion correlators, pixels", ParamKind::real, 0.3, 4.0, false, nullptr, 0,
     kLplc2},
    {"lplc_base", "distance between a motion correlator's two inputs, pixels", ParamKind::integer, 1.0, 8.0, false,
     nullptr, 0, kLplc2},
    {"lplc_k", "kappa = tanh(K / lplc_k)", ParamKind::real, 0.0, 1e6, true, nullptr, 0, kLplc2},
};
constexpr std::size_t kCount = std::size(kTable);
constexpr std::size_t kTable1Count = 10;  // W_I ... s_rule: the parameters of the first link protocol

// Where each real parameter lives; integer and choice parameters are handled by id. P is Params or const Params.
template <typename P>
auto* real_slot(P& p, std::size_t id) {
  using Slot = std::conditional_t<std::is_const_v<P>, const double, double>;
  Slot* const slots[kCount] = {&p.W_I,         &p.C_w,           &p.T_FFI,         &p.T_de,
                               &p.T_s,         &p.n_ref,         nullptr,          &p.C1,
                               &p.C2,          nullptr,          nullptr,          nullptr,
                               nullptr,        &p.spike_decay,   &p.onoff_dc,      &p.onoff_w_on,
                               &p.onoff_w_off, &p.onoff_tau,     &p.onoff_w_onoff, &p.onoff_c_sig,
                               &p.sfa_tau,     &p.sfa_T,         &p.adapt_T,       &p.adapt_tau_ffi,
                               &p.adapt_tau_e, &p.dlgmd_sigma_e, &p.dlgmd_sigma_i, &p.dlgmd_a,
                               &p.dlgmd_rho1,  &p.dlgmd_rho2,    &p.dlgmd_T_g,     &p.dlgmd_T_g_max,
                               &p.dlgmd_k,     &p.horn_tau,      &p.lplc_sigma,    nullptr,
                               &p.lplc_k};
  return id < kCount ? slots[id] : nullptr;
}

enum : std::size_t { kNsp = 6, kSRule = 9, kModel = 10, kDecision = 11, kNWindow = 12, kLplcBase = 35 };
static_assert(kTable[kLplcBase].kind == ParamKind::integer);

Expected<bool> check(const ParamInfo& info, double value) {
  if (!std::isfinite(value)) {
    return Error{info.name, "must be a finite number"};
  }
  if (info.min_exclusive ? !(value > info.min) : !(value >= info.min)) {
    if (info.min == 0.0) {
      return Error{info.name, info.min_exclusive ? "must be greater than 0" : "must not be negative"};
    }
    return Error{info.name, "is below its minimum"};
  }
  if (value > info.max) {
    return Error{info.name, "is above its maximum"};
  }
  if (info.kind != ParamKind::real && value != std::floor(value)) {
    return Error{info.name, info.kind == ParamKind::integer ? "must be an integer" : "is not a valid choice"};
  }
  return true;
}

// The rules between parameters that single ranges cannot state.
Expected<bool> check_together(const Params& p) {
  if (p.decision == DecisionRule::window && p.n_sp > p.n_window) {
    return Error{"n_sp", "must not exceed n_window with decision = window"};
  }
  // v stays below 1 / (1 - spike_decay), so a larger n_sp could never be reached.
  if (p.decision == DecisionRule::leaky && !(static_cast<double>(p.n_sp) * (1.0 - p.spike_decay) < 1.0)) {
    return Error{"n_sp", "must be below 1 / (1 - spike_decay) with decision = leaky"};
  }
  if (p.model == Model::dlgmd && !(p.dlgmd_rho1 <= p.dlgmd_rho2)) {
    return Error{"dlgmd_rho2", "must not be below dlgmd_rho1"};
  }
  return true;
}

}  // namespace

Params default_params(Model model) {
  Params p;
  p.model = model;
  switch (model) {
    case Model::paper: break;
    case Model::onoff:
    case Model::adaptive:
      // docs/models/onoff.md: G counts where G >= 30 (Fu et al.'s C_de * G >= T_de with 0.5 and 15); a spike where
      // the adapted sigmoid output passes 0.78, which is kappa = 2 * (0.78 - 0.5) = 0.56.
      p.T_de = 30.0;
      p.T_s = 56.0;
      p.T_FFI = 90.0;
      break;
    case Model::dlgmd: p.T_s = 50.0; break;
    case Model::horn: p.T_s = 100.0; break;
    case Model::lplc2:
      // docs/models/lplc2.md: a spike where K >= lplc_k * atanh(0.5) = 5.5, two in a row, and the FFI alarm at a mean
      // |P| of 15 (whole-view change: exposure steps, cuts, violent shake).
      p.T_s = 50.0;
      p.n_sp = 2;
      p.T_FFI = 15.0;
      break;
  }
  return p;
}

const char* model_name(Model model) {
  const auto m = static_cast<std::size_t>(model);
  return m < std::size(kModelNames) ? kModelNames[m] : "unknown";
}

std::span<const ParamInfo> param_table() {
  return kTable;
}

bool listed(const Params& params, std::size_t id) {
  if (id >= kCount || !used_by(kTable[id], params.model)) {
    return false;
  }
  return id < kTable1Count || params.model != Model::paper || get_param(params, id) != get_param(Params{}, id);
}

const ParamInfo* find_param(std::string_view name) {
  for (const ParamInfo& info : kTable) {
    if (name == info.name) {
      return &info;
    }
  }
  return nullptr;
}

double get_param(const Params& params, std::size_t id) {
  switch (id) {
    case kNsp: return params.n_sp;
    case kSRule: return static_cast<double>(params.s_rule);
    case kModel: return static_cast<double>(params.model);
    case kDecision: return static_cast<double>(params.decision);
    case kNWindow: return params.n_window;
    case kLplcBase: return params.lplc_base;
    default: {
      const double* slot = real_slot(params, id);
      return slot != nullptr ? *slot : 0.0;
    }
  }
}

Expected<bool> set_param(Params& params, std::size_t id, double value) {
  if (id >= kCount) {
    return Error{"parameter", "unknown parameter id"};
  }
  Expected<bool> ok = check(kTable[id], value);
  if (!ok) {
    return ok;
  }
  switch (id) {
    case kNsp: params.n_sp = static_cast<int>(value); break;
    case kSRule: params.s_rule = static_cast<SRule>(static_cast<int>(value)); break;
    case kModel: params.model = static_cast<Model>(static_cast<int>(value)); break;
    case kDecision: params.decision = static_cast<DecisionRule>(static_cast<int>(value)); break;
    case kNWindow: params.n_window = static_cast<int>(value); break;
    case kLplcBase: params.lplc_base = static_cast<int>(value); break;
    default:
      if (double* slot = real_slot(params, id)) {
        *slot = value;
      }
      break;
  }
  return true;
}

Expected<bool> set_param_choice(Params& params, std::size_t id, std::string_view value) {
  if (id >= kCount || kTable[id].kind != ParamKind::choice) {
    return Error{"parameter", "is not a choice parameter"};
  }
  const ParamInfo& info = kTable[id];
  for (std::size_t k = 0; k < info.choice_count; ++k) {
    if (value == info.choices[k]) {
      return set_param(params, id, static_cast<double>(k));
    }
  }
  switch (id) {
    case kModel: return Error{info.name, "must be paper, onoff, adaptive, dlgmd, horn or lplc2"};
    case kDecision: return Error{info.name, "must be consecutive, window or leaky"};
    default: return Error{info.name, "must be literal or rectified"};
  }
}

Expected<bool> validate(const Params& params) {
  const Params defaults{};
  for (std::size_t id = 0; id < kCount; ++id) {
    const double value = get_param(params, id);
    Expected<bool> ok = check(kTable[id], value);
    if (!ok) {
      return ok;
    }
    if (!used_by(kTable[id], params.model) && value != get_param(defaults, id)) {
      return Error{kTable[id].name, "is not a parameter of the selected model (see docs/models/)"};
    }
  }
  return check_together(params);
}

std::uint32_t param_hash(const Params& params) {
  const Params defaults{};
  std::uint32_t hash = 2166136261U;
  for (std::size_t id = 0; id < kCount; ++id) {
    const double value = get_param(params, id);
    if (id >= kTable1Count && value == get_param(defaults, id)) {
      continue;
    }
    unsigned char bytes[sizeof(double) + 1];
    std::memcpy(bytes, &value, sizeof value);
    bytes[sizeof value] = static_cast<unsigned char>(id);  // tells a later parameter's value from another's
    for (std::size_t b = 0; b < (id >= kTable1Count ? sizeof bytes : sizeof value); ++b) {
      hash = (hash ^ bytes[b]) * 16777619U;
    }
  }
  return hash;
}

}  // namespace lgmd
