// End to end: `lgmd evaluate` on a folder of generated stimuli, on a CSV manifest and on the shared clips.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "plot_helpers.hpp"
#include "support/requirements.hpp"

namespace lgmd::test {
namespace {

void make_stimuli(const TempDir& dir) {
  std::filesystem::create_directories(dir.path() / "stim");
  const std::string out = dir.file("stim");
  ASSERT_EQ(run_lgmd("stimulus approach -d 2 -v 2 -o '" + out + "/approach.y4m'").status, 0);
  ASSERT_EQ(run_lgmd("stimulus static --frames 20 -o '" + out + "/static.y4m'").status, 0);
  ASSERT_EQ(run_lgmd("stimulus grating --drift 8 --period 24 --frames 30 -o '" + out + "/grating.y4m'").status, 0);
}

TEST(EvaluateCli, StimulusFolderSameResultOnOneAndTwoThreads) {
  const TempDir dir;
  make_stimuli(dir);
  const CommandResult one = run_lgmd("evaluate '" + dir.file("stim") + "' -j 1 -q -o '" + dir.file("e1") + "'");
  ASSERT_EQ(one.status, 0) << one.err;
  const CommandResult two =
      run_lgmd("evaluate '" + dir.file("stim") + "' -j 2 -q --records -o '" + dir.file("e2") + "'");
  ASSERT_EQ(two.status, 0) << two.err;
  const std::string json1 = read_file(dir.file("e1/evaluation.json"));
  EXPECT_EQ(json1, read_file(dir.file("e2/evaluation.json")));
  EXPECT_EQ(one.out, read_file(dir.file("e1/evaluation.md")));
  const nlohmann::json j = nlohmann::json::parse(json1);
  ASSERT_EQ(j["clips"].size(), 3u);
  EXPECT_EQ(j["clips"][0]["name"], "approach.y4m");
  EXPECT_EQ(j["clips"][0]["contact_frame"], 30);
  EXPECT_EQ(j["clips"][0]["frames"], 31);
  EXPECT_EQ(j["clips"][1]["name"], "grating.y4m");
  EXPECT_EQ(j["clips"][1]["outcome"], "correct rejection");  // FFI keeps the fast grating from spiking
  EXPECT_EQ(j["clips"][2]["outcome"], "correct rejection");  // noise only
  EXPECT_EQ(j["summary"]["non_collision_clips"], 2);
  EXPECT_TRUE(std::filesystem::exists(dir.file("e2/records/approach.csv")));
}

TEST(EvaluateCli, CsvManifestWithRelativePaths) {
  const TempDir dir;
  make_stimuli(dir);
  std::ofstream(dir.file("m.csv")) << "path,kind,collision,contact_frame,note\n"
                                      "stim/approach.y4m,approach,1,30,generated\n"
                                      "stim/static.y4m,static,0,-1,\"noise, only\"\n";
  const CommandResult r = run_lgmd("evaluate '" + dir.file("m.csv") + "' -q -o '" + dir.file("e") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir.file("e/evaluation.json")));
  EXPECT_EQ(j["clips"][0]["name"], "stim/approach.y4m");
  EXPECT_EQ(j["clips"][1]["outcome"], "correct rejection");
  EXPECT_NE(r.out.find("| stim/static.y4m | static | none | 20 |"), std::string::npos) << r.out;
}

TEST(EvaluateCli, ErrorsAreOneLineAndNonZero) {
  const TempDir dir;
  CommandResult r = run_lgmd("evaluate '" + dir.file("missing.csv") + "' -o '" + dir.file("e") + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
  std::ofstream(dir.file("bad.csv")) << "path,kind,collision,contact_frame\nx.y4m,approach,maybe,3\n";
  r = run_lgmd("evaluate '" + dir.file("bad.csv") + "' -o '" + dir.file("e") + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("bad.csv:2: collision must be 0 or 1"), std::string::npos) << r.err;
  // A listed clip that does not exist: the report is still written, the exit status says it failed.
  std::ofstream(dir.file("gone.csv")) << "path,kind,collision,contact_frame\ngone.y4m,approach,1,3\n";
  r = run_lgmd("evaluate '" + dir.file("gone.csv") + "' -q -o '" + dir.file("e") + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(std::filesystem::exists(dir.file("e/evaluation.json")));
  r = run_lgmd("evaluate '" + dir.file("gone.csv") + "' --set T_s=-4 -o '" + dir.file("e") + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("T_s"), std::string::npos) << r.err;
}

// The numbers of notes/model-behaviour.md (an independent implementation) on the shared clips at 99x72.
TEST(EvaluateCli, SharedManifestAtPaperResolutionMatchesTheIndependentNumbers) {
  const std::string manifest = lgmd::test::data_path("manifest.csv");
  if (!std::filesystem::exists(manifest)) {
    LGMD_SKIP_UNLESS_CI() << "no test data";
  }
  const TempDir dir;
  const CommandResult r = run_lgmd("evaluate '" + manifest + "' --resize 99x72 -q -o '" + dir.file("e") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir.file("e/evaluation.json")));
  std::map<std::string, int> first;
  for (const auto& clip : j["clips"]) {
    first[clip["name"].get<std::string>()] = clip["first_collision"].get<int>();
  }
  EXPECT_EQ(first["synthetic/da.avi"], 31);
  EXPECT_EQ(first["synthetic/la.avi"], 31);
  EXPECT_EQ(first["synthetic/dr.avi"], -1);
  EXPECT_EQ(first["synthetic/lr.avi"], 19);
  EXPECT_EQ(first["synthetic/dth.avi"], 20);
  EXPECT_EQ(first["synthetic/grating.avi"], -1);
  EXPECT_EQ(first["vehicle-crash/c02.mp4"], 86);
  EXPECT_EQ(first["vehicle-crash/nc03.mp4"], -1);
  EXPECT_EQ(first["vehicle-crash/nc07.mp4"], -1);
  // The window scoring: contact frames from the manifest (c01 64, c02 87, c06 88, c12 82).
  std::map<std::string, std::string> outcome;
  for (const auto& clip : j["clips"]) {
    outcome[clip["name"].get<std::string>()] = clip["outcome"].get<std::string>();
  }
  EXPECT_EQ(outcome["synthetic/da.avi"], "hit");
  EXPECT_EQ(outcome["synthetic/la.avi"], "hit");
  EXPECT_EQ(outcome["vehicle-crash/c02.mp4"], "hit");  // 1 frame before contact
  EXPECT_EQ(outcome["vehicle-crash/c01.mp4"], "miss");
  EXPECT_EQ(outcome["synthetic/lr.avi"], "false alarm");
  EXPECT_EQ(outcome["synthetic/dth.avi"], "false alarm");
  EXPECT_EQ(j["summary"]["hits"], 3);
  EXPECT_EQ(j["summary"]["early_alarms"], 0);
  EXPECT_EQ(j["summary"]["misses"], 3);
  EXPECT_EQ(j["summary"]["false_alarms"], 2);
  EXPECT_EQ(j["summary"]["unscored_collision_clips"], 0);
  EXPECT_EQ(j["summary"]["median_lead_frames"], 5.0);
}

// The shipped real-footage preset (model lplc2, presets/real-footage.toml) on the repository's 12 clips, by name as
// a user runs it: every collision within the warning window, no alarm on a recede, translation, grating or normal
// drive (docs/tuning/README.md gives its held-out numbers; these are the clips it was partly fitted on).
TEST(EvaluateCli, RealFootagePresetOnTheSharedClips) {
  const std::string manifest = lgmd::test::data_path("manifest.csv");
  if (!std::filesystem::exists(manifest)) {
    LGMD_SKIP_UNLESS_CI() << "no test data";
  }
  const TempDir dir;
  const CommandResult r =
      run_lgmd("evaluate '" + manifest + "' --resize 99x72 --params real-footage -q -o '" + dir.file("e") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir.file("e/evaluation.json")));
  EXPECT_EQ(j["params"]["model"], "lplc2");
  std::map<std::string, std::string> outcome;
  std::map<std::string, int> first;
  for (const auto& clip : j["clips"]) {
    outcome[clip["name"].get<std::string>()] = clip["outcome"].get<std::string>();
    first[clip["name"].get<std::string>()] = clip["first_collision"].get<int>();
  }
  for (const char* crash : {"vehicle-crash/c01.mp4", "vehicle-crash/c02.mp4", "vehicle-crash/c06.mp4",
                            "vehicle-crash/c12.mp4", "synthetic/da.avi", "synthetic/la.avi"}) {
    EXPECT_EQ(outcome[crash], "hit") << crash;
  }
  EXPECT_EQ(first["vehicle-crash/c12.mp4"], 55);  // 27 frames (0.90 s) before contact at 82
  EXPECT_EQ(first["vehicle-crash/c02.mp4"], 73);  // 14 frames before contact at 87
  EXPECT_EQ(j["summary"]["false_alarms"], 0);
  EXPECT_EQ(j["summary"]["early_alarms"], 0);
}

// The window end to end on a generated approach (contact at frame 30, first onset a few frames before):
// a window shorter than the lead turns the hit into an early alarm, and the sidecar gives the onset's size.
TEST(EvaluateCli, WindowDecidesHitOrEarlyAlarm) {
  const TempDir dir;
  make_stimuli(dir);
  CommandResult r = run_lgmd("evaluate '" + dir.file("stim") + "' -q -o '" + dir.file("e") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j = nlohmann::json::parse(read_file(dir.file("e/evaluation.json")));
  const auto& approach = j["clips"][0];
  ASSERT_EQ(approach["outcome"], "hit") << approach.dump();
  const int lead = approach["lead_frames"];
  ASSERT_GT(lead, 0);
  EXPECT_EQ(approach["first_collision"].get<int>() + lead, 30);
  EXPECT_GE(approach["episodes"], 1);
  ASSERT_TRUE(approach["onset_angular_size_deg"].is_number());
  EXPECT_GT(approach["onset_angular_size_deg"].get<double>(), 0.0);
  EXPECT_NE(r.out.find("Warning window 1.50 s before contact. Hits 1 of 1"), std::string::npos) << r.out;
  // The window just at the lead: still a hit; one frame less: an early alarm.
  const auto exact = [](double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return std::string(text);
  };
  const std::string at = exact(lead / 30.0);
  const std::string under = exact((lead - 1) / 30.0);
  r = run_lgmd("evaluate '" + dir.file("stim") + "' -q --window " + at + " -o '" + dir.file("e") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  j = nlohmann::json::parse(read_file(dir.file("e/evaluation.json")));
  EXPECT_EQ(j["clips"][0]["outcome"], "hit") << at;
  r = run_lgmd("evaluate '" + dir.file("stim") + "' -q --window " + under + " -o '" + dir.file("e") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  j = nlohmann::json::parse(read_file(dir.file("e/evaluation.json")));
  EXPECT_EQ(j["clips"][0]["outcome"], "early alarm") << under;
  EXPECT_EQ(j["summary"]["early_alarms"], 1);
  EXPECT_EQ(j["summary"]["hits"], 0);
  for (const char* bad : {"-1", "nan", "inf"}) {
    r = run_lgmd("evaluate '" + dir.file("stim") + "' -q --window " + bad + " -o '" + dir.file("e") + "'");
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_EQ(count_lines(r.err), 1u) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("window"), std::string::npos) << bad << ": " << r.err;
  }
}

// A manifest whose contact frame is unknown: the report says so and does not count a hit or a miss.
TEST(EvaluateCli, UnknownContactIsScoredAlarmOrNoAlarm) {
  const TempDir dir;
  make_stimuli(dir);
  std::ofstream(dir.file("m.csv")) << "path,kind,collision,contact_frame\nstim/approach.y4m,approach,1,-1\n";
  const CommandResult r = run_lgmd("evaluate '" + dir.file("m.csv") + "' -q -o '" + dir.file("e") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir.file("e/evaluation.json")));
  EXPECT_EQ(j["clips"][0]["outcome"], "alarm (contact unknown)");
  EXPECT_EQ(j["summary"]["hits"], 0);
  EXPECT_EQ(j["summary"]["misses"], 0);
  EXPECT_EQ(j["summary"]["unscored_alarms"], 1);
  EXPECT_TRUE(j["summary"]["hit_rate"].is_null());
  EXPECT_NE(r.out.find("scored only alarm / no alarm"), std::string::npos) << r.out;
  // The sidecar beside a clip of a CSV manifest gives the size at the onset too.
  EXPECT_TRUE(j["clips"][0]["onset_angular_size_deg"].is_number());
}

}  // namespace
}  // namespace lgmd::test

namespace lgmd::test {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    out.push_back(text.substr(start, end - start));
    start = end == std::string::npos ? text.size() : end + 1;
  }
  return out;
}

// --sweep end to end: the CSV's operating row equals the plain evaluation, the figure is drawn, bad values fail.
TEST(EvaluateCli, SweepWritesCsvAndCurve) {
  const bool plots = have_matplotlib();
  const TempDir dir;
  make_stimuli(dir);
  const std::string stim = "'" + dir.file("stim") + "'";
  CommandResult r = run_lgmd("evaluate " + stim + " -q --sweep T_s=25:45:10 -o '" + dir.file("s") + "'" +
                             (plots ? "" : " --no-plots"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> csv = lines_of(read_file(dir.file("s/sweep.csv")));
  ASSERT_EQ(csv.size(), 4u);
  EXPECT_EQ(csv[0], "value,hits,early_alarms,false_alarms,hit_rate,false_alarms_per_minute");
  EXPECT_EQ(csv[1].substr(0, 3), "25,");
  EXPECT_EQ(csv[3].substr(0, 3), "45,");
  // The row of T_s = 35 (the operating point) is the plain evaluation's summary.
  r = run_lgmd("evaluate " + stim + " -q -o '" + dir.file("e") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir.file("e/evaluation.json")));
  const std::string expected_start = "35," + std::to_string(j["summary"]["hits"].get<int>()) + "," +
                                     std::to_string(j["summary"]["early_alarms"].get<int>()) + "," +
                                     std::to_string(j["summary"]["false_alarms"].get<int>()) + ",";
  EXPECT_EQ(csv[2].substr(0, expected_start.size()), expected_start) << csv[2];
  EXPECT_EQ(read_file(dir.file("s/evaluation.json")), read_file(dir.file("e/evaluation.json")));
  if (plots) {
    EXPECT_TRUE(is_png(dir.file("s/sweep.png")));
    EXPECT_TRUE(is_svg(dir.file("s/sweep.svg")));
  }
  // Without a value: T_s = 0, 5, ..., 100; a non-decision parameter reruns the detector.
  r = run_lgmd("evaluate " + stim + " -q --no-plots --sweep -o '" + dir.file("d") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines_of(read_file(dir.file("d/sweep.csv"))).size(), 22u);
  r = run_lgmd("evaluate " + stim + " -q --no-plots --sweep=T_de=200:500:300 -o '" + dir.file("t") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines_of(read_file(dir.file("t/sweep.csv"))).size(), 3u);
}

TEST(EvaluateCli, BadSweepIsOneLineAndNonZero) {
  const TempDir dir;
  make_stimuli(dir);
  for (const char* bad : {"nope=1:2:1", "T_s=60:20:5", "T_s=20:60:0", "T_s=20:60:-1", "T_s=nan:60:5", "T_s=20:60",
                          "s_rule=0:1:1", "n_sp=1:4:0.5"}) {
    const CommandResult r =
        run_lgmd("evaluate '" + dir.file("stim") + "' -q --no-plots --sweep '" + bad + "' -o '" + dir.file("e") + "'");
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(count_lines(r.err), 1u) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--sweep"), std::string::npos) << bad << ": " << r.err;
  }
}

}  // namespace
}  // namespace lgmd::test
