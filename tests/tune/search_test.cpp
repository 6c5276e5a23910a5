// The search and the sensitivity sweep with combinations the detector refuses: a space of n_sp [1, 10] and
// decision {consecutive, window, leaky} holds sets with n_sp >= 1 / (1 - spike_decay) = 5 under leaky, which
// validate refuses. Neither may reach the evaluator (it would throw on a real clip) and none may win.
#include <gtest/gtest.h>

#include <algorithm>

#include "lgmd/tune/objective.hpp"
#include "lgmd/tune/space.hpp"
#include "lgmd/tune/tuner.hpp"

namespace {

using lgmd::Params;
using lgmd::tune::Metrics;

const char* const kSpace = "n_sp = [1, 10]\ndecision = [\"consecutive\", \"window\", \"leaky\"]\n";

// Scores a set by its n_sp alone (hit rate n_sp / 10), failing the test for any set validate refuses.
std::vector<Metrics> score_by_n_sp(std::span<const Params> sets, int& calls) {
  std::vector<Metrics> out;
  for (const Params& p : sets) {
    EXPECT_TRUE(lgmd::validate(p)) << "the evaluator got a refused set: n_sp " << p.n_sp;
    ++calls;
    Metrics m;
    m.summary.hit_rate = p.n_sp / 10.0;
    out.push_back(m);
  }
  return out;
}

TEST(TuneSearch, RefusedCombinationsAreNotRunAndRankLast) {
  const auto space = lgmd::tune::parse_space_toml(kSpace, "test");
  const auto objective = lgmd::tune::parse_objective("hit");
  lgmd::tune::SearchOptions options;
  options.budget = 80;
  int calls = 0;
  const auto result = lgmd::tune::search(space, objective, Params{}, options,
                                         [&](std::span<const Params> sets) { return score_by_n_sp(sets, calls); });
  ASSERT_EQ(result.history.size(), 80U);
  const auto refused = std::count_if(result.history.begin(), result.history.end(),
                                     [](const lgmd::tune::Candidate& c) { return c.refused; });
  EXPECT_GT(refused, 0) << "the space holds refused sets; the search should have drawn some";
  EXPECT_EQ(calls + refused, 80);
  for (const auto& c : result.history) {
    EXPECT_EQ(c.refused, !lgmd::validate(c.params));
  }
  const auto& best = result.history[result.best];
  EXPECT_FALSE(best.refused);
  EXPECT_EQ(best.params.n_sp, 10);
  EXPECT_NE(best.params.decision, lgmd::DecisionRule::leaky);
}

TEST(TuneSensitivity, LeavesOutValuesThatMakeARefusedSet) {
  const auto space = lgmd::tune::parse_space_toml(kSpace, "test");
  Params at;
  at.decision = lgmd::DecisionRule::leaky;
  at.spike_decay = 0.75;  // n_sp must stay below 1 / (1 - 0.75) = 4, exactly in binary
  at.n_sp = 3;
  int calls = 0;
  const auto curves =
      lgmd::tune::sensitivity(space, at, 10, [&](std::span<const Params> sets) { return score_by_n_sp(sets, calls); });
  ASSERT_EQ(curves.size(), 2U);
  EXPECT_EQ(curves[0].values, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(curves[0].metrics.size(), 3U);
  // decision at n_sp 3: all three rules are valid.
  EXPECT_EQ(curves[1].values.size(), 3U);
}

}  // namespace
