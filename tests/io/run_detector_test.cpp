// run_detector's hook between frames: live parameter changes take effect from the next frame, on
// both detector paths, and a detector's refusal leaves its parameters as they were.
#include "lgmd/io/run_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace lgmd::io {
namespace {

// A dark square looming on a light background: spikes at frames 61-65 with Table 1.
std::string write_clip(const test::TempDir& dir) {
  const std::string path = dir.file("loom.y4m");
  std::ofstream out(path, std::ios::binary);
  out << "YUV4MPEG2 W99 H72 F30:1 Ip A1:1 Cmono\n";
  for (int f = 0; f < 90; ++f) {
    out << "FRAME\n";
    const int half = static_cast<int>(3.0 * std::pow(1.12, std::max(0, f - 40)));
    for (int y = 0; y < 72; ++y) {
      for (int x = 0; x < 99; ++x) {
        out.put(static_cast<char>(std::abs(x - 49) <= half && std::abs(y - 36) <= half ? 20 : 200));
      }
    }
  }
  return path;
}

std::vector<Record> records_of(const std::string& clip, DetectorPath path, const BeforeFrame& before_frame = {}) {
  std::vector<Record> records;
  auto source = open_source(clip, {});
  run_detector(
      *source, Params{}, [&](const Record& r) { records.push_back(r); }, path, before_frame);
  return records;
}

class RunDetectorHook : public ::testing::TestWithParam<DetectorPath> {};

TEST_P(RunDetectorHook, ChangesTakeEffectFromTheNextFrame) {
  const test::TempDir dir;
  const std::string clip = write_clip(dir);
  const std::vector<Record> ref = records_of(clip, GetParam());
  ASSERT_EQ(ref.size(), 90U);
  int calls = 0;
  const std::vector<Record> tuned = records_of(clip, GetParam(), [&](LiveDetector& detector) {
    EXPECT_EQ(detector.frames(), static_cast<std::uint32_t>(calls));
    ++calls;
    if (detector.frames() == 50) {
      Params p = detector.params();
      p.T_s = 100.0;
      EXPECT_TRUE(detector.set_params(p).ok());
      EXPECT_EQ(detector.params().T_s, 100.0);
    }
  });
  EXPECT_EQ(calls, 91);  // before each frame, and once more before the end is found
  ASSERT_EQ(tuned.size(), 90U);
  int spikes_after = 0;
  for (std::size_t i = 0; i < 90; ++i) {
    if (i < 50) {
      EXPECT_EQ(tuned[i], ref[i]) << i;
    } else {
      EXPECT_FALSE(tuned[i].spike) << i;
      EXPECT_EQ(tuned[i].K, ref[i].K) << i;
      spikes_after += ref[i].spike ? 1 : 0;
    }
  }
  EXPECT_GT(spikes_after, 0);
}

TEST_P(RunDetectorHook, ARefusedChangeKeepsTheParameters) {
  const test::TempDir dir;
  const std::string clip = write_clip(dir);
  const std::vector<Record> ref = records_of(clip, GetParam());
  const std::vector<Record> same = records_of(clip, GetParam(), [&](LiveDetector& detector) {
    Params p = detector.params();
    p.T_s = -1.0;
    EXPECT_FALSE(detector.set_params(p).ok());
    EXPECT_EQ(detector.params(), Params{});
  });
  EXPECT_EQ(same, ref);
}

INSTANTIATE_TEST_SUITE_P(BothPaths, RunDetectorHook,
                         ::testing::Values(DetectorPath::float_reference, DetectorPath::integer));

}  // namespace
}  // namespace lgmd::io
