#include "lgmd/eval/metrics.hpp"

#include <algorithm>

namespace lgmd::eval {

ClipResult score_clip(const Clip& clip, std::span<const Record> records, double fps) {
  ClipResult r;
  r.clip = clip;
  r.frames = static_cast<std::int64_t>(records.size());
  r.fps = fps;
  for (const Record& record : records) {
    if (record.collision && r.first_collision < 0) {
      r.first_collision = static_cast<int>(record.frame);
    }
    r.spike_frames += record.spike ? 1 : 0;
    r.ffi_alarm_frames += record.ffi_alarm ? 1 : 0;
    r.max_kappa = std::max(r.max_kappa, record.kappa);
    r.max_ffi = std::max(r.max_ffi, record.ffi);
  }
  r.alarm = r.first_collision >= 0;
  if (clip.collision) {
    if (r.alarm && clip.contact_frame >= 0) {
      r.lead_frames = clip.contact_frame - r.first_collision;
      if (fps > 0.0) {
        r.lead_s = *r.lead_frames / fps;
      }
      r.late = *r.lead_frames < 0;
    }
    r.hit = r.alarm && !r.late;
  } else {
    r.false_alarm = r.alarm;
  }
  return r;
}

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) {
    return std::nullopt;
  }
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

Summary summarise(std::span<const ClipResult> results) {
  Summary s;
  std::vector<double> lead_frames;
  std::vector<double> lead_s;
  for (const ClipResult& r : results) {
    ++s.clips;
    if (!r.error.empty()) {
      ++s.errors;
      continue;
    }
    if (r.clip.collision) {
      ++s.collision_clips;
      s.hits += r.hit ? 1 : 0;
      s.late += r.late ? 1 : 0;
      s.misses += r.hit ? 0 : 1;
      if (r.hit && r.lead_frames) {
        lead_frames.push_back(*r.lead_frames);
        if (r.lead_s) {
          lead_s.push_back(*r.lead_s);
        }
      }
    } else {
      ++s.non_collision_clips;
      s.false_alarms += r.false_alarm ? 1 : 0;
    }
  }
  if (s.collision_clips > 0) {
    s.hit_rate = static_cast<double>(s.hits) / s.collision_clips;
  }
  if (s.non_collision_clips > 0) {
    s.false_alarm_rate = static_cast<double>(s.false_alarms) / s.non_collision_clips;
  }
  s.median_lead_frames = median(lead_frames);
  s.median_lead_s = median(lead_s);
  return s;
}

}  // namespace lgmd::eval
