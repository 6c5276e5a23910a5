// The whole `lgmd tune` procedure on cached clips: split, search on each training set, score on its test
// set, then the final search and the sensitivity sweeps.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "lgmd/tune/clip_cache.hpp"
#include "lgmd/tune/split.hpp"
#include "lgmd/tune/tuner.hpp"

namespace lgmd::tune {

struct TuneConfig {
  SearchSpace space = default_space();
  Objective objective = parse_objective(kDefaultObjective);
  SearchOptions search{};
  Params baseline{};     ///< what the tuned sets are compared with (Table 1 unless --params)
  unsigned jobs = 0;     ///< threads; results do not depend on it
  int folds = 3;         ///< k-fold when holdout == 0; clips count for leave-one-out; 0 or 1 = no split
  double holdout = 0.0;  ///< > 0: one stratified held-out split of this fraction instead of k folds
  int sensitivity_points = 9;
  std::function<void(const std::string&)> progress;  ///< called with one line per stage (may be empty)
};

/// One training/test split and what the search made of it.
struct FoldResult {
  Split split;
  SearchResult search;
  Metrics train_best, test_best, train_baseline, test_baseline;
  std::vector<ClipOutcome> test_best_outcomes, test_baseline_outcomes;
};

struct TuneResult {
  std::string scheme;             ///< "3-fold", "leave-one-out", "held-out 30%", "none"
  std::vector<eval::Clip> clips;  ///< the usable clips; Split indices refer to this list
  std::vector<FoldResult> folds;
  /// Pooled over the folds' test sets (each clip is tested once in k-fold): tuned vs baseline.
  Metrics pooled_test_best, pooled_test_baseline;
  std::vector<ClipOutcome> pooled_test_best_outcomes, pooled_test_baseline_outcomes;
  /// The shipped parameters: searched on all clips (k-fold, none) or on the training set (held-out).
  std::vector<std::size_t> final_train;
  SearchResult final_search;
  Params best{};
  Metrics final_train_best, final_train_baseline;
  std::vector<SensitivityCurve> sensitivity;  ///< around `best`, on final_train
  std::vector<std::string> warnings;
  std::vector<std::string> skipped;  ///< clips left out because they could not be read ("name: reason")
};

/// Runs the procedure. Clips with an error are left out (and listed). Throws std::invalid_argument when no
/// usable clip is left or the split cannot be made.
TuneResult run_tune(const std::vector<CachedClip>& clips, const TuneConfig& config);

}  // namespace lgmd::tune
