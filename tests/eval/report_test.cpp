// evaluation.json and the Markdown table carry the scored values.
#include "lgmd/eval/report.hpp"

#include <gtest/gtest.h>

namespace lgmd::eval {
namespace {

std::vector<ClipResult> two_results() {
  ClipResult hit;
  hit.clip.name = "synthetic/da.avi";
  hit.clip.kind = "approach";
  hit.clip.collision = true;
  hit.clip.contact_frame = 36;
  hit.frames = 40;
  hit.fps = 30.0;
  hit.alarm = true;
  hit.first_collision = 31;
  hit.lead_frames = 5;
  hit.lead_s = 5.0 / 30.0;
  hit.hit = true;
  hit.max_kappa = 0.5;
  ClipResult rejection;
  rejection.clip.name = "grating.avi";
  rejection.clip.kind = "grating";
  rejection.frames = 60;
  rejection.max_ffi = 141.25;
  return {hit, rejection};
}

TEST(Report, JsonHasClipsSummaryAndParams) {
  const std::vector<ClipResult> results = two_results();
  const Summary s = summarise(results);
  ReportContext context;
  context.manifest = "m.csv";
  context.resize = "99x72";
  context.params.T_s = 30.0;
  const nlohmann::json j = evaluation_json(results, s, context);
  EXPECT_EQ(j["manifest"], "m.csv");
  EXPECT_EQ(j["resize"], "99x72");
  EXPECT_EQ(j["params"]["T_s"], 30.0);
  EXPECT_EQ(j["params"]["n_sp"], 5);
  EXPECT_EQ(j["params"]["s_rule"], "literal");
  ASSERT_EQ(j["clips"].size(), 2u);
  EXPECT_EQ(j["clips"][0]["outcome"], "hit");
  EXPECT_EQ(j["clips"][0]["first_collision"], 31);
  EXPECT_EQ(j["clips"][0]["lead_frames"], 5);
  EXPECT_EQ(j["clips"][1]["outcome"], "correct rejection");
  EXPECT_TRUE(j["clips"][1]["lead_s"].is_null());
  EXPECT_EQ(j["summary"]["hit_rate"], 1.0);
  EXPECT_EQ(j["summary"]["false_alarm_rate"], 0.0);
  EXPECT_EQ(j["summary"]["median_lead_frames"], 5.0);
  context.resize.clear();
  EXPECT_TRUE(evaluation_json(results, s, context)["resize"].is_null());
}

TEST(Report, MarkdownTableRowsAndSummaryLine) {
  const std::vector<ClipResult> results = two_results();
  const std::string md = markdown_report(results, summarise(results), ReportContext{"m.csv", "99x72", {}});
  EXPECT_NE(md.find("| synthetic/da.avi | approach | collision | 40 | 31 | 36 | 5 | 0.17 | hit | 50.0 | 0.0 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| grating.avi | grating | none | 60 | - | - | - | - | correct rejection | 0.0 | 141.2 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Hit rate 100 % (1 of 1 collision clips); false-alarm rate 0 % (0 of 1 clips without "
                    "collision); median lead time 5.0 frames (0.17 s)."),
            std::string::npos)
      << md;
}

TEST(Report, OutcomeNames) {
  ClipResult r;
  r.clip.collision = true;
  EXPECT_EQ(outcome(r), "miss");
  r.late = true;
  EXPECT_EQ(outcome(r), "late");
  r.error = "x";
  EXPECT_EQ(outcome(r), "error");
  ClipResult n;
  n.false_alarm = true;
  EXPECT_EQ(outcome(n), "false alarm");
}

}  // namespace
}  // namespace lgmd::eval
