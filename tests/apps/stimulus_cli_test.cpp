// End to end: `lgmd stimulus` writes a Y4M clip and its ground-truth sidecar, deterministically per seed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "lgmd/io/frame_source.hpp"

namespace lgmd::test {
namespace {

TEST(StimulusCli, WritesClipAndSidecar) {
  const TempDir dir;
  const CommandResult r = run_lgmd("stimulus approach -d 2 -v 2 --tail 2 -o '" + dir.file("a.y4m") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  auto source = io::open_source(dir.file("a.y4m"), {});
  EXPECT_EQ(source->info().size, (Size{99, 72}));
  EXPECT_EQ(source->info().fps, 30.0);
  io::GrayImage image;
  int frames = 0;
  while (source->read(image)) {
    ++frames;
  }
  EXPECT_EQ(frames, 33);  // contact at frame 30, then 2 tail frames
  const nlohmann::json j = nlohmann::json::parse(read_file(dir.file("a.json")));
  EXPECT_EQ(j["kind"], "approach");
  EXPECT_EQ(j["contact_frame"], 30);
  EXPECT_EQ(j["frames"], 33);
  EXPECT_EQ(j["distance_m"].size(), 33u);
  EXPECT_EQ(j["options"]["speed_m_s"], 2.0);
}

TEST(StimulusCli, SameSeedSameBytesOtherSeedOtherBytes) {
  const TempDir dir;
  const std::string common = "stimulus rotation --frames 5 --noise 3 --size 40x30 ";
  ASSERT_EQ(run_lgmd(common + "--seed 5 -o '" + dir.file("a.y4m") + "'").status, 0);
  ASSERT_EQ(run_lgmd(common + "--seed 5 -o '" + dir.file("b.y4m") + "'").status, 0);
  ASSERT_EQ(run_lgmd(common + "--seed 6 -o '" + dir.file("c.y4m") + "'").status, 0);
  const std::string a = read_file(dir.file("a.y4m"));
  EXPECT_EQ(a.size(), std::string("YUV4MPEG2 W40 H30 F30:1 Ip A1:1 Cmono\n").size() + 5 * (6 + 1200));
  EXPECT_EQ(a, read_file(dir.file("b.y4m")));
  EXPECT_NE(a, read_file(dir.file("c.y4m")));
}

TEST(StimulusCli, EveryKindRenders) {
  const TempDir dir;
  for (const char* kind : {"approach", "recede", "translate", "grating", "rotation", "static", "flicker"}) {
    const CommandResult r =
        run_lgmd(std::string("stimulus ") + kind + " --frames 3 --size 20x16 -o '" + dir.file("k.y4m") + "'");
    EXPECT_EQ(r.status, 0) << kind << ": " << r.err;
  }
}

TEST(StimulusCli, BadOptionsGiveOneLineErrors) {
  const TempDir dir;
  const std::string out = " -o '" + dir.file("x.y4m") + "'";
  CommandResult r = run_lgmd("stimulus loom" + out);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("loom"), std::string::npos) << r.err;
  r = run_lgmd("stimulus static --noise -1" + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lgmd: error: stimulus: noise must be in [0.000000, 255.000000], got -1.000000\n");
  r = run_lgmd("stimulus approach --size 3x3" + out);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("frame size"), std::string::npos) << r.err;
  EXPECT_EQ(count_lines(r.err), 1u);
  r = run_lgmd("stimulus approach -o /nonexistent/dir/x.y4m");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
}

}  // namespace
}  // namespace lgmd::test
