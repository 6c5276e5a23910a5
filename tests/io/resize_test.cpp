// Area averaging (cv::resize INTER_AREA) on hand-computed examples, and --resize as a wrapper of any source.
#include <gtest/gtest.h>

#include "io_test_util.hpp"
#include "lgmd/io/y4m.hpp"

namespace lgmd::io {
namespace {

using test::Bytes;
using test::input_error_of;
using test::TempDir;

TEST(ResizeArea, FourByFourToTwoByTwoIsTheMeanOfEachBlock) {
  const Bytes in = {
      0,   10,  100, 110,  //
      20,  30,  120, 131,  //
      200, 201, 50,  50,   //
      202, 205, 50,  54,   //
  };
  GrayImage out;
  resize_area(FrameView::gray(in.data(), {4, 4}), {2, 2}, out);
  EXPECT_EQ(out.size, (Size{2, 2}));
  // Block means: 15, 115.25, 202, 51 (no ties, so no rounding-mode question).
  EXPECT_EQ(out.pixels, (Bytes{15, 115, 202, 51}));
}

TEST(ResizeArea, FractionalFactorsWeighPartlyCoveredPixels) {
  // 3 -> 2 pixels: each output covers 1.5 inputs. out0 = (0 * 1 + 90 * 0.5) / 1.5 = 30,
  // out1 = (90 * 0.5 + 180 * 1) / 1.5 = 150.
  const Bytes in = {0, 90, 180};
  GrayImage out;
  resize_area(FrameView::gray(in.data(), {3, 1}), {2, 1}, out);
  EXPECT_EQ(out.pixels, (Bytes{30, 150}));
}

TEST(ResizeArea, StridedViewsAreResizedLikePackedOnes) {
  // The Y bytes of a 4x2 YUYV frame (chroma 255) must give the same result as the packed Y plane.
  const Bytes yuyv = {0, 255, 10, 255, 100, 255, 110, 255, 20, 255, 30, 255, 120, 255, 131, 255};
  GrayImage out;
  resize_area(FrameView::yuyv_luma(yuyv.data(), {4, 2}, 8), {2, 1}, out);
  EXPECT_EQ(out.pixels, (Bytes{15, 115}));
}

TEST(ResizeArea, RejectsEmptySizes) {
  const Bytes in(4, 0);
  GrayImage out;
  EXPECT_EQ(input_error_of([&] {
              resize_area(FrameView::gray(in.data(), {2, 2}), {0, 1}, out);
            }),
            "cannot resize 2x2 to 0x1");
}

TEST(ResizeArea, OptionWrapsAnySourceAndKeepsItsInfo) {
  TempDir dir;
  const std::string path = dir.file("in.y4m");
  {
    Y4mWriter writer(path, {4, 4}, 15, 1);
    const Bytes a = {0, 10, 100, 110, 20, 30, 120, 131, 200, 201, 50, 50, 202, 205, 50, 54};
    const Bytes b(16, 77);
    writer.write(FrameView::gray(a.data(), {4, 4}));
    writer.write(FrameView::gray(b.data(), {4, 4}));
  }
  OpenOptions options;
  options.resize = Size{2, 2};
  auto source = open_source(path, options);
  EXPECT_EQ(source->info().size, (Size{2, 2}));
  EXPECT_DOUBLE_EQ(source->info().fps, 15.0);
  EXPECT_EQ(source->info().frames, 2);
  const auto frames = test::read_all(*source);
  ASSERT_EQ(frames.size(), 2U);
  EXPECT_EQ(frames[0], (Bytes{15, 115, 202, 51}));
  EXPECT_EQ(frames[1], Bytes(4, 77));
  EXPECT_EQ(source->next_frame(), 2);
}

TEST(ParseSize, AcceptsWxHAndRejectsTheRest) {
  EXPECT_EQ(parse_size("99x72"), (Size{99, 72}));
  EXPECT_EQ(parse_size("1x8192"), (Size{1, 8192}));
  EXPECT_EQ(input_error_of([] { parse_size("99X72"); }), "bad size \"99X72\": expected WxH, e.g. 99x72");
  for (const char* bad : {"", "x", "99x", "x72", "99x72x1", " 99x72", "99 x72", "+99x72", "-1x5", "9.5x3", "99*72"}) {
    EXPECT_NE(input_error_of([&] { parse_size(bad); }).find("expected WxH"), std::string::npos) << bad;
  }
  EXPECT_EQ(input_error_of([] { parse_size("0x72"); }), "bad size \"0x72\": each side must be 1..8192");
  EXPECT_EQ(input_error_of([] { parse_size("8193x1"); }), "bad size \"8193x1\": each side must be 1..8192");
  EXPECT_EQ(input_error_of([] { parse_size("99999999999x1"); }),
            "bad size \"99999999999x1\": each side must be 1..8192");
}

}  // namespace
}  // namespace lgmd::io
