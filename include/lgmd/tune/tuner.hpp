// The search: CMA-ES over a SearchSpace, each candidate scored by an Objective on an evaluation callback.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "lgmd/core/params.hpp"
#include "lgmd/tune/objective.hpp"
#include "lgmd/tune/space.hpp"

namespace lgmd::tune {

struct SearchOptions {
  int budget = 200;  ///< parameter sets evaluated, the start point included
  std::uint64_t seed = 1;
  double sigma0 = 0.3;  ///< initial step size in the unit cube (the tutorial: about a third of the range)
  int lambda = 0;       ///< population; 0 = the tutorial's default 4 + floor(3 ln n)
};

/// One evaluated parameter set.
struct Candidate {
  Params params{};
  std::vector<double> unit;  ///< the optimiser's point (before clamping to the unit cube)
  Metrics metrics;
  std::vector<double> score;  ///< objective terms, then margin, then -boundary penalty
  int generation = -1;        ///< -1 for the start point
  int restart = 0;
  /// The detector refuses this combination (a rule tying parameters together, e.g. n_sp at or above
  /// 1 / (1 - spike_decay) with decision = leaky): not run, ranked below every set that ran.
  bool refused = false;
};

struct SearchResult {
  std::vector<Candidate> history;  ///< in evaluation order
  std::size_t best = 0;            ///< index into history of the best candidate (the earliest among equals)
  int restarts = 0;
};

/// Scores parameter sets: returns one Metrics per set (may run them in parallel).
using Evaluator = std::function<std::vector<Metrics>(std::span<const Params>)>;

/// CMA-ES from `start` (encoded into the space) for `budget` evaluations. Points outside the unit cube are
/// evaluated at the nearest point inside it and ranked with the squared distance as the last tie-breaker
/// (the tutorial's repair with penalty); integer and choice parameters are rounded. A set that `validate` refuses
/// is not evaluated and ranks last (Candidate::refused). When the distribution's
/// largest standard deviation falls below 1e-3 (converged), it restarts from the best point with a doubled
/// population (IPOP). Deterministic for a seed: the evaluator must be.
SearchResult search(const SearchSpace& space, const Objective& objective, const Params& start,
                    const SearchOptions& options, const Evaluator& evaluate);

/// The full score of a candidate (objective terms, margin, -penalty).
std::vector<double> full_score(const Objective& objective, const Metrics& metrics, double penalty);

/// One parameter varied over its range with the others held at a point.
struct SensitivityCurve {
  std::size_t dim = 0;
  std::vector<double> values;
  std::vector<Metrics> metrics;
};

/// For each dimension, `points` values spread over its range (every choice / integer if fewer), the rest
/// of `at` unchanged. Values that make a set `validate` refuses are left out of the curve.
std::vector<SensitivityCurve> sensitivity(const SearchSpace& space, const Params& at, int points,
                                          const Evaluator& evaluate);

}  // namespace lgmd::tune
