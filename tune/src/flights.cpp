#include "lgmd/tune/flights.hpp"

#include <algorithm>
#include <cmath>

#include "lgmd/eval/metrics.hpp"
#include "lgmd/eval/parallel.hpp"
#include "lgmd/sim/trials.hpp"

namespace lgmd::tune {

sim::Scenario obstacle_free_twin(const sim::Scenario& scenario) {
  sim::Scenario twin = scenario;
  twin.scene.obstacles.clear();
  twin.name = scenario.name + "-empty";
  return twin;
}

std::vector<Metrics> flight_metrics(const FlightTuneConfig& config, std::span<const Params> sets, std::uint64_t seed) {
  const auto runs = static_cast<std::size_t>(config.runs);
  // (set, scenario or twin, run) flattened so that every thread stays busy; each task writes its own slot.
  std::vector<sim::TrialOutcome> out(sets.size() * 2 * runs);
  eval::parallel_for(out.size(), config.jobs, [&](std::size_t task) {
    const std::size_t s = task / (2 * runs);
    const bool twin = (task / runs) % 2 == 1;
    const std::size_t r = task % runs;
    sim::Scenario base = twin ? config.twin : config.scenario;
    base.detector = sets[s];
    const sim::TrialSetup setup = sim::draw_trial(base, seed, r);
    out[task] = sim::run_trial(base, setup);
  });
  std::vector<Metrics> metrics;
  for (std::size_t s = 0; s < sets.size(); ++s) {
    const auto begin = out.begin() + static_cast<std::ptrdiff_t>(s * 2 * runs);
    const sim::TrialsStats with = sim::summarise({begin, begin + static_cast<std::ptrdiff_t>(runs)});
    const sim::TrialsStats without =
        sim::summarise({begin + static_cast<std::ptrdiff_t>(runs), begin + static_cast<std::ptrdiff_t>(2 * runs)});
    Metrics m;
    m.success_rate = with.success_rate;
    m.false_avoid_rate = without.false_avoid_rate;
    m.median_detection_m = with.detection_distance_median_m;
    m.margin = with.min_clearance_median_m;
    m.summary.clips = static_cast<int>(2 * runs);
    m.summary.collision_clips = static_cast<int>(runs);
    m.summary.non_collision_clips = static_cast<int>(runs);
    m.summary.hits = static_cast<int>(std::lround(with.success_rate * static_cast<double>(runs)));
    m.summary.false_alarms = static_cast<int>(std::lround(without.false_avoid_rate * static_cast<double>(runs)));
    m.summary.hit_rate = with.success_rate;
    m.summary.false_alarm_rate = without.false_avoid_rate;
    metrics.push_back(m);
  }
  return metrics;
}

FlightTuneResult run_flight_tune(const FlightTuneConfig& config) {
  FlightTuneResult r;
  if (config.progress) {
    config.progress("searching over " + std::to_string(config.runs) + " runs of " + config.scenario.name + " and " +
                    config.twin.name + " per parameter set");
  }
  int generation = 0;
  r.search = search(config.space, config.objective, config.baseline, config.search, [&](std::span<const Params> sets) {
    if (config.progress) {
      config.progress("generation " + std::to_string(generation++) + ": " + std::to_string(sets.size()) + " sets");
    }
    return flight_metrics(config, sets, config.search.seed);
  });
  r.best = r.search.history[r.search.best].params;
  r.train_best = r.search.history[r.search.best].metrics;
  if (config.progress) {
    config.progress("test runs (other draws) of the best set and the baseline");
  }
  const Params pair[] = {r.best, config.baseline};
  const std::vector<Metrics> test = flight_metrics(config, pair, config.test_seed);
  r.test_best = test[0];
  r.test_baseline = test[1];
  const Params base[] = {config.baseline};
  r.train_baseline = flight_metrics(config, base, config.search.seed)[0];
  return r;
}

}  // namespace lgmd::tune
