// Y4M: writer/reader round trip, every chroma layout with a known Y plane, and every malformed input we reject.
#include "lgmd/io/y4m.hpp"

#include <gtest/gtest.h>

#include <random>

#include "io_test_util.hpp"

namespace lgmd::io {
namespace {

using test::append;
using test::Bytes;
using test::input_error_of;
using test::pattern_pixel;
using test::read_all;
using test::TempDir;
using test::write_file;

/// A Y4M file with `header_tags` after the magic, `frames` frames whose Y plane is pattern_pixel() and whose
/// `chroma_bytes` of chroma are 0xEE (a value the Y pattern never takes in these tests' first rows).
Bytes make_y4m(const std::string& header_tags, Size size, int frames, std::size_t chroma_bytes,
               const std::string& frame_line = "FRAME") {
  Bytes bytes;
  append(bytes, "YUV4MPEG2 " + header_tags + "\n");
  for (int k = 0; k < frames; ++k) {
    append(bytes, frame_line + "\n");
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) bytes.push_back(pattern_pixel(x, y, k));
    }
    bytes.insert(bytes.end(), chroma_bytes, 0xEE);
  }
  return bytes;
}

Bytes expected_plane(Size size, int k) {
  Bytes plane;
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) plane.push_back(pattern_pixel(x, y, k));
  }
  return plane;
}

TEST(Y4mWriter, MonoRoundTrip) {
  TempDir dir;
  const std::string path = dir.file("mono.y4m");
  const Size size{7, 5};
  {
    Y4mWriter writer(path, size, 25, 1);
    for (int k = 0; k < 3; ++k) {
      const Bytes plane = expected_plane(size, k);
      writer.write(FrameView::gray(plane.data(), size));
    }
    writer.close();
  }
  auto source = open_y4m(path);
  EXPECT_EQ(source->info().size, size);
  EXPECT_DOUBLE_EQ(source->info().fps, 25.0);
  EXPECT_EQ(source->info().frames, 3);
  const auto frames = read_all(*source);
  ASSERT_EQ(frames.size(), 3U);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(frames[static_cast<std::size_t>(k)], expected_plane(size, k)) << k;
  EXPECT_EQ(source->next_frame(), 3);
}

TEST(Y4mWriter, WritesTheExactHeaderAndFrameLines) {
  TempDir dir;
  const std::string path = dir.file("h.y4m");
  const Bytes plane{1, 2, 3, 4, 5, 6};
  {
    Y4mWriter writer(path, Size{3, 2}, 30000, 1001);
    writer.write(FrameView::gray(plane.data(), Size{3, 2}));
  }
  const test::Bytes bytes = test::read_file(path);
  const std::string text(bytes.begin(), bytes.end());
  EXPECT_EQ(text, std::string("YUV4MPEG2 W3 H2 F30000:1001 Ip A1:1 Cmono\nFRAME\n") + "\x01\x02\x03\x04\x05\x06");
}

TEST(Y4mWriter, WritesStridedViewsAndRejectsAnotherSize) {
  TempDir dir;
  const std::string path = dir.file("s.y4m");
  const Bytes yuyv{10, 200, 11, 201, 12, 202, 13, 203};  // 4x1 YUYV: Y = 10 11 12 13
  Y4mWriter writer(path, Size{4, 1});
  writer.write(FrameView::yuyv_luma(yuyv.data(), Size{4, 1}, 8));
  const Bytes small{1, 2};
  EXPECT_EQ(input_error_of([&] {
              writer.write(FrameView::gray(small.data(), Size{2, 1}));
            }),
            path + ": frame 1: size 2x1 does not match the stream's 4x1");
  writer.close();
  auto source = open_y4m(path);
  const auto frames = read_all(*source);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0], (Bytes{10, 11, 12, 13}));
}

TEST(Y4mWriter, RejectsBadSizesRatesAndPaths) {
  EXPECT_NE(input_error_of([] {
              Y4mWriter w("/nonexistent-dir/x.y4m", Size{4, 4});
            }).find("cannot create"),
            std::string::npos);
  EXPECT_NE(input_error_of([] {
              Y4mWriter w("x.y4m", Size{0, 4});
            }).find("each side must be 1..8192"),
            std::string::npos);
  EXPECT_NE(input_error_of([] {
              Y4mWriter w("x.y4m", Size{4, 4}, 30, 0);
            }).find("bad Y4M frame rate 30:0"),
            std::string::npos);
}

struct Layout {
  std::string tag;  // the C tag ("" for none)
  Size size;
  std::size_t chroma_bytes;  // hand-computed: both chroma planes of one frame
};

class Y4mLayouts : public ::testing::TestWithParam<Layout> {};

TEST_P(Y4mLayouts, LuminanceIsTheYPlane) {
  const Layout& layout = GetParam();
  TempDir dir;
  const std::string path = dir.file("c.y4m");
  std::string tags = "W";  // built by appending: GCC 12 warns falsely (-Wrestrict) on some string sums
  tags += std::to_string(layout.size.width);
  tags += " H";
  tags += std::to_string(layout.size.height);
  tags += " F30:1 Ip A0:0 ";
  tags += layout.tag;
  write_file(path, make_y4m(tags, layout.size, 4, layout.chroma_bytes));
  auto source = open_y4m(path);
  EXPECT_EQ(source->info().size, layout.size);
  EXPECT_EQ(source->info().frames, 4);  // exact only if we skip exactly the right chroma bytes
  const auto frames = read_all(*source);
  ASSERT_EQ(frames.size(), 4U);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(frames[static_cast<std::size_t>(k)], expected_plane(layout.size, k)) << k;
}

INSTANTIATE_TEST_SUITE_P(AllChromaTags, Y4mLayouts,
                         ::testing::Values(Layout{"Cmono", {5, 3}, 0}, Layout{"Cmono", {4, 4}, 0},
                                           Layout{"C420jpeg", {5, 3}, 2 * 3 * 2},   // chroma 3x2 (ceil) each
                                           Layout{"C420jpeg", {6, 4}, 2 * 3 * 2},   // chroma 3x2 each
                                           Layout{"C420paldv", {7, 7}, 2 * 4 * 4},  // chroma 4x4 each
                                           Layout{"C420mpeg2", {4, 2}, 2 * 2 * 1},  // chroma 2x1 each
                                           Layout{"C420", {1, 1}, 2 * 1 * 1},       // chroma 1x1 each
                                           Layout{"", {5, 5}, 2 * 3 * 3},           // no C tag: 420jpeg
                                           Layout{"C422", {5, 3}, 2 * 3 * 3},       // chroma 3x3 each
                                           Layout{"C422", {6, 2}, 2 * 3 * 2},       // chroma 3x2 each
                                           Layout{"C444", {3, 2}, 2 * 3 * 2}, Layout{"C444", {4, 4}, 2 * 4 * 4}));

TEST(Y4mReader, IgnoresCommentsUnknownTagsAndFrameParameters) {
  TempDir dir;
  const std::string path = dir.file("x.y4m");
  const Size size{4, 3};
  write_file(path, make_y4m("W4  H3 F24000:1001 It A10:11 C444 XYSCSS=444 XCOLORRANGE=FULL Zfuture", size, 2, 24,
                            "FRAME Ib XSOMETHING=1"));
  auto source = open_y4m(path);
  EXPECT_NEAR(source->info().fps, 23.976, 1e-3);
  EXPECT_FALSE(source->info().frames.has_value());  // FRAME lines with parameters: the count is not exact
  const auto frames = read_all(*source);
  ASSERT_EQ(frames.size(), 2U);
  EXPECT_EQ(frames[1], expected_plane(size, 1));
}

TEST(Y4mReader, UnknownRateAndNoFrames) {
  TempDir dir;
  const std::string path = dir.file("empty.y4m");
  write_file(path, make_y4m("W4 H4 F0:0 Cmono", Size{4, 4}, 0, 0));
  auto source = open_y4m(path);
  EXPECT_EQ(source->info().fps, 0.0);
  EXPECT_EQ(source->info().frames, 0);
  GrayImage image;
  EXPECT_FALSE(source->read(image));
  EXPECT_FALSE(source->read(image));  // stays at the end
}

TEST(Y4mReader, TruncatedFrameReturnsTheFramesBeforeItThenNamesIt) {
  TempDir dir;
  const std::string path = dir.file("t.y4m");
  const Size size{5, 3};
  Bytes bytes = make_y4m("W5 H3 F30:1 C420jpeg", size, 4, 12);
  bytes.resize(bytes.size() - 17);  // frame 3 keeps 27 - 17 = 10 of its 27 payload bytes
  write_file(path, bytes);
  auto source = open_y4m(path);
  GrayImage image;
  for (int k = 0; k < 3; ++k) {
    ASSERT_TRUE(source->read(image));
    EXPECT_EQ(image.pixels, expected_plane(size, k));
  }
  EXPECT_EQ(input_error_of([&] { source->read(image); }), path + ": frame 3: truncated frame (10 of 27 bytes)");
  // Truncated inside the chroma planes (all of Y present) is just as much an error.
  bytes = make_y4m("W5 H3 F30:1 C420jpeg", size, 1, 12);
  bytes.pop_back();
  write_file(path, bytes);
  source = open_y4m(path);
  EXPECT_EQ(input_error_of([&] { source->read(image); }), path + ": frame 0: truncated frame (26 of 27 bytes)");
}

TEST(Y4mReader, HugeDeclaredFrameWithoutDataDoesNotAllocateIt) {
  TempDir dir;
  const std::string path = dir.file("huge.y4m");
  Bytes bytes;
  append(bytes, "YUV4MPEG2 W8192 H8192 F30:1 C444\nFRAME\nabc");
  write_file(path, bytes);
  auto source = open_y4m(path);
  GrayImage image;
  EXPECT_EQ(input_error_of([&] { source->read(image); }), path + ": frame 0: truncated frame (3 of 201326592 bytes)");
  EXPECT_LE(image.pixels.capacity(), std::size_t{1} << 16);  // grew only as far as the data went
}

struct Malformed {
  std::string name;
  std::string bytes;
  std::string message;  // what() after "PATH: "
};

class Y4mMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(Y4mMalformed, IsRejectedWithOneLine) {
  const Malformed& m = GetParam();
  TempDir dir;
  const std::string path = dir.file("bad.y4m");
  write_file(path, Bytes(m.bytes.begin(), m.bytes.end()));
  const std::string what = input_error_of([&] {
    auto source = open_y4m(path);
    GrayImage image;
    while (source->read(image)) {
    }
  });
  EXPECT_EQ(what, path + ": " + m.message);
  EXPECT_EQ(what.find('\n'), std::string::npos);
}

const std::string kGoodFrame = "FRAME\n" + std::string(16, 'y');  // a 4x4 mono frame

INSTANTIATE_TEST_SUITE_P(
    EveryCase, Y4mMalformed,
    ::testing::Values(
        Malformed{"Empty", "", "empty input (no Y4M header)"},
        Malformed{"NotY4m", "GIF89a\x01\x02", "not a Y4M file (no YUV4MPEG2 header; starts with \"GIF89a\\x01\\x02\")"},
        Malformed{"OldMagic", "YUV4MPEG W4 H4\n",
                  "not a Y4M file (no YUV4MPEG2 header; starts with \"YUV4MPEG W4 H4\")"},
        Malformed{"MagicGlued", "YUV4MPEG2W4 H4\n",
                  "not a Y4M file (no YUV4MPEG2 header; starts with \"YUV4MPEG2W4 H4\")"},
        Malformed{"HeaderNoNewline", "YUV4MPEG2 W4 H4", "truncated Y4M header (no end of line)"},
        Malformed{"NoWidth", "YUV4MPEG2 H4 F30:1 Cmono\n", "Y4M header has no width (W)"},
        Malformed{"NoHeight", "YUV4MPEG2 W4 F30:1 Cmono\n", "Y4M header has no height (H)"},
        Malformed{"MagicOnly", "YUV4MPEG2\n", "Y4M header has no width (W)"},
        Malformed{"ZeroWidth", "YUV4MPEG2 W0 H4\n", "bad width \"W0\" (must be 1..8192)"},
        Malformed{"ZeroHeight", "YUV4MPEG2 W4 H0\n", "bad height \"H0\" (must be 1..8192)"},
        Malformed{"WideWidth", "YUV4MPEG2 W8193 H4\n", "bad width \"W8193\" (must be 1..8192)"},
        Malformed{"TallHeight", "YUV4MPEG2 W4 H100000\n", "bad height \"H100000\" (must be 1..8192)"},
        Malformed{"OverflowWidth", "YUV4MPEG2 W99999999999999999999 H4\n",
                  "bad width \"W99999999999999999999\" (must be 1..8192)"},
        Malformed{"NegativeWidth", "YUV4MPEG2 W-4 H4\n", "bad width \"W-4\" (must be 1..8192)"},
        Malformed{"EmptyWidth", "YUV4MPEG2 W H4\n", "bad width \"W\" (must be 1..8192)"},
        Malformed{"TextWidth", "YUV4MPEG2 W4x H4\n", "bad width \"W4x\" (must be 1..8192)"},
        Malformed{"RateZeroDen", "YUV4MPEG2 W4 H4 F30:0\n",
                  "bad frame rate \"F30:0\" (expected F<num>:<den>, e.g. F30:1)"},
        Malformed{"RateZeroNum", "YUV4MPEG2 W4 H4 F0:1\n",
                  "bad frame rate \"F0:1\" (expected F<num>:<den>, e.g. F30:1)"},
        Malformed{"RateNoColon", "YUV4MPEG2 W4 H4 F30\n", "bad frame rate \"F30\" (expected F<num>:<den>, e.g. F30:1)"},
        Malformed{"RateText", "YUV4MPEG2 W4 H4 Fa:b\n", "bad frame rate \"Fa:b\" (expected F<num>:<den>, e.g. F30:1)"},
        Malformed{"RateNegative", "YUV4MPEG2 W4 H4 F-30:1\n",
                  "bad frame rate \"F-30:1\" (expected F<num>:<den>, e.g. F30:1)"},
        Malformed{"UnknownChroma", "YUV4MPEG2 W4 H4 C420p10\n",
                  "unsupported colour space \"C420p10\" (supported: mono, 420jpeg, 420paldv, 420mpeg2, 420, 422, 444)"},
        Malformed{"EmptyChroma", "YUV4MPEG2 W4 H4 C\n",
                  "unsupported colour space \"C\" (supported: mono, 420jpeg, 420paldv, 420mpeg2, 420, 422, 444)"},
        Malformed{"LongHeader", "YUV4MPEG2 W4 H4 X" + std::string(5000, 'a') + "\n",
                  "Y4M header longer than 4096 bytes"},
        Malformed{"NotFrame", "YUV4MPEG2 W4 H4 Cmono\n" + kGoodFrame + "FRAMX\n",
                  "frame 1: expected \"FRAME\", got \"FRAMX\""},
        Malformed{"Frames", "YUV4MPEG2 W4 H4 Cmono\nFRAMES\n", "frame 0: expected \"FRAME\", got \"FRAMES\""},
        Malformed{"LowerCase", "YUV4MPEG2 W4 H4 Cmono\nframe\n", "frame 0: expected \"FRAME\", got \"f\""},
        Malformed{"ExtraPayload", "YUV4MPEG2 W4 H4 Cmono\n" + kGoodFrame + "y",
                  "frame 1: expected \"FRAME\", got \"y\""},
        Malformed{"TruncatedFrameLine", "YUV4MPEG2 W4 H4 Cmono\n" + kGoodFrame + "FRA",
                  "frame 1: truncated FRAME header"},
        Malformed{"LongFrameLine", "YUV4MPEG2 W4 H4 Cmono\nFRAME " + std::string(2000, 'p') + "\n",
                  "frame 0: FRAME header longer than 1024 bytes"},
        Malformed{"TruncatedPayload", "YUV4MPEG2 W4 H4 Cmono\n" + kGoodFrame + "FRAME\nyyyyy",
                  "frame 1: truncated frame (5 of 16 bytes)"}),
    [](const ::testing::TestParamInfo<Malformed>& param) { return param.param.name; });

TEST(Y4mReader, MissingFileAndFolder) {
  TempDir dir;
  EXPECT_EQ(input_error_of([&] { open_y4m(dir.file("none.y4m")); }),
            dir.file("none.y4m") + ": cannot open (No such file or directory)");
  EXPECT_EQ(input_error_of([&] { open_y4m(dir.str()); }), dir.str() + ": is a directory");
}

/// Runs the reader over `bytes` to the end; true if it ended cleanly, false on InputError. Anything else
/// (another exception, a crash, a sanitizer report) fails the test.
bool survives(const std::string& base, const Bytes& bytes, int* frames) {
  // A new name every time: rewriting one file makes ext4 flush it to disk on close (auto_da_alloc), 1000x slower.
  static int serial = 0;
  const std::string path = base + "." + std::to_string(++serial);
  struct Remove {
    const std::string& path;
    ~Remove() { std::remove(path.c_str()); }
  } remove{path};
  write_file(path, bytes);
  *frames = 0;
  try {
    auto source = open_y4m(path);
    GrayImage image;
    while (source->read(image)) {
      EXPECT_EQ(image.size, source->info().size);
      EXPECT_EQ(image.pixels.size(),
                static_cast<std::size_t>(image.size.width) * static_cast<std::size_t>(image.size.height));
      ++*frames;
    }
    return true;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0U) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return false;
  }
}

TEST(Y4mProperty, RandomInputsGiveFramesOrAnInputError) {
  TempDir dir;
  const std::string path = dir.file("random.y4m");
  std::mt19937 rng(20180708);
  const std::vector<std::string> tags = {"W4",   "H3",     "W1",    "H1",   "W0",     "W8192", "H8192", "F30:1",
                                         "F0:0", "F1:0",   "Cmono", "C420", "C422",   "C444",  "C411",  "Ip",
                                         "A1:1", "XFOO=1", "W-1",   "H",    "W65536", "",      "F:"};
  int clean = 0;
  int errors = 0;
  int with_frames = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    Bytes bytes;
    const int kind = static_cast<int>(rng() % 3);
    if (kind == 0) {  // pure noise
      bytes.resize(rng() % 200);
      for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    } else {  // a plausible header, then FRAME lines and payloads of random lengths, sometimes corrupted
      std::string header = "YUV4MPEG2";
      const int n = static_cast<int>(rng() % 6);
      for (int i = 0; i < n; ++i) header += " " + tags[rng() % tags.size()];
      if (kind == 2) header = "YUV4MPEG2 W4 H3 " + tags[rng() % tags.size()];  // mono 12, 420 20, 444 36 bytes a frame
      append(bytes, header + "\n");
      const int frames = static_cast<int>(rng() % 4);
      for (int k = 0; k < frames; ++k) {
        append(bytes, rng() % 8 == 0 ? "FRAME Ixx\n" : "FRAME\n");
        const std::size_t len = rng() % 5 == 0 ? rng() % 64 : std::size_t{12} + 8 * (rng() % 4);
        for (std::size_t i = 0; i < len; ++i) bytes.push_back(static_cast<std::uint8_t>(rng()));
      }
      if (rng() % 4 == 0 && !bytes.empty()) bytes[rng() % bytes.size()] = static_cast<std::uint8_t>(rng());
    }
    int frames = 0;
    if (survives(path, bytes, &frames)) {
      ++clean;
    } else {
      ++errors;
    }
    if (frames > 0) ++with_frames;
  }
  // The generator must exercise both outcomes, or this test proves little.
  EXPECT_GT(clean, 100);
  EXPECT_GT(errors, 100);
  EXPECT_GT(with_frames, 100);
}

TEST(Y4mProperty, EveryPrefixOfAValidFileGivesTheWholeFramesThenAnError) {
  TempDir dir;
  const std::string path = dir.file("prefix.y4m");
  const Size size{5, 3};
  const std::string header = "W5 H3 F30:1 Ip A1:1 C420jpeg XYSCSS=420JPEG";
  const Bytes full = make_y4m(header, size, 3, 12, "FRAME Ip");
  const std::size_t header_bytes = std::string("YUV4MPEG2 " + header + "\n").size();
  const std::size_t frame_bytes = std::string("FRAME Ip\n").size() + 15 + 12;
  ASSERT_EQ(full.size(), header_bytes + 3 * frame_bytes);
  for (std::size_t n = 0; n <= full.size(); ++n) {
    int frames = 0;
    const bool clean = survives(path, Bytes(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n)), &frames);
    const bool at_boundary = n >= header_bytes && (n - header_bytes) % frame_bytes == 0;
    EXPECT_EQ(clean, at_boundary) << "prefix of " << n << " bytes";
    const int whole = n < header_bytes ? 0 : static_cast<int>((n - header_bytes) / frame_bytes);
    EXPECT_EQ(frames, whole) << "prefix of " << n << " bytes";
  }
}

}  // namespace
}  // namespace lgmd::io
