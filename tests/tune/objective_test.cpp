// Objectives: parsing, scoring by hand, lexicographic order.
#include "lgmd/tune/objective.hpp"

#include <gtest/gtest.h>

namespace {

using lgmd::tune::Metrics;

Metrics metrics(double hit, double far, std::optional<double> lead_s) {
  Metrics m;
  m.summary.hit_rate = hit;
  m.summary.false_alarm_rate = far;
  m.summary.median_lead_s = lead_s;
  return m;
}

TEST(Objective, DefaultIsFalseAlarmsAtMostFivePercentThenHitsThenLead) {
  const auto o = lgmd::tune::parse_objective(lgmd::tune::kDefaultObjective);
  ASSERT_EQ(o.terms.size(), 3u);
  EXPECT_EQ(o.score(metrics(0.5, 0.25, 0.4)), (std::vector<double>{-0.2, 0.5, 0.4}));
  EXPECT_EQ(o.score(metrics(0.5, 0.05, std::nullopt)), (std::vector<double>{0.0, 0.5, -1e6}));
  // A set within the bound beats any set above it, whatever its hit rate.
  EXPECT_TRUE(lgmd::tune::better(o.score(metrics(0.1, 0.0, 0.1)), o.score(metrics(1.0, 0.1, 2.0))));
  // Within the bound, more hits win; then the longer lead.
  EXPECT_TRUE(lgmd::tune::better(o.score(metrics(0.75, 0.05, 0.1)), o.score(metrics(0.5, 0.0, 2.0))));
  EXPECT_TRUE(lgmd::tune::better(o.score(metrics(0.75, 0.0, 0.3)), o.score(metrics(0.75, 0.0, 0.2))));
  EXPECT_FALSE(lgmd::tune::better(o.score(metrics(0.75, 0.0, 0.3)), o.score(metrics(0.75, 0.0, 0.3))));
}

TEST(Objective, OtherTermsAndLeadInFramesWithoutFps) {
  const auto o = lgmd::tune::parse_objective(" balanced , far, lead ,fav<=0.1, success");
  Metrics m = metrics(0.75, 0.25, std::nullopt);
  m.summary.median_lead_frames = 12.0;
  m.false_avoid_rate = 0.3;
  m.success_rate = 0.9;
  const auto s = o.score(m);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_DOUBLE_EQ(s[0], 0.5);
  EXPECT_DOUBLE_EQ(s[1], -0.25);
  EXPECT_DOUBLE_EQ(s[2], 12.0);
  EXPECT_NEAR(s[3], -0.2, 1e-12);
  EXPECT_DOUBLE_EQ(s[4], 0.9);
  // Undefined rates (no clip of a class) count as 0.
  Metrics empty;
  EXPECT_EQ(lgmd::tune::parse_objective("hit,far").score(empty), (std::vector<double>{0.0, -0.0}));
}

TEST(Objective, BadTermsAreRejected) {
  EXPECT_THROW(lgmd::tune::parse_objective("hits"), lgmd::tune::ObjectiveError);
  EXPECT_THROW(lgmd::tune::parse_objective("far<=2"), lgmd::tune::ObjectiveError);
  EXPECT_THROW(lgmd::tune::parse_objective("far<=x"), lgmd::tune::ObjectiveError);
  EXPECT_THROW(lgmd::tune::parse_objective(""), lgmd::tune::ObjectiveError);
  EXPECT_THROW(lgmd::tune::parse_objective("hit,"), lgmd::tune::ObjectiveError);
  try {
    lgmd::tune::parse_objective("hit,speed");
  } catch (const lgmd::tune::ObjectiveError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("unknown objective term 'speed'", 0), 0u);
  }
}

}  // namespace
