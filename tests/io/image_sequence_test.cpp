// PGM/PNG/PPM sequences: a folder sorted by name, printf patterns from 0 or 1, colour to BT.601 gray, size changes.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <random>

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
  test::Bytes png = test::read_file(dir.file("0000.png"));
  png.resize(40);  // cut inside the first data chunk
  test::write_file(dir.file("0001.png"), png);
  auto source = open_source(dir.str(), {});
  GrayImage image;
  ASSERT_TRUE(source->read(image));
  EXPECT_EQ(input_error_of([&] { source->read(image); }),
            dir.file("0001.png") + ": frame 1: truncated PNG (no IEND chunk)");
  // A bad first image fails at open.
  test::write_file(dir.file("x.png"), {'G', 'I', 'F', '8', '9', 'a'});
  EXPECT_EQ(input_error_of([&] { open_source(dir.file("x.png"), {}); }),
            dir.file("x.png") + ": frame 0: not a PGM, PPM or PNG image");
}

/// A file of `text` (the PNM header and any ASCII raster) followed by `raster` bytes.
std::string pnm_file(const TempDir& dir, const std::string& name, const std::string& text,
                     const test::Bytes& raster = {}) {
  test::Bytes bytes(text.begin(), text.end());
  bytes.insert(bytes.end(), raster.begin(), raster.end());
  test::write_file(dir.file(name), bytes);
  return dir.file(name);
}

TEST(Pnm, BinaryAsciiCommentsAndMaxval) {
  TempDir dir;
  auto one = [&](const std::string& path) {
    auto source = open_source(path, {});
    const auto frames = read_all(*source);
    EXPECT_EQ(frames.size(), 1U);
    return frames.empty() ? test::Bytes{} : frames[0];
  };
  EXPECT_EQ(one(pnm_file(dir, "a.pgm", "P5\n# made by hand\n3 2\n255\n", {0, 1, 2, 253, 254, 255})),
            (test::Bytes{0, 1, 2, 253, 254, 255}));
  EXPECT_EQ(one(pnm_file(dir, "b.pgm", "P2\n# a comment\n3 1 255\n 7\n 8\n9 ")), (test::Bytes{7, 8, 9}));
  // maxval 1000: v * 255 / 1000 rounded: 0, 128 (127.5 up), 255.
  EXPECT_EQ(one(pnm_file(dir, "c.pgm", "P5 3 1 1000\n", {0, 0, 0x01, 0xf4, 0x03, 0xe8})), (test::Bytes{0, 128, 255}));
  // 16-bit big-endian samples with maxval 65535: 0x1234 -> 18.14 -> 18.
  EXPECT_EQ(one(pnm_file(dir, "d.pgm", "P5 1 1 65535\n", {0x12, 0x34})), (test::Bytes{18}));
  // P3: red, green, blue -> (4899 R + 9617 G + 1868 B + 8192) >> 14 = 76, 150, 29.
  EXPECT_EQ(one(pnm_file(dir, "e.ppm", "P3 3 1 255\n255 0 0  0 255 0  0 0 255\n")), (test::Bytes{76, 150, 29}));
}

TEST(Pnm, MalformedFilesAreRefusedWithAReason) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"P5 3 2\n", "bad PGM/PPM header"},
      {"P5 3 2 255", "bad PGM/PPM header"},
      {"P5 0 2 255\n", "image of 0x2 is not 1..8192 per side"},
      {"P5 20000 20000 255\nabc", "image of 20000x20000 is not 1..8192 per side"},
      {"P5 99999999999 2 255\n", "bad PGM/PPM header"},
      {"P5 3 2 0\n", "bad PGM/PPM maxval 0 (must be 1..65535)"},
      {"P5 3 2 70000\n", "bad PGM/PPM maxval 70000 (must be 1..65535)"},
      {"P5 3 2 255\nabc", "truncated PGM/PPM raster (3 of 6 bytes)"},
      {"P6 2 2 255\nabc", "truncated PGM/PPM raster (3 of 12 bytes)"},
      {"P5 2 1 100\n\x65\x01", "bad PGM/PPM sample (beyond maxval or not a number)"},
      {"P2 2 1 255\n1 x", "bad PGM/PPM sample (beyond maxval or not a number)"},
      {"P4 8 1\n\xff", "unsupported PNM type P4 (only P2, P3, P5 and P6)"},
  };
  for (const auto& [text, reason] : cases) {
    const std::string path = pnm_file(dir, "bad.pgm", text);
    EXPECT_EQ(input_error_of([&] { open_source(path, {}); }), path + ": frame 0: " + reason) << text;
  }
}

TEST(Pnm, PpmGivesExactlyThePngPathsGray) {
  // Our PPM decoder and OpenCV's cvtColor (used for PNG) must agree on every pixel of a random image.
  TempDir dir;
  cv::Mat colour(17, 23, CV_8UC3);
  cv::randu(colour, cv::Scalar::all(0), cv::Scalar::all(256));
  write_image(dir.file("r.ppm"), colour);
  write_image(dir.file("r.png"), colour);
  const auto ppm = read_all(*open_source(dir.file("r.ppm"), {}));
  const auto png = read_all(*open_source(dir.file("r.png"), {}));
  ASSERT_EQ(ppm.size(), 1U);
  ASSERT_EQ(png.size(), 1U);
  EXPECT_EQ(ppm[0], png[0]);
}

TEST(Png, HugeOrCorruptHeadersAreRefusedBeforeDecoding) {
  TempDir dir;
  write_image(dir.file("ok.png"), gray_frame({4, 4}, 0));
  const test::Bytes good = test::read_file(dir.file("ok.png"));
  ASSERT_GT(good.size(), 33U);
  test::Bytes huge = good;
  huge[16] = 0;  // IHDR width (big-endian at bytes 16..19) := 0x00010004 = 65540
  huge[17] = 1;
  test::write_file(dir.file("huge.png"), huge);
  // The CRC no longer matches, which is caught first; a header with a fixed CRC would hit the size check.
  EXPECT_EQ(input_error_of([&] { open_source(dir.file("huge.png"), {}); }),
            dir.file("huge.png") + ": frame 0: corrupt PNG (chunk CRC mismatch)");
  test::Bytes flipped = good;
  flipped[good.size() / 2] ^= 0x40;
  test::write_file(dir.file("flip.png"), flipped);
  EXPECT_NE(input_error_of([&] { open_source(dir.file("flip.png"), {}); }).find(": frame 0: "), std::string::npos);
}

TEST(ImageProperty, RandomCorruptionGivesFramesOrAnInputError) {
  TempDir dir;
  write_image(dir.file("g.png"), gray_frame({12, 9}, 3));
  write_image(dir.file("g.pgm"), gray_frame({12, 9}, 3));
  write_image(dir.file("c.ppm"), cv::Mat(9, 12, CV_8UC3, cv::Scalar(1, 2, 3)));
  std::mt19937 rng(601);
  int ok = 0;
  int errors = 0;
  for (const char* name : {"g.png", "g.pgm", "c.ppm"}) {
    const test::Bytes original = test::read_file(dir.file(name));
    const std::string base = dir.file("fuzz");
    for (int trial = 0; trial < 150; ++trial) {
      test::Bytes bytes = original;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits; ++e) {
        switch (rng() % 3) {
          case 0: bytes[rng() % bytes.size()] = static_cast<std::uint8_t>(rng()); break;
          case 1: bytes.resize(rng() % (bytes.size() + 1)); break;
          default:
            bytes.insert(bytes.begin() + static_cast<std::ptrdiff_t>(rng() % (bytes.size() + 1)),
                         static_cast<std::uint8_t>(rng()));
        }
        if (bytes.empty()) break;
      }
      const std::string path = base + std::to_string(trial) + "_" + name;  // a new name: see survives() in y4m_test.cpp
      test::write_file(path, bytes);
      try {
        auto source = open_source(path, {});
        const auto frames = read_all(*source);
        EXPECT_EQ(frames.size(), 1U);
        ++ok;
      } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0U) << e.what();
        ++errors;
      }
    }
  }
  EXPECT_GT(ok, 10);
  EXPECT_GT(errors, 100);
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
