// Scoring on constructed records with hand-computed lead times, rates and medians.
#include "lgmd/eval/metrics.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace lgmd::eval {
namespace {

// `frames` records; collision on [collide_from, collide_to), spikes on the same frames plus `extra_spikes`.
std::vector<Record> records(int frames, int collide_from = -1, int collide_to = -1) {
  std::vector<Record> out(static_cast<std::size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    Record& r = out[static_cast<std::size_t>(f)];
    r.frame = static_cast<std::uint32_t>(f);
    r.kappa = 0.01 * f;
    r.ffi = f == 3 ? 95.0 : 1.0;
    r.ffi_alarm = f == 3;
    r.collision = f >= collide_from && f < collide_to;
    r.spike = r.collision;
  }
  return out;
}

Clip clip(bool collision, int contact) {
  // Aggregate initialisation: GCC 12 warns falsely (-Wrestrict) when a short literal is assigned to the name.
  return Clip{"clip.y4m", "clip.y4m", "approach", collision, contact, ""};
}

TEST(Score, HitWithLeadTime) {
  const std::vector<Record> r = records(40, 31, 37);
  const ClipResult result = score_clip(clip(true, 36), r, 30.0);
  EXPECT_TRUE(result.alarm);
  EXPECT_TRUE(result.hit);
  EXPECT_FALSE(result.late);
  EXPECT_EQ(result.first_collision, 31);
  EXPECT_EQ(result.lead_frames, 5);
  EXPECT_DOUBLE_EQ(*result.lead_s, 5.0 / 30.0);
  EXPECT_EQ(result.frames, 40);
  EXPECT_EQ(result.spike_frames, 6);
  EXPECT_EQ(result.ffi_alarm_frames, 1);
  EXPECT_DOUBLE_EQ(result.max_kappa, 0.39);
  EXPECT_DOUBLE_EQ(result.max_ffi, 95.0);
}

TEST(Score, AlarmAtTheContactFrameIsAHitWithZeroLead) {
  const ClipResult result = score_clip(clip(true, 20), records(30, 20, 25), 30.0);
  EXPECT_TRUE(result.hit);
  EXPECT_EQ(result.lead_frames, 0);
}

TEST(Score, AlarmAfterContactIsLateNotAHit) {
  const ClipResult result = score_clip(clip(true, 20), records(30, 22, 25), 30.0);
  EXPECT_TRUE(result.alarm);
  EXPECT_FALSE(result.hit);
  EXPECT_TRUE(result.late);
  EXPECT_EQ(result.lead_frames, -2);
}

TEST(Score, UnknownContactOrFpsLeavesLeadUnknown) {
  const ClipResult unknown_contact = score_clip(clip(true, -1), records(30, 10, 15), 30.0);
  EXPECT_TRUE(unknown_contact.hit);
  EXPECT_FALSE(unknown_contact.lead_frames.has_value());
  const ClipResult unknown_fps = score_clip(clip(true, 20), records(30, 10, 15), 0.0);
  EXPECT_EQ(unknown_fps.lead_frames, 10);
  EXPECT_FALSE(unknown_fps.lead_s.has_value());
}

TEST(Score, MissAndFalseAlarmAndCorrectRejection) {
  const ClipResult miss = score_clip(clip(true, 20), records(30), 30.0);
  EXPECT_FALSE(miss.alarm);
  EXPECT_FALSE(miss.hit);
  EXPECT_EQ(miss.first_collision, -1);
  const ClipResult false_alarm = score_clip(clip(false, -1), records(30, 5, 7), 30.0);
  EXPECT_TRUE(false_alarm.false_alarm);
  EXPECT_EQ(false_alarm.first_collision, 5);
  EXPECT_FALSE(false_alarm.lead_frames.has_value());
  const ClipResult rejection = score_clip(clip(false, -1), records(30), 30.0);
  EXPECT_FALSE(rejection.false_alarm);
}

TEST(Summary, RatesAndMedianLead) {
  std::vector<ClipResult> results = {
      score_clip(clip(true, 36), records(40, 31, 37), 30.0),  // hit, lead 5
      score_clip(clip(true, 36), records(40, 26, 37), 30.0),  // hit, lead 10
      score_clip(clip(true, 20), records(30, 22, 25), 30.0),  // late
      score_clip(clip(true, 20), records(30), 30.0),          // miss
      score_clip(clip(true, -1), records(30, 3, 9), 30.0),    // hit, lead unknown
      score_clip(clip(false, -1), records(30, 5, 7), 30.0),   // false alarm
      score_clip(clip(false, -1), records(30), 30.0),         // correct rejection
      score_clip(clip(false, -1), records(30), 30.0),         // correct rejection
      score_clip(clip(false, -1), records(3), 30.0),          // error: excluded
  };
  results.back().error = "broken";
  const Summary s = summarise(results);
  EXPECT_EQ(s.clips, 9);
  EXPECT_EQ(s.errors, 1);
  EXPECT_EQ(s.collision_clips, 5);
  EXPECT_EQ(s.hits, 3);
  EXPECT_EQ(s.late, 1);
  EXPECT_EQ(s.misses, 2);
  EXPECT_EQ(s.non_collision_clips, 3);
  EXPECT_EQ(s.false_alarms, 1);
  EXPECT_DOUBLE_EQ(*s.hit_rate, 0.6);
  EXPECT_DOUBLE_EQ(*s.false_alarm_rate, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(*s.median_lead_frames, 7.5);  // of 5 and 10
  EXPECT_DOUBLE_EQ(*s.median_lead_s, 0.25);
}

TEST(Summary, UndefinedRatesWhenNoClipsOfAClass) {
  const Summary s = summarise(std::vector<ClipResult>{score_clip(clip(false, -1), records(5), 30.0)});
  EXPECT_FALSE(s.hit_rate.has_value());
  EXPECT_DOUBLE_EQ(*s.false_alarm_rate, 0.0);
  EXPECT_FALSE(s.median_lead_frames.has_value());
}

TEST(Median, OddEvenAndEmpty) {
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
  EXPECT_FALSE(median({}).has_value());
}

}  // namespace
}  // namespace lgmd::eval
