#include "lgmd/core/params.hpp"

#include <cmath>
#include <cstring>
#include <limits>

namespace lgmd {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kSRuleNames[] = {"literal", "rectified"};

// Order is the parameter id used by the link protocol: append only, never reorder.
constexpr ParamInfo kTable[] = {
    {"W_I", "inhibition coefficient (S = E - W_I * I)", ParamKind::real, 0.0, 1e6, false, nullptr, 0},
    {"C_w", "grouping decay (omega = 0.01 + max|Ce| / C_w)", ParamKind::real, 0.0, 1e9, true, nullptr, 0},
    {"T_FFI", "FFI threshold: mean |luminance change| of the previous frame, 0-255 units", ParamKind::real, 0.0, 255.0,
     false, nullptr, 0},
    {"T_de", "grouping-layer threshold on G", ParamKind::real, 0.0, 1e12, false, nullptr, 0},
    {"T_s", "spiking threshold on the 0-100 scale of 100 * kappa", ParamKind::real, 0.0, 100.0, false, nullptr, 0},
    {"n_ref", "reference cell count (the paper's n_cell, 72 x 99 = 7128)", ParamKind::real, 0.0, 1e9, true, nullptr, 0},
    {"n_sp", "consecutive spiking frames for a collision", ParamKind::integer, 1.0, 1e6, false, nullptr, 0},
    {"C1", "normalisation offset: kappa = tanh((sqrt(K * n_ref / n) - C1) / C2)", ParamKind::real, -1e9, 1e9, false,
     nullptr, 0},
    {"C2", "normalisation scale", ParamKind::real, 0.0, 1e9, true, nullptr, 0},
    {"s_rule", "S where E and I agree in sign: literal (E - W_I*I) or rectified (no sign change)", ParamKind::choice,
     0.0, 1.0, false, kSRuleNames, 2},
};

double* real_slot(Params& p, std::size_t id) {
  switch (id) {
    case 0: return &p.W_I;
    case 1: return &p.C_w;
    case 2: return &p.T_FFI;
    case 3: return &p.T_de;
    case 4: return &p.T_s;
    case 5: return &p.n_ref;
    case 7: return &p.C1;
    case 8: return &p.C2;
    default: return nullptr;
  }
}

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

}  // namespace

std::span<const ParamInfo> param_table() {
  return kTable;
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
    case 0: return params.W_I;
    case 1: return params.C_w;
    case 2: return params.T_FFI;
    case 3: return params.T_de;
    case 4: return params.T_s;
    case 5: return params.n_ref;
    case 6: return params.n_sp;
    case 7: return params.C1;
    case 8: return params.C2;
    case 9: return static_cast<double>(params.s_rule);
    default: return 0.0;
  }
}

Expected<bool> set_param(Params& params, std::size_t id, double value) {
  if (id >= std::size(kTable)) {
    return Error{"parameter", "unknown parameter id"};
  }
  Expected<bool> ok = check(kTable[id], value);
  if (!ok) {
    return ok;
  }
  switch (id) {
    case 6: params.n_sp = static_cast<int>(value); break;
    case 9: params.s_rule = static_cast<SRule>(static_cast<int>(value)); break;
    default:
      if (double* slot = real_slot(params, id)) {
        *slot = value;
      }
      break;
  }
  return true;
}

Expected<bool> set_param_choice(Params& params, std::size_t id, std::string_view value) {
  if (id >= std::size(kTable) || kTable[id].kind != ParamKind::choice) {
    return Error{"parameter", "is not a choice parameter"};
  }
  const ParamInfo& info = kTable[id];
  for (std::size_t k = 0; k < info.choice_count; ++k) {
    if (value == info.choices[k]) {
      return set_param(params, id, static_cast<double>(k));
    }
  }
  return Error{info.name, "must be literal or rectified"};
}

Expected<bool> validate(const Params& params) {
  for (std::size_t id = 0; id < std::size(kTable); ++id) {
    Expected<bool> ok = check(kTable[id], get_param(params, id));
    if (!ok) {
      return ok;
    }
  }
  return true;
}

std::uint32_t param_hash(const Params& params) {
  std::uint32_t hash = 2166136261U;
  for (std::size_t id = 0; id < std::size(kTable); ++id) {
    const double value = get_param(params, id);
    unsigned char bytes[sizeof(double)];
    std::memcpy(bytes, &value, sizeof value);
    for (unsigned char byte : bytes) {
      hash = (hash ^ byte) * 16777619U;
    }
  }
  return hash;
}

}  // namespace lgmd
