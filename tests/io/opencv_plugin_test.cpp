// The OpenCV plugin (liblgmd_opencv.so) loads from the build tree on first need and decodes PNG and video.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "io_test_util.hpp"
#include "opencv_backend.hpp"

namespace lgmd::io {
namespace {

using test::TempDir;

TEST(OpenCvPlugin, LoadsOnceAndHasTheVersionOfThisBuild) {
  const detail::OpenCvBackend& backend = detail::opencv_backend("", "test");
  EXPECT_EQ(backend.version, detail::kOpenCvBackendVersion);
  EXPECT_NE(backend.open_video, nullptr);
  EXPECT_NE(backend.make_image_decoder, nullptr);
  EXPECT_NE(backend.resize_area, nullptr);
  EXPECT_EQ(&detail::opencv_backend("x", "test"), &backend);  // kept loaded, one table
  const std::filesystem::path path = detail::opencv_backend_path();
  EXPECT_EQ(path.filename(), "liblgmd_opencv.so");
  EXPECT_TRUE(std::filesystem::is_regular_file(path)) << path;
}

TEST(OpenCvPlugin, DecodesAPngLikeOpenCvItself) {
  TempDir dir;
  const std::string path = dir.file("c.png");
  cv::Mat colour(5, 7, CV_8UC3);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      colour.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<std::uint8_t>(30 * x), static_cast<std::uint8_t>(40 * y),
                                             static_cast<std::uint8_t>(x * y * 5));
    }
  }
  ASSERT_TRUE(cv::imwrite(path, colour));
  cv::Mat expected;
  cv::cvtColor(colour, expected, cv::COLOR_BGR2GRAY);

  const auto decoder = detail::opencv_backend(path, "image decoder").make_image_decoder();
  const test::Bytes bytes = test::read_file(path);
  ASSERT_TRUE(decoder->decode(bytes.data(), bytes.size()));
  EXPECT_EQ(decoder->size(), (Size{7, 5}));
  GrayImage gray;
  ASSERT_TRUE(decoder->to_gray(gray));
  ASSERT_EQ(gray.size, (Size{7, 5}));
  EXPECT_EQ(gray.pixels, test::Bytes(expected.datastart, expected.dataend));

  const test::Bytes junk = {0x89, 'P', 'N', 'G', 1, 2, 3};
  EXPECT_FALSE(decoder->decode(junk.data(), junk.size()));
}

TEST(OpenCvPlugin, OpensAVideo) {
  TempDir dir;
  const std::string path = dir.file("v.avi");
  {
    cv::VideoWriter writer(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(16, 8),
                           true);
    ASSERT_TRUE(writer.isOpened()) << "OpenCV cannot write MJPG AVI here";
    for (int k = 0; k < 3; ++k) writer.write(cv::Mat(8, 16, CV_8UC3, cv::Scalar(k * 50, k * 50, k * 50)));
  }
  auto source = detail::opencv_backend(path, "video backend").open_video(path, false);
  EXPECT_EQ(source->info().size, (Size{16, 8}));
  EXPECT_EQ(test::read_all(*source).size(), 3U);
}

TEST(OpenCvPlugin, ResizesThroughTheTable) {
  const test::Bytes in = {0, 10, 20, 30};
  test::Bytes out(2, 0);
  detail::opencv_backend("", "resize backend").resize_area(in.data(), 4, {4, 1}, out.data(), {2, 1});
  EXPECT_EQ(out, (test::Bytes{5, 25}));
}

}  // namespace
}  // namespace lgmd::io
