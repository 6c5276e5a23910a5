// What `lgmd tune` optimises: a lexicographic list of terms over the clips' summary, then tie-breakers.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "lgmd/eval/metrics.hpp"

namespace lgmd::tune {

/// A bad --objective. what() is one line.
class ObjectiveError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// One term, bigger is better once scored.
struct ObjectiveTerm {
  enum class Kind { far_at_most, hit, lead, far, balanced, success, false_avoid } kind = Kind::hit;
  double bound = 0.0;  ///< far_at_most / false_avoid with a bound: the constraint's bound
  bool bounded = false;
};

/// Metrics of one parameter set on a set of clips (or flights).
struct Metrics {
  eval::Summary summary;  ///< clip mode: hits, false alarms, lead times
  double margin = 0.0;    ///< mean spike margin on collision clips minus that on the others, in [-2, 2]
  // Flight mode (lgmd tune --flights): success rate on the scenario, false-avoid rate on its empty twin.
  double success_rate = 0.0;
  double false_avoid_rate = 0.0;
  double median_detection_m = 0.0;  ///< median first-detection distance of the scenario's flights
};

/// The parsed objective. Default: "far<=0.05,hit,lead": false-alarm rate at most 5%, then hit rate, then
/// median lead time. Terms, in priority order, comma separated:
///   far<=X   -max(0, false-alarm rate - X): a constraint, all sets meeting it tie
///   hit      hit rate                     far    -false-alarm rate
///   lead     median lead time, seconds (frames if the frame rate is unknown; -1e6 if no hit has one)
///   balanced hit rate - false-alarm rate (Youden's J)
///   success  flights: success rate        fav<=X / fav   flights: false-avoid rate constraint / term
/// After the stated terms come two tie-breakers: the spike margin (Metrics::margin), then staying inside
/// the space (the optimiser's boundary penalty).
struct Objective {
  std::vector<ObjectiveTerm> terms;
  std::string text;

  /// The terms' scores for `m`, in priority order (bigger is better), without the tie-breakers.
  [[nodiscard]] std::vector<double> score(const Metrics& m) const;
};

Objective parse_objective(std::string_view text);

/// The default for clips ("far<=0.05,hit,lead") and for flights ("fav<=0.05,success").
inline constexpr std::string_view kDefaultObjective = "far<=0.05,hit,lead";
inline constexpr std::string_view kDefaultFlightObjective = "fav<=0.05,success";

/// Lexicographic comparison of two score vectors of equal length: true if a is strictly better.
bool better(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace lgmd::tune
