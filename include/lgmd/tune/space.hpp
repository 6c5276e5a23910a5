// The search space of `lgmd tune`: which detector parameters are searched, over which ranges.
#pragma once

#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "lgmd/core/params.hpp"

namespace lgmd::tune {

/// A bad space file. what() is one line: "space.toml:3: T_de: min must be below max".
class SpaceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One searched parameter. The optimiser works in the unit interval [0, 1]; `decode` maps a unit
/// coordinate to the parameter's value (linearly or logarithmically between lo and hi; integers and
/// choices by rounding to the nearest allowed value).
struct Dimension {
  std::size_t param = 0;     ///< index into param_table()
  double lo = 0.0;           ///< smallest value (real, integer)
  double hi = 1.0;           ///< largest value
  bool log_scale = false;    ///< uniform in log(value) instead of value (needs lo > 0)
  std::vector<int> choices;  ///< choice parameters: the allowed value indices, in order
  [[nodiscard]] std::string_view name() const;
  /// The parameter value at unit coordinate `u` (clamped to [0, 1] first).
  [[nodiscard]] double decode(double u) const;
  /// The unit coordinate of `value` (clamped into the range; a choice not allowed maps to its first).
  [[nodiscard]] double encode(double value) const;
};

/// The searched parameters plus fixed values applied to the base parameters before searching.
struct SearchSpace {
  std::vector<Dimension> dims;
  Params fixed{};                        ///< base parameters with the space file's fixed values applied
  std::vector<std::string> fixed_names;  ///< parameters the file fixed, in file order

  /// `fixed` with every dimension set from `unit` (one coordinate per dimension).
  [[nodiscard]] Params decode(std::span<const double> unit) const;
  /// The unit coordinates of `params` (clamped into the space).
  [[nodiscard]] std::vector<double> encode(const Params& params) const;
};

/// The space of base.model, on top of `base`. paper: T_de [20, 2000] log, C1 [0, 300], C2 [10, 300] log,
/// T_s [5, 95], n_sp [1, 10], T_FFI [5, 255] log, W_I [0, 2], s_rule {literal, rectified}. onoff, adaptive:
/// T_de [1, 300] log, onoff_w_on and onoff_w_off [0, 3], sfa_tau [2, 100] log, T_s [20, 92]; dlgmd: dlgmd_a [0, 4],
/// dlgmd_T_g [0.01, 2] log, dlgmd_k [0.0005, 0.1] log, T_s [5, 95]; horn: T_s [5, 100]; lplc2: lplc_sigma
/// [0.5, 2], T_s [5, 95]; each of these five then n_sp [1, 10], T_FFI [5, 255] log and decision
/// {consecutive, window}.
SearchSpace default_space(const Params& base = {});

/// Parses a space file. Each top-level key is a parameter name:
///   T_de = [20, 2000]                               searched linearly between the bounds
///   C2 = { min = 10, max = 300, scale = "log" }     "linear" (default) or "log"
///   s_rule = ["literal", "rectified"]               a choice among these values
///   T_FFI = 60                                      fixed (not searched), as in a params file
/// Bounds must lie inside the parameter's valid range. `base` gives the unsearched parameters.
SearchSpace parse_space_toml(std::string_view text, std::string_view source, const Params& base = {});

/// Reads and parses a space file.
SearchSpace load_space_file(const std::string& path, const Params& base = {});

/// The space as TOML text in the format parse_space_toml reads (for the report and round trips).
std::string space_to_toml(const SearchSpace& space);

}  // namespace lgmd::tune
