// The outputs of `lgmd tune`: tune.json, tune.md and the figures' specs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lgmd/tune/cross_validation.hpp"

namespace lgmd::tune {

/// What was tuned, for the report's header.
struct ReportHeader {
  std::string manifest;
  std::string resize;   ///< "99x72" or empty
  std::string command;  ///< the command line, to reproduce the run
  double seconds = 0.0;
};

/// A metrics object: {clips, collision_clips, hits, non_collision_clips, false_alarms, hit_rate,
/// false_alarm_rate, median_lead_frames, median_lead_s (null if undefined), margin}.
nlohmann::json metrics_json(const Metrics& m);

/// Everything: header, space, objective, scheme, warnings, per fold (test clips, best params, train/test
/// metrics tuned and baseline), pooled test metrics, the final search's candidates (params, metrics,
/// score), best params, sensitivity curves.
nlohmann::json tune_json(const TuneResult& r, const TuneConfig& config, const ReportHeader& header);

/// The Markdown report: warnings first, then the train/test table, the per-fold table, the parameters
/// against the baseline, and links to the figures (candidates.png, lead_times.png, sensitivity.png).
std::string tune_markdown(const TuneResult& r, const TuneConfig& config, const ReportHeader& header);

/// Specs for the plot script's tune modes (plots/lgmd_plot.py tune-candidates, tune-lead, tune-sensitivity),
/// with `outputs` set to the given image paths.
nlohmann::json candidates_plot_spec(const TuneResult& r, const std::vector<std::string>& outputs);
nlohmann::json lead_plot_spec(const TuneResult& r, const std::vector<std::string>& outputs);
nlohmann::json sensitivity_plot_spec(const TuneResult& r, const TuneConfig& config,
                                     const std::vector<std::string>& outputs);

}  // namespace lgmd::tune
