// End to end: `lgmd experiment fixed` writes records, figures and an honest summary.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "lgmd/io/record_format.hpp"
#include "plot_helpers.hpp"

namespace lgmd::test {
namespace {

TEST(ExperimentCli, FixedWritesRecordsSummaryAndFigures) {
  const bool plots = have_matplotlib();
  const TempDir dir;
  const CommandResult r =
      run_lgmd(std::string("experiment fixed -o '") + dir.file("x") + "'" + (plots ? "" : " --no-plots"));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir.file("x/summary.json")));
  ASSERT_EQ(j["cases"].size(), 12u);
  int agree = 0;
  for (const auto& c : j["cases"]) {
    const std::string id = c["id"];
    const std::vector<Record> records = io::read_records(dir.file("x/records/" + id + ".csv"));
    EXPECT_EQ(records.size(), c["frames"].get<std::size_t>()) << id;
    EXPECT_TRUE(std::filesystem::exists(dir.file("x/records/" + id + ".json"))) << id;
    // The verdict follows from the numbers.
    const int first = c["first_collision"];
    const int contact = c["contact_frame"];
    const bool expected = c["expect_collision"];
    const bool same = expected ? (first >= 0 && first <= contact) : first < 0;
    EXPECT_EQ(c["as_paper"].get<bool>(), same) << id;
    agree += same ? 1 : 0;
    if (id == "approach_dark") {
      EXPECT_EQ(contact, 60);  // 3 m at 1.5 m/s, 30 fps
    }
  }
  EXPECT_EQ(j["as_paper"], agree);
  const std::string md = read_file(dir.file("x/summary.md"));
  EXPECT_NE(md.find(std::to_string(agree) + " of 12 cases behave as the paper describes"), std::string::npos);
  EXPECT_EQ(r.out, md);
  if (plots) {
    for (const char* figure : {"fig5_gratings", "fig6_lateral_vs_approach", "fig7_rotation"}) {
      EXPECT_TRUE(is_png(dir.file(std::string("x/") + figure + ".png"))) << figure;
      EXPECT_TRUE(is_svg(dir.file(std::string("x/") + figure + ".svg"))) << figure;
    }
  }
}

TEST(ExperimentCli, UnknownExperimentIsRefused) {
  const CommandResult r = run_lgmd("experiment moving");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("moving"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace lgmd::test
