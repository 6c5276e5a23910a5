// The evaluation's outputs: evaluation.json and a Markdown table.
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "lgmd/core/params.hpp"
#include "lgmd/eval/metrics.hpp"

namespace lgmd::eval {

/// What was evaluated, for the report's header.
struct ReportContext {
  std::string manifest;  ///< the manifest file or stimulus folder
  std::string resize;    ///< "99x72", or empty for the clips' own size
  Params params{};
};

/// {"manifest", "resize" (null if none), "params" {Table 1 name: value, s_rule: name}, "clips" [per clip:
/// path, name, kind, collision, contact_frame, frames, fps, alarm, first_collision (-1), lead_frames,
/// lead_s (null if unknown), outcome ("hit", "late", "miss", "false alarm", "correct rejection", "error"),
/// spike_frames, ffi_alarm_frames, max_kappa, max_ffi, error], "summary" {clips, errors, collision_clips,
/// hits, late, misses, non_collision_clips, false_alarms, hit_rate, false_alarm_rate, median_lead_frames,
/// median_lead_s (null if undefined)}}.
nlohmann::json evaluation_json(std::span<const ClipResult> results, const Summary& summary,
                               const ReportContext& context);

/// A Markdown table of the clips followed by the summary lines.
std::string markdown_report(std::span<const ClipResult> results, const Summary& summary, const ReportContext& context);

/// "hit", "late", "miss", "false alarm", "correct rejection" or "error".
std::string outcome(const ClipResult& result);

/// The parameters as a JSON object with Table 1 names.
nlohmann::json params_json(const Params& params);

}  // namespace lgmd::eval
