// Scoring the detector's records against a clip's label, and the overall rates.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lgmd/core/record.hpp"
#include "lgmd/eval/manifest.hpp"

namespace lgmd::eval {

/// The outcome on one clip.
struct ClipResult {
  Clip clip;
  std::int64_t frames = 0;
  double fps = 0.0;                ///< from the source; 0 when unknown (no lead time in seconds then)
  bool alarm = false;              ///< at least one frame with collision = 1
  int first_collision = -1;        ///< first frame with collision = 1, else -1
  std::optional<int> lead_frames;  ///< contact_frame - first_collision, where both are known
  std::optional<double> lead_s;    ///< lead_frames / fps
  bool hit = false;                ///< collision clip, alarm, and not after the contact frame
  bool late = false;               ///< collision clip whose first alarm came after the contact frame
  bool false_alarm = false;        ///< alarm on a clip without collision
  std::int64_t spike_frames = 0;
  std::int64_t ffi_alarm_frames = 0;
  double max_kappa = 0.0;
  double max_ffi = 0.0;
  std::string error;  ///< non-empty when the clip could not be (fully) processed
};

/// Scores `records` (one per frame, in order) against `clip`'s label.
ClipResult score_clip(const Clip& clip, std::span<const Record> records, double fps);

/// Overall figures. Rates are nullopt when their denominator is 0; clips with an error are excluded.
struct Summary {
  int clips = 0;
  int errors = 0;
  int collision_clips = 0;
  int hits = 0;
  int late = 0;
  int misses = 0;  ///< collision clips without a hit (late ones included)
  int non_collision_clips = 0;
  int false_alarms = 0;
  std::optional<double> hit_rate;            ///< hits / collision_clips
  std::optional<double> false_alarm_rate;    ///< false_alarms / non_collision_clips
  std::optional<double> median_lead_frames;  ///< over hits with a known contact frame
  std::optional<double> median_lead_s;       ///< over those hits whose fps is known
};

Summary summarise(std::span<const ClipResult> results);

/// The median of `values` (mean of the middle two for an even count); nullopt when empty.
std::optional<double> median(std::vector<double> values);

}  // namespace lgmd::eval
