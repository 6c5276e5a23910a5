// End-to-end tests of `lgmd tune`: generated stimuli in, a params file `lgmd detect --params` accepts out.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

using lgmd::test::read_file;
using lgmd::test::run_lgmd;
using lgmd::test::TempDir;

// Two approaches, a translation, a rotation and a static scene from `lgmd stimulus`, sim camera defaults.
void make_stimuli(const TempDir& dir) {
  const std::string tex = " --background-kind textured --foreground 40 --background 130 --supersample 1";
  const std::vector<std::string> commands = {
      "stimulus approach -d 3 -v 1.2 --seed 1" + tex + " -o '" + dir.file("s/a1.y4m") + "'",
      "stimulus approach -d 3 -v 1.6 --seed 2" + tex + " -o '" + dir.file("s/a2.y4m") + "'",
      "stimulus translate -d 1.5 -v 1.5 --seed 3" + tex + " -o '" + dir.file("s/t1.y4m") + "'",
      "stimulus rotation --yaw-rate 60 --seed 4 --background 130 --supersample 1 -o '" + dir.file("s/r1.y4m") + "'",
      "stimulus static --seed 5" + tex + " -o '" + dir.file("s/n1.y4m") + "'"};
  std::filesystem::create_directories(dir.file("s"));
  for (const std::string& c : commands) {
    const auto r = run_lgmd(c);
    ASSERT_EQ(r.status, 0) << c << ": " << r.err;
  }
}

TEST(TuneCli, WritesBestParamsReportAndJsonThatDetectAccepts) {
  const TempDir dir;
  make_stimuli(dir);
  const std::string out = dir.file("out");
  const auto r =
      run_lgmd("tune '" + dir.file("s") + "' --budget 30 --folds 0 --seed 2 -j 2 --no-plots -o '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| tuned |"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("WARNING: no train/test split"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(read_file(out + "/tune.json"));
  EXPECT_EQ(j["scheme"], "none");
  EXPECT_EQ(j["candidates"].size(), 30u);
  EXPECT_EQ(j["optimiser"]["name"], "CMA-ES");
  // The file is a params file: detect runs with it and the tuned T_de is in effect.
  const auto detect = run_lgmd("detect '" + dir.file("s/a1.y4m") + "' --params '" + out + "/best.toml' -q");
  ASSERT_EQ(detect.status, 0) << detect.err;
  const auto shown = run_lgmd("params --params '" + out + "/best.toml'");
  ASSERT_EQ(shown.status, 0) << shown.err;
  const std::string best = read_file(out + "/best.toml");
  const std::size_t at = best.find("\nT_de = ");
  ASSERT_NE(at, std::string::npos);
  const std::string line = best.substr(at + 1, best.find('\n', at + 1) - at);
  EXPECT_NE(shown.out.find(line), std::string::npos) << line << shown.out;
  EXPECT_NEAR(std::stod(line.substr(7)), j["best"]["T_de"].get<double>(), 1e-9);
  EXPECT_NE(read_file(out + "/tune.md").find("## Shipped parameters (best.toml)"), std::string::npos);
  // Same seed, same result (threads do not matter).
  const std::string out2 = dir.file("out2");
  const auto again =
      run_lgmd("tune '" + dir.file("s") + "' --budget 30 --folds 0 --seed 2 -j 1 --no-plots -q -o '" + out2 + "'");
  ASSERT_EQ(again.status, 0) << again.err;
  // The same parameters (the first comment line names the output folder).
  auto body = [](const std::string& t) { return t.substr(t.find('\n')); };
  EXPECT_EQ(body(read_file(out + "/best.toml")), body(read_file(out2 + "/best.toml")));
}

TEST(TuneCli, CrossValidationWithPlots) {
  const TempDir dir;
  make_stimuli(dir);
  const std::string out = dir.file("cv");
  const auto r = run_lgmd("tune '" + dir.file("s") + "' --budget 12 --loo --sensitivity-points 3 -q -o '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(out + "/tune.json"));
  EXPECT_EQ(j["scheme"], "leave-one-out");
  EXPECT_EQ(j["folds"].size(), 5u);
  EXPECT_EQ(j["pooled_test"]["tuned"]["clips"], 5);
  // Every clip's own held-out outcome, which adds up to its fold's counts.
  const std::string md = read_file(out + "/tune.md");
  EXPECT_NE(md.find("## Every clip on its test fold"), std::string::npos);
  for (const auto& fold : j["folds"]) {
    ASSERT_EQ(fold["test_outcomes"].size(), 1u);
    const auto& o = fold["test_outcomes"][0];
    EXPECT_EQ(o["clip"], fold["test_clips"][0]);
    EXPECT_EQ(o["tuned"]["outcome"] == "hit", fold["test_tuned"]["hits"] == 1) << o.dump();
    EXPECT_EQ(o["tuned"]["outcome"] == "false alarm", fold["test_tuned"]["false_alarms"] == 1) << o.dump();
    EXPECT_EQ(o["tuned"]["first_onset"].is_null(),
              o["tuned"]["outcome"] == "miss" || o["tuned"]["outcome"] == "correct rejection")
        << o.dump();
    EXPECT_NE(md.find("| " + o["clip"].get<std::string>() + " | "), std::string::npos);
  }
  EXPECT_NE(r.err.find("WARNING: test sets hold as few as"), std::string::npos) << r.err;
  for (const char* png : {"candidates.png", "lead_times.png", "sensitivity.png"}) {
    EXPECT_EQ(read_file(out + "/" + png).substr(1, 3), "PNG") << png;
  }
}

TEST(TuneCli, FlightsModeTunesOverTrialsOfTheScenarioAndItsEmptyTwin) {
  const TempDir dir;
  const std::string out = dir.file("fl");
  const auto r = run_lgmd("tune --flights arena --runs 1 --budget 2 -j 2 -q -o '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| tuned |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("WARNING:** 1 runs per scenario"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(read_file(out + "/tune.json"));
  EXPECT_EQ(j["candidates"].size(), 2u);
  EXPECT_EQ(j["objective"], "fav<=0.05,success");
  EXPECT_EQ(run_lgmd("params --params '" + out + "/best.toml'").status, 0);
  const auto empty = run_lgmd("tune --flights arena-empty --runs 1 --budget 2 -o '" + out + "'");
  EXPECT_EQ(empty.status, 2);
  EXPECT_EQ(lgmd::test::count_lines(empty.err), 1u) << empty.err;
  EXPECT_NE(run_lgmd("tune --flights arena x.csv").status, 0);
  EXPECT_NE(run_lgmd("tune").status, 0);
}

TEST(TuneCli, BadInputGivesOneLineAndNonZeroExit) {
  const TempDir dir;
  const std::string space = dir.file("space.toml");
  std::ofstream(space) << "T_de = [5, 1]\n";
  const auto bad_space = run_lgmd("tune /nonexistent --space '" + space + "'");
  EXPECT_NE(bad_space.status, 0);
  const auto bad_space2 = run_lgmd("tune '" + dir.path().string() + "' --space '" + space + "'");
  EXPECT_NE(bad_space2.status, 0);
  EXPECT_EQ(bad_space2.err, "lgmd: error: " + space + ":1: T_de: min must be below max\n");
  const auto bad_objective = run_lgmd("tune x --objective 'hit,speed'");
  EXPECT_NE(bad_objective.status, 0);
  EXPECT_EQ(lgmd::test::count_lines(bad_objective.err), 1u) << bad_objective.err;
  const auto bad_budget = run_lgmd("tune x --budget 0");
  EXPECT_EQ(bad_budget.status, 2);
  const auto missing = run_lgmd("tune '" + dir.file("none.csv") + "'");
  EXPECT_NE(missing.status, 0);
  EXPECT_EQ(lgmd::test::count_lines(missing.err), 1u) << missing.err;
  const auto both = run_lgmd("tune x --loo --holdout 0.3");
  EXPECT_NE(both.status, 0);
}

}  // namespace
