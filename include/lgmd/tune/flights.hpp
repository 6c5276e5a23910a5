// `lgmd tune --flights`: the search over simulated closed-loop flights (lgmd trials) instead of clips.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "lgmd/sim/scenario.hpp"
#include "lgmd/tune/tuner.hpp"

namespace lgmd::tune {

struct FlightTuneConfig {
  sim::Scenario scenario;  ///< with its obstacle
  sim::Scenario twin;      ///< the same without obstacles (false avoids)
  int runs = 8;            ///< randomised runs per parameter set, of each scenario
  SearchSpace space = default_space();
  Objective objective = parse_objective(kDefaultFlightObjective);
  SearchOptions search{};
  Params baseline{};
  unsigned jobs = 0;
  std::uint64_t test_seed = 0;  ///< the test runs' base seed (other draws than the search's)
  std::function<void(const std::string&)> progress;
};

/// The scenario with every obstacle removed.
sim::Scenario obstacle_free_twin(const sim::Scenario& scenario);

/// `runs` trials (lgmd trials' draws with base seed `seed`) of the scenario and of its twin with `params`
/// as the detector: success_rate and median_detection_m from the scenario, false_avoid_rate from the twin;
/// summary.hit_rate / false_alarm_rate carry the same two rates (for the plots), margin the median least
/// clearance (m) as a tie-breaker.
std::vector<Metrics> flight_metrics(const FlightTuneConfig& config, std::span<const Params> sets, std::uint64_t seed);

struct FlightTuneResult {
  SearchResult search;
  Params best{};
  Metrics train_best, train_baseline, test_best, test_baseline;
};

/// Searches on runs drawn with the search seed, then flies the best and the baseline on `test_seed`'s runs.
FlightTuneResult run_flight_tune(const FlightTuneConfig& config);

}  // namespace lgmd::tune
