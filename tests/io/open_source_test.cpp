// open_source() dispatch: by option, name and content; and steady-state reading without heap allocation.
#include <gtest/gtest.h>

#include "io_test_util.hpp"
#include "lgmd/io/y4m.hpp"

namespace lgmd::io::test {
long allocations();  // allocation_counter.cpp: global operator new calls so far
}  // namespace lgmd::io::test

namespace lgmd::io {
namespace {

using test::Bytes;
using test::input_error_of;
using test::TempDir;

void write_mono_y4m(const std::string& path, Size size, int frames) {
  Y4mWriter writer(path, size);
  Bytes plane(static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height));
  for (int k = 0; k < frames; ++k) {
    for (std::size_t i = 0; i < plane.size(); ++i)
      plane[i] = static_cast<std::uint8_t>(i + static_cast<std::size_t>(k));
    writer.write(FrameView::gray(plane.data(), size));
  }
}

TEST(OpenSource, Y4mIsRecognisedByContentWhateverItsName) {
  TempDir dir;
  write_mono_y4m(dir.file("clip.video"), {4, 4}, 2);
  auto source = open_source(dir.file("clip.video"), {});
  EXPECT_EQ(source->info().size, (Size{4, 4}));
  EXPECT_EQ(test::read_all(*source).size(), 2U);
}

// A mapped Y4M file's views stay put after later reads, so the detector may read the last frame in place
// (FrameLifetime::until_next_step); sources that read into a buffer of their own say they do not.
TEST(OpenSource, OnlyMappedY4mViewsOutliveReads) {
  TempDir dir;
  write_mono_y4m(dir.file("clip.y4m"), {5, 3}, 3);
  auto mapped = open_source(dir.file("clip.y4m"), {});
  ASSERT_TRUE(mapped->views_outlive_reads());
  FrameView first;
  FrameView second;
  ASSERT_TRUE(mapped->read_view(first));
  ASSERT_TRUE(mapped->read_view(second));
  EXPECT_NE(first.data, second.data);
  for (int x = 0; x < 5; ++x) {
    EXPECT_EQ(first.at(x, 2), static_cast<std::uint8_t>(10 + x)) << "frame 0, still in place after frame 1's read";
  }
  test::write_file(dir.file("frame.pgm"), [] {
    Bytes pgm;
    test::append(pgm, "P5 2 2 255\n");
    pgm.insert(pgm.end(), {1, 2, 3, 4});
    return pgm;
  }());
  EXPECT_FALSE(open_source(dir.file("frame.pgm"), {})->views_outlive_reads());
  OpenOptions yuyv;
  yuyv.yuyv = true;
  yuyv.yuyv_size = Size{2, 2};
  test::write_file(dir.file("raw.yuyv"), Bytes(8, 7));
  EXPECT_FALSE(open_source(dir.file("raw.yuyv"), yuyv)->views_outlive_reads());
}

TEST(OpenSource, Y4mExtensionWithBadContentIsAY4mError) {
  TempDir dir;
  test::write_file(dir.file("bad.y4m"), {'n', 'o', 'p', 'e', '\n'});
  EXPECT_EQ(input_error_of([&] { open_source(dir.file("bad.y4m"), {}); }),
            dir.file("bad.y4m") + ": not a Y4M file (no YUV4MPEG2 header; starts with \"nope\")");
}

TEST(OpenSource, MissingAndEmptyNames) {
  TempDir dir;
  EXPECT_EQ(input_error_of([&] { open_source(dir.file("gone.y4m"), {}); }),
            dir.file("gone.y4m") + ": cannot open (No such file or directory)");
  EXPECT_EQ(input_error_of([&] { open_source("", {}); }), "empty input name");
}

TEST(OpenSource, ResizeToTheSameSizeIsANoOp) {
  TempDir dir;
  write_mono_y4m(dir.file("a.y4m"), {6, 4}, 1);
  OpenOptions options;
  options.resize = Size{6, 4};
  auto source = open_source(dir.file("a.y4m"), options);
  const auto frames = test::read_all(*source);
  ASSERT_EQ(frames.size(), 1U);
  EXPECT_EQ(frames[0][5], 5);
}

template <typename Open>
long allocations_in_steady_state(Open open) {
  auto source = open();
  GrayImage image;
  EXPECT_TRUE(source->read(image));  // the first frame sizes the buffers
  EXPECT_TRUE(source->read(image));
  const long before = test::allocations();
  int frames = 0;
  while (source->read(image)) ++frames;
  EXPECT_GT(frames, 10);
  return test::allocations() - before;
}

TEST(NoAllocation, Y4mAndYuyvReadingReuseTheirBuffers) {
  TempDir dir;
  write_mono_y4m(dir.file("m.y4m"), {99, 72}, 20);
  EXPECT_EQ(allocations_in_steady_state([&] { return open_source(dir.file("m.y4m"), {}); }), 0);

  Bytes c420;
  test::append(c420, "YUV4MPEG2 W99 H72 F30:1 C420jpeg\n");
  for (int k = 0; k < 20; ++k) {
    test::append(c420, "FRAME\n");
    c420.insert(c420.end(), 99 * 72 + 2 * 50 * 36, static_cast<std::uint8_t>(k));
  }
  test::write_file(dir.file("c.y4m"), c420);
  EXPECT_EQ(allocations_in_steady_state([&] { return open_source(dir.file("c.y4m"), {}); }), 0);

  test::write_file(dir.file("r.yuv"), Bytes(20 * 2 * 100 * 72, 9));
  OpenOptions options;
  options.yuyv = true;
  options.yuyv_size = Size{100, 72};
  EXPECT_EQ(allocations_in_steady_state([&] { return open_source(dir.file("r.yuv"), options); }), 0);

  // The counter itself works.
  const long probe = test::allocations();
  std::vector<int> v(10);
  EXPECT_GT(test::allocations(), probe);
}

}  // namespace
}  // namespace lgmd::io
