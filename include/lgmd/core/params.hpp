// The detector's parameters (docs/model.md, Table 1; the opt-in models of docs/models/), their registry and their
// validation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "lgmd/core/error.hpp"

namespace lgmd {

/// How S is formed where excitation and inhibition have the same sign (docs/model.md M4).
enum class SRule : std::uint8_t {
  literal = 0,    ///< S = E - W_I * I (eqs. 6-7 as printed; may change sign)
  rectified = 1,  ///< S = sign(E) * max(0, |E| - W_I * |I|)
};

/// The network that turns frames into kappa (docs/models/README.md). paper is Zhao et al. (2018), the default.
enum class Model : std::uint8_t {
  paper = 0,     ///< Zhao et al. 2018, Table 1 (docs/model.md)
  onoff = 1,     ///< ON/OFF pathways with spike-frequency adaptation (Fu et al. 2018), docs/models/onoff.md
  adaptive = 2,  ///< onoff with FFI-adaptive inhibition and latency (Fu et al. 2019), docs/models/adaptive.md
  dlgmd = 3,     ///< distributed presynaptic connections (Zhao et al. 2023), docs/models/dlgmd.md
  horn = 4,      ///< time to contact from brightness derivatives (Horn et al. 2007), docs/models/horn.md
  lplc2 = 5,     ///< radial motion opponency on motion correlators (Klapoetke et al. 2017), docs/models/lplc2.md
};
/// The number of models (one past the last enumerator).
inline constexpr int kModelCount = 6;

/// How spikes become a collision (docs/models/decision.md). Usable with every model.
enum class DecisionRule : std::uint8_t {
  consecutive = 0,  ///< the paper's: the last n_sp frames all spiked
  window = 1,       ///< at least n_sp of the last n_window frames spiked
  leaky = 2,        ///< v_f = spike_decay * v_{f-1} + spike_f reaches n_sp
};

/// Table 1 of Zhao et al. (2018), with the names used in files and on the command line, then the decision rule and
/// the parameters of the other models (each used only by its model; see its page in docs/models/).
struct Params {
  double W_I = 1.0;     ///< inhibition coefficient
  double C_w = 4.0;     ///< grouping decay
  double T_FFI = 90.0;  ///< FFI threshold, mean |luminance change| in 0-255 units
  double T_de = 500.0;  ///< grouping-layer threshold
  double T_s = 35.0;    ///< spiking threshold on the 0-100 scale of 100 * kappa
  double n_ref = 7128;  ///< reference cell count (the paper's n_cell, 72 x 99)
  int n_sp = 5;         ///< consecutive spikes for a collision
  double C1 = 150.0;    ///< normalisation offset
  double C2 = 80.0;     ///< normalisation scale
  SRule s_rule = SRule::literal;

  Model model = Model::paper;
  DecisionRule decision = DecisionRule::consecutive;
  int n_window = 10;         ///< window rule: frames looked back over
  double spike_decay = 0.8;  ///< leaky rule: per-frame decay of the spike integrator

  // onoff and adaptive (docs/models/onoff.md, adaptive.md). Times are in frames.
  double onoff_dc = 0.1;       ///< residual of the previous frame's ON/OFF signal
  double onoff_w_on = 1.0;     ///< inhibition bias of the ON pathway
  double onoff_w_off = 0.5;    ///< inhibition bias of the OFF pathway
  double onoff_tau = 1.8;      ///< delay time constant of the centre inhibition (neighbours: 2x, 3x)
  double onoff_w_onoff = 0.0;  ///< supralinear ON x OFF term of S
  double onoff_c_sig = 1.0;    ///< sigmoid scale of the mean G per cell
  double sfa_tau = 24.0;       ///< spike-frequency adaptation time constant
  double sfa_T = 0.003;        ///< rise of the sigmoid output above which SFA passes it through
  double adapt_T = 10.0;       ///< adaptive: FFI level (0-255 units) at which the inhibition bias reaches 1
  double adapt_tau_ffi = 2.7;  ///< adaptive: low-pass time constant of the FFI level
  double adapt_tau_e = 0.3;    ///< adaptive: latency of the grouping layer, shortened as FFI rises

  // dlgmd (docs/models/dlgmd.md). Distances in pixels on a 7 x 7 neighbourhood.
  double dlgmd_sigma_e = 1.0;  ///< Gaussian width of the excitation
  double dlgmd_sigma_i = 2.0;  ///< Gaussian width of the inhibition
  double dlgmd_a = 1.5;        ///< inhibition gain
  double dlgmd_rho1 = 1.5;     ///< inhibition starts at this distance, delayed one frame
  double dlgmd_rho2 = 2.5;     ///< from this distance on, delayed two frames
  double dlgmd_T_g = 0.2;      ///< G threshold per unit of mean |P| (0-1 units)
  double dlgmd_T_g_max = 0.3;  ///< largest G threshold
  double dlgmd_k = 0.01;       ///< kappa = tanh(mean G per cell / dlgmd_k)

  // horn (docs/models/horn.md).
  double horn_tau = 30.0;  ///< kappa = clamp(horn_tau / TTC): 1 at a time to contact of horn_tau frames

  // lplc2 (docs/models/lplc2.md). Distances in pixels.
  double lplc_sigma = 1.0;  ///< Gaussian blur before the motion correlators
  int lplc_base = 2;        ///< distance between the two inputs of a motion correlator
  double lplc_k = 10.0;     ///< kappa = tanh(K / lplc_k)
  friend bool operator==(const Params&, const Params&) = default;
};

/// The parameters `model` starts from: Table 1 for the paper's network, each model's page's defaults otherwise.
Params default_params(Model model);

/// "paper", "onoff", ...
const char* model_name(Model model);

/// The kind of value a parameter holds.
enum class ParamKind : std::uint8_t { real, integer, choice };

/// One registered parameter: registered once, used for files, --set, validation and the link.
struct ParamInfo {
  const char* name;         ///< exactly as in docs/model.md's Table 1
  const char* description;  ///< one line, with units
  ParamKind kind;
  double min;                  ///< smallest valid value
  double max;                  ///< largest valid value
  bool min_exclusive;          ///< the value must be strictly greater than min
  const char* const* choices;  ///< for ParamKind::choice: the names of values 0, 1, ...
  std::size_t choice_count;
  std::uint8_t models;  ///< the models that use it: bit m set for Model m
};

/// Whether parameter `info` is used by `model`.
inline bool used_by(const ParamInfo& info, Model model) {
  return (info.models >> static_cast<int>(model) & 1U) != 0;
}

/// All parameters, in a fixed order (the order of Table 1, then s_rule, then the later ones). Index = parameter id.
std::span<const ParamInfo> param_table();

/// Whether parameter `id` belongs in a listing of `params` (a parameter file, a report): the parameters its model
/// uses, where for the paper's model those after s_rule only when they differ from their defaults, so that a
/// Table 1 listing keeps its Table 1 form.
bool listed(const Params& params, std::size_t id);

/// The registry entry named `name`, or nullptr.
const ParamInfo* find_param(std::string_view name);

/// Reads a parameter as a number (choices as their index). Precondition: id < param_table().size().
double get_param(const Params& params, std::size_t id);

/// Sets one parameter from a number after checking it against its entry (finite, in range,
/// integral where it must be). On error `params` is unchanged.
Expected<bool> set_param(Params& params, std::size_t id, double value);

/// Sets a choice parameter by the name of its value ("rectified").
Expected<bool> set_param_choice(Params& params, std::size_t id, std::string_view value);

/// Checks every parameter against its entry, that the parameters `params.model` does not use keep their values of
/// Params{}, and the rules that tie parameters together. Returns the first problem found.
Expected<bool> validate(const Params& params);

/// A 32-bit FNV-1a hash of the parameter values, to tell parameter sets apart (link heartbeat). Parameters after
/// s_rule enter it only where they differ from the paper's defaults, so Table 1-era hashes are unchanged.
std::uint32_t param_hash(const Params& params);

}  // namespace lgmd
