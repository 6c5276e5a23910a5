// PGM/PNG/PPM sequences: a folder sorted by name, printf patterns from 0 or 1, colour to BT.601 gray, size changes.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "io_test_util.hpp"

namespace lgmd::io {
namespace {

using test::input_error_of;
using test::pattern_pixel;
using test::read_all;
using test::TempDir;

cv::Mat gray_frame(Size size, int k) {
  cv::Mat m(size.height, size.width, CV_8UC1);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) m.at<std::uint8_t>(y, x) = pattern_pixel(x, y, k);
  }
  return m;
}

test::Bytes plane(const cv::Mat& m) {
  test::Bytes b;
  for (int y = 0; y < m.rows; ++y) {
    for (int x = 0; x < m.cols; ++x) b.push_back(m.at<std::uint8_t>(y, x));
  }
  return b;
}

void write_image(const std::string& path, const cv::Mat& m) {
  ASSERT_TRUE(cv::imwrite(path, m)) << path;
}

TEST(ImageSequence, FolderIsReadInNameOrderAndSkipsOtherFiles) {
  TempDir dir;
  const Size size{9, 7};  // odd sizes survive exactly
  // Written out of order, mixed formats; b_ sorts after a_, and the .txt is not an image.
  write_image(dir.file("b_002.png"), gray_frame(size, 2));
  write_image(dir.file("a_000.pgm"), gray_frame(size, 0));
  write_image(dir.file("a_001.PNG"), gray_frame(size, 1));
  test::write_file(dir.file("notes.txt"), {'h', 'i'});
  auto source = open_source(dir.str(), {});
  EXPECT_EQ(source->info().size, size);
  EXPECT_EQ(source->info().frames, 3);
  EXPECT_EQ(source->info().name, dir.str());
  const auto frames = read_all(*source);
  ASSERT_EQ(frames.size(), 3U);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(frames[static_cast<std::size_t>(k)], plane(gray_frame(size, k))) << k;
}

TEST(ImageSequence, PatternStartsAtZeroAndStopsAtTheFirstGap) {
  TempDir dir;
  const Size size{6, 4};
  write_image(dir.file("f0000.png"), gray_frame(size, 0));
  write_image(dir.file("f0001.png"), gray_frame(size, 1));
  write_image(dir.file("f0002.png"), gray_frame(size, 2));
  write_image(dir.file("f0004.png"), gray_frame(size, 4));
  auto source = open_source(dir.file("f%04d.png"), {});
  EXPECT_EQ(source->info().frames, 3);
  const auto frames = read_all(*source);
  ASSERT_EQ(frames.size(), 3U);  // 3 is missing, so 4 is never read
  EXPECT_EQ(frames[2], plane(gray_frame(size, 2)));
}

TEST(ImageSequence, PatternStartsAtOneWithoutPadding) {
  TempDir dir;
  const Size size{5, 5};
  for (int k = 1; k <= 11; ++k) write_image(dir.file("img" + std::to_string(k) + ".pgm"), gray_frame(size, k));
  auto source = open_source(dir.file("img%d.pgm"), {});
  const auto frames = read_all(*source);
  ASSERT_EQ(frames.size(), 11U);
  EXPECT_EQ(frames[0], plane(gray_frame(size, 1)));
  EXPECT_EQ(frames[10], plane(gray_frame(size, 11)));
}

TEST(ImageSequence, ColourBecomesBt601Gray) {
  TempDir dir;
  // One pixel each: pure red, green, blue, white, and a mix; BGR order in OpenCV.
  cv::Mat colour(1, 5, CV_8UC3);
  const int rgb[5][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}, {200, 100, 50}};
  for (int i = 0; i < 5; ++i)
    colour.at<cv::Vec3b>(0, i) = cv::Vec3b(static_cast<std::uint8_t>(rgb[i][2]), static_cast<std::uint8_t>(rgb[i][1]),
                                           static_cast<std::uint8_t>(rgb[i][0]));
  for (const char* name : {"c.ppm", "c.png"}) {
    write_image(dir.file(name), colour);
    auto source = open_source(dir.file(name), {});
    const auto frames = read_all(*source);
    ASSERT_EQ(frames.size(), 1U);
    // Y = 0.299 R + 0.587 G + 0.114 B: 76.2, 149.7, 29.1, 255, 124.2 (BT.709 would give 54, 182, 18, 255, 121).
    const int expected[5] = {76, 150, 29, 255, 124};
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(frames[0][static_cast<std::size_t>(i)], expected[i], 1) << name << " " << i;
  }
}

TEST(ImageSequence, PngWithAlphaIsGrayOfItsColour) {
  TempDir dir;
  cv::Mat bgra(1, 1, CV_8UC4, cv::Scalar(0, 0, 255, 10));  // red, nearly transparent
  write_image(dir.file("a.png"), bgra);
  auto source = open_source(dir.file("a.png"), {});
  const auto frames = read_all(*source);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_NEAR(frames[0][0], 76, 1);
}

TEST(ImageSequence, SizeChangeMidStreamNamesTheFileAndFrame) {
  TempDir dir;
  write_image(dir.file("0000.png"), gray_frame({8, 8}, 0));
  write_image(dir.file("0001.png"), gray_frame({8, 8}, 1));
  write_image(dir.file("0002.png"), gray_frame({8, 6}, 2));
  for (const std::string& input : {dir.str(), dir.file("%04d.png")}) {
    auto source = open_source(input, {});
    GrayImage image;
    ASSERT_TRUE(source->read(image));
    ASSERT_TRUE(source->read(image));
    EXPECT_EQ(input_error_of([&] { source->read(image); }),
              dir.file("0002.png") + ": frame 2: image size 8x6 differs from the first image's 8x8");
  }
}

TEST(ImageSequence, CorruptImageNamesTheFileAndFrame) {
  TempDir dir;
  write_image(dir.file("0000.png"), gray_frame({4, 4}, 0));
  test::write_file(dir.file("0001.png"), {0x89, 'P', 'N', 'G', 1, 2, 3});
  auto source = open_source(dir.str(), {});
  GrayImage image;
  ASSERT_TRUE(source->read(image));
  EXPECT_EQ(input_error_of([&] { source->read(image); }),
            dir.file("0001.png") + ": frame 1: cannot decode image (corrupt, or larger than 8192x8192)");
  // A corrupt first image fails at open.
  EXPECT_EQ(input_error_of([&] { open_source(dir.file("0001.png"), {}); }),
            dir.file("0001.png") + ": frame 0: cannot decode image (corrupt, or larger than 8192x8192)");
}

TEST(ImageSequence, EmptyFolderMissingPatternAndBadPattern) {
  TempDir dir;
  test::write_file(dir.file("readme.txt"), {'x'});
  EXPECT_EQ(input_error_of([&] { open_source(dir.str(), {}); }),
            dir.str() + ": no .pgm, .png or .ppm images in the folder");
  EXPECT_EQ(input_error_of([&] { open_source(dir.file("%03d.png"), {}); }),
            dir.file("%03d.png") + ": no image at index 0 or 1 (looked for " + dir.file("000.png") + " and " +
                dir.file("001.png") + ")");
  EXPECT_EQ(input_error_of([&] { open_source(dir.file("%s.png"), {}); }),
            dir.file("%s.png") + ": not an image pattern (need exactly one integer conversion, e.g. frames/%04d.png)");
  EXPECT_EQ(
      input_error_of([&] { open_source(dir.file("%d_%d.png"), {}); }),
      dir.file("%d_%d.png") + ": not an image pattern (need exactly one integer conversion, e.g. frames/%04d.png)");
}

TEST(ImageSequence, PercentPercentIsALiteralPercentSign) {
  TempDir dir;
  write_image(dir.file("50%_0.pgm"), gray_frame({3, 3}, 0));
  auto source = open_source(dir.file("50%%_%d.pgm"), {});
  EXPECT_EQ(read_all(*source).size(), 1U);
}

TEST(ImageSequence, SixteenBitPgmKeepsTheHighByte) {
  TempDir dir;
  cv::Mat deep(1, 2, CV_16UC1);
  deep.at<std::uint16_t>(0, 0) = 0x1234;
  deep.at<std::uint16_t>(0, 1) = 0xff00;
  write_image(dir.file("d.pgm"), deep);
  auto source = open_source(dir.file("d.pgm"), {});
  const auto frames = read_all(*source);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_NEAR(frames[0][0], 0x12, 1);
  EXPECT_NEAR(frames[0][1], 0xff, 1);
}

}  // namespace
}  // namespace lgmd::io
