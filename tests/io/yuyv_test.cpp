// Raw YUYV (Y0 U Y1 V): luminance is every other byte; odd widths and truncated frames are rejected.
#include <gtest/gtest.h>

#include "io_test_util.hpp"

namespace lgmd::io {
namespace {

using test::Bytes;
using test::input_error_of;
using test::read_all;
using test::TempDir;

OpenOptions yuyv(Size size) {
  OpenOptions options;
  options.yuyv = true;
  options.yuyv_size = size;
  return options;
}

TEST(Yuyv, LuminanceIsEveryOtherByte) {
  TempDir dir;
  const std::string path = dir.file("cam.yuv");
  // Two 4x2 frames. Chroma bytes are 200+ so a mix-up shows.
  const Bytes bytes = {
      10, 200, 11, 201, 12, 202, 13, 203,  // frame 0, row 0: Y 10 11 12 13
      20, 210, 21, 211, 22, 212, 23, 213,  // row 1: Y 20 21 22 23
      30, 220, 31, 221, 32, 222, 33, 223,  // frame 1
      40, 230, 41, 231, 42, 232, 43, 233,
  };
  test::write_file(path, bytes);
  auto source = open_source(path, yuyv({4, 2}));
  EXPECT_EQ(source->info().size, (Size{4, 2}));
  EXPECT_EQ(source->info().frames, 2);
  EXPECT_DOUBLE_EQ(source->info().fps, 30.0);
  const auto frames = read_all(*source);
  ASSERT_EQ(frames.size(), 2U);
  EXPECT_EQ(frames[0], (Bytes{10, 11, 12, 13, 20, 21, 22, 23}));
  EXPECT_EQ(frames[1], (Bytes{30, 31, 32, 33, 40, 41, 42, 43}));
}

TEST(Yuyv, ReportsTheGivenFrameRate) {
  TempDir dir;
  test::write_file(dir.file("a.yuv"), Bytes(8, 0));
  OpenOptions options = yuyv({2, 2});
  options.yuyv_fps = 15.0;
  EXPECT_DOUBLE_EQ(open_source(dir.file("a.yuv"), options)->info().fps, 15.0);
}

TEST(Yuyv, TruncatedLastFrameIsAnErrorAfterTheWholeOnes) {
  TempDir dir;
  const std::string path = dir.file("t.yuv");
  test::write_file(path, Bytes(2 * 16 + 5, 7));  // 4x2 frames are 16 bytes: two whole, then 5 bytes
  auto source = open_source(path, yuyv({4, 2}));
  GrayImage image;
  ASSERT_TRUE(source->read(image));
  ASSERT_TRUE(source->read(image));
  EXPECT_EQ(input_error_of([&] { source->read(image); }), path + ": frame 2: truncated frame (5 of 16 bytes)");
}

TEST(Yuyv, EmptyFileHasNoFrames) {
  TempDir dir;
  test::write_file(dir.file("e.yuv"), {});
  auto source = open_source(dir.file("e.yuv"), yuyv({4, 2}));
  EXPECT_TRUE(read_all(*source).empty());
}

TEST(Yuyv, RejectsOddWidthBadSizesAndNoSize) {
  TempDir dir;
  const std::string path = dir.file("x.yuv");
  test::write_file(path, Bytes(64, 0));
  EXPECT_EQ(input_error_of([&] {
              open_source(path, yuyv({5, 2}));
            }),
            path + ": YUYV frame width must be even (got 5x2)");
  EXPECT_EQ(input_error_of([&] {
              open_source(path, yuyv({0, 2}));
            }),
            path + ": bad YUYV frame size 0x2 (each side must be 1..8192)");
  EXPECT_EQ(input_error_of([&] {
              open_source(path, yuyv({8194, 2}));
            }),
            path + ": bad YUYV frame size 8194x2 (each side must be 1..8192)");
  OpenOptions no_size;
  no_size.yuyv = true;
  EXPECT_EQ(input_error_of([&] { open_source(path, no_size); }),
            path + ": raw YUYV input needs a frame size (--size WxH)");
  EXPECT_EQ(input_error_of([&] {
              open_source(dir.file("none.yuv"), yuyv({4, 2}));
            }),
            dir.file("none.yuv") + ": cannot open (No such file or directory)");
}

TEST(Yuyv, WithoutTheOptionARawFileIsRefusedWithAHint) {
  TempDir dir;
  test::write_file(dir.file("x.yuv"), Bytes(64, 0));
  EXPECT_EQ(input_error_of([&] { open_source(dir.file("x.yuv"), {}); }),
            dir.file("x.yuv") + ": raw frames need --yuyv --size WxH (only packed YUYV is supported)");
}

}  // namespace
}  // namespace lgmd::io
