// Whole tunes on generated clips of the simulator's camera (99x72, 70 degrees): Table 1 misses these
// textured approaches (model-behaviour.md); the tuner must find parameters that catch them without alarming
// on translation, rotation or a static scene, including on clips it never saw. And it is deterministic.
#include <gtest/gtest.h>

#include "lgmd/stimulus/stimulus.hpp"
#include "lgmd/tune/cross_validation.hpp"

namespace {

using lgmd::stimulus::Kind;
using lgmd::tune::CachedClip;

// Renders a stimulus straight into a cached clip (what cache_clips would hold after decoding its Y4M).
CachedClip make_clip(Kind kind, double speed, std::uint64_t seed, const std::string& name) {
  lgmd::stimulus::StimulusOptions o;
  o.kind = kind;
  o.seed = seed;
  o.background_kind = lgmd::stimulus::Background::textured;
  o.foreground = 40;
  o.background = 130;
  o.texture_contrast = 50;
  o.supersample = 2;
  o.speed = speed;
  if (kind == Kind::approach) {
    o.distance = 3.0;
  } else if (kind == Kind::translate) {
    o.distance = 1.5;
  } else if (kind == Kind::rotation) {
    o.yaw_rate_deg = 60.0 * speed;
  }
  const lgmd::stimulus::Stimulus s(o);
  CachedClip c;
  c.clip.name = name;
  c.clip.path = name;
  c.clip.kind = std::string(lgmd::stimulus::kind_name(kind));
  c.clip.collision = s.contact_frame() >= 0;
  c.clip.contact_frame = s.contact_frame();
  c.size = o.camera.size;
  c.fps = o.camera.fps;
  c.frames = s.frames();
  std::vector<std::uint8_t> frame;
  for (int f = 0; f < s.frames(); ++f) {
    s.render(f, frame);
    c.pixels.insert(c.pixels.end(), frame.begin(), frame.end());
  }
  return c;
}

std::vector<CachedClip> clip_set(std::uint64_t seed) {
  return {
      make_clip(Kind::approach, 0.8, seed, "approach-slow"),     make_clip(Kind::approach, 1.2, seed + 1, "approach"),
      make_clip(Kind::approach, 1.6, seed + 2, "approach-fast"), make_clip(Kind::translate, 1.5, seed + 3, "translate"),
      make_clip(Kind::rotation, 1.0, seed + 4, "rotation"),      make_clip(Kind::static_noise, 0, seed + 5, "static")};
}

const std::vector<CachedClip>& train_clips() {
  static const std::vector<CachedClip> clips = clip_set(100);
  return clips;
}
const std::vector<CachedClip>& unseen_clips() {
  static const std::vector<CachedClip> clips = clip_set(500);
  return clips;
}

std::vector<std::size_t> all(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = i;
  }
  return v;
}

lgmd::tune::Metrics metrics_on(const std::vector<CachedClip>& clips, const lgmd::Params& p) {
  const lgmd::Params sets[] = {p};
  return lgmd::tune::metrics_of(lgmd::tune::run_population(clips, all(clips.size()), sets, 2)[0]);
}

TEST(TuneOnGeneratedClips, Table1MissesTheTexturedApproaches) {
  const auto m = metrics_on(train_clips(), lgmd::Params{});
  EXPECT_EQ(m.summary.hits, 0);  // the premise: Table 1 fires late or not at all on this camera
  EXPECT_EQ(m.summary.false_alarms, 0);
}

TEST(TuneOnGeneratedClips, RecoversParametersThatSeparateApproachFromSelfMotion) {
  const auto& clips = train_clips();
  const auto subset = all(clips.size());
  lgmd::tune::SearchOptions opts;
  opts.budget = 200;
  opts.seed = 3;
  const auto objective = lgmd::tune::parse_objective(lgmd::tune::kDefaultObjective);
  const auto result = lgmd::tune::search(lgmd::tune::default_space(), objective, lgmd::Params{}, opts,
                                         [&](std::span<const lgmd::Params> sets) {
                                           std::vector<lgmd::tune::Metrics> out;
                                           for (const auto& o : lgmd::tune::run_population(clips, subset, sets, 2)) {
                                             out.push_back(lgmd::tune::metrics_of(o));
                                           }
                                           return out;
                                         });
  EXPECT_EQ(result.history.size(), 200u);
  const auto& best = result.history[result.best];
  // Table 1 hits none of the three; the tuned set hits at least the 1.2 and 1.6 m/s approaches (the 0.8 m/s
  // one never reaches a kappa the 60 deg/s rotation does not), with no false alarm.
  EXPECT_GE(best.metrics.summary.hits, 2);
  EXPECT_EQ(best.metrics.summary.false_alarms, 0);
  ASSERT_TRUE(best.metrics.summary.median_lead_s.has_value());
  EXPECT_GT(*best.metrics.summary.median_lead_s, 0.1);
  // It also separates clips it never saw (other seeds: other textures, noise) better than Table 1.
  const auto unseen = metrics_on(unseen_clips(), best.params);
  const auto unseen_table1 = metrics_on(unseen_clips(), lgmd::Params{});
  EXPECT_GE(unseen.summary.hits, 2);
  EXPECT_GT(unseen.summary.hits, unseen_table1.summary.hits);
  EXPECT_EQ(unseen.summary.false_alarms, 0);
  // The start point is Table 1 and the best is never worse than it.
  EXPECT_EQ(result.history.front().generation, -1);
  EXPECT_FALSE(lgmd::tune::better(result.history.front().score, best.score));
}

TEST(TuneOnGeneratedClips, WholeTuneIsDeterministicPerSeedAndIndependentOfThreads) {
  std::vector<CachedClip> clips = train_clips();
  const auto& more = unseen_clips();
  clips.insert(clips.end(), more.begin(), more.end());
  lgmd::tune::TuneConfig config;
  config.search.budget = 24;
  config.search.seed = 9;
  config.folds = 2;
  config.sensitivity_points = 3;
  config.jobs = 1;
  const auto a = lgmd::tune::run_tune(clips, config);
  config.jobs = 2;
  const auto b = lgmd::tune::run_tune(clips, config);
  config.search.seed = 10;
  const auto c = lgmd::tune::run_tune(clips, config);
  ASSERT_EQ(a.folds.size(), 2u);
  EXPECT_EQ(a.scheme, "2-fold");
  EXPECT_EQ(a.best, b.best);
  ASSERT_EQ(a.final_search.history.size(), b.final_search.history.size());
  for (std::size_t i = 0; i < a.final_search.history.size(); ++i) {
    EXPECT_EQ(a.final_search.history[i].params, b.final_search.history[i].params);
    EXPECT_EQ(a.final_search.history[i].score, b.final_search.history[i].score);
  }
  for (std::size_t f = 0; f < 2; ++f) {
    EXPECT_EQ(a.folds[f].split.test, b.folds[f].split.test);
    // No leakage: a fold's search saw only its training clips.
    for (const std::size_t t : a.folds[f].split.test) {
      EXPECT_EQ(std::count(a.folds[f].split.train.begin(), a.folds[f].split.train.end(), t), 0);
    }
    EXPECT_EQ(a.folds[f].search.history.front().metrics.summary.clips, static_cast<int>(a.folds[f].split.train.size()));
    EXPECT_EQ(a.folds[f].test_best.summary.clips, static_cast<int>(a.folds[f].split.test.size()));
  }
  EXPECT_EQ(a.pooled_test_best.summary.clips, 12);
  bool differs = false;
  for (std::size_t i = 0; i < c.final_search.history.size(); ++i) {
    differs = differs || !(c.final_search.history[i].params == a.final_search.history[i].params);
  }
  EXPECT_TRUE(differs);
  // 6 clips of each class in a test fold of 12: too few, and it says so.
  ASSERT_FALSE(a.warnings.empty());
  EXPECT_NE(a.warnings.back().find("fewer than 10"), std::string::npos);
  EXPECT_EQ(a.sensitivity.size(), config.space.dims.size());
}

TEST(TuneOnGeneratedClips, UnreadableClipsAreSkippedAndNoneIsAnError) {
  std::vector<CachedClip> clips = train_clips();
  CachedClip bad;
  bad.clip.name = "broken.y4m";
  bad.error = "broken.y4m: truncated frame";
  clips.push_back(bad);
  lgmd::tune::TuneConfig config;
  config.search.budget = 3;
  config.folds = 0;
  config.sensitivity_points = 0;
  const auto r = lgmd::tune::run_tune(clips, config);
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_EQ(r.scheme, "none");
  EXPECT_EQ(r.clips.size(), 6u);
  EXPECT_THROW(lgmd::tune::run_tune({bad}, config), std::invalid_argument);
  config.folds = 7;
  EXPECT_THROW(lgmd::tune::run_tune(train_clips(), config), std::invalid_argument);
}

}  // namespace
