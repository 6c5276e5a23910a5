// OpenCV images to packed gray frames, and quieting OpenCV's logging (in the OpenCV plugin).
#include <cstdlib>
#include <cstring>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "plugin.hpp"

namespace lgmd::io::detail {

bool to_gray(const cv::Mat& image, GrayImage& out) {
  if (image.depth() != CV_8U || image.dims != 2) return false;
  const int channels = image.channels();
  if (channels != 1 && channels != 3 && channels != 4) return false;
  out.resize(Size{image.cols, image.rows});
  // A header over our own buffer: cvtColor/copyTo see a destination of the right size and type and write into it.
  cv::Mat dst(image.rows, image.cols, CV_8UC1, out.pixels.data());
  if (channels == 1) {
    image.copyTo(dst);
  } else {
    cv::cvtColor(image, dst, channels == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  }
  return true;
}

void quiet_opencv_log() {
  static const bool done = [] {
    if (std::getenv("OPENCV_LOG_LEVEL") == nullptr) {
      cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    }
    // OpenCV's FFmpeg backend reads this when it first opens a video: -8 is AV_LOG_QUIET.
    if (std::getenv("OPENCV_FFMPEG_DEBUG") == nullptr) ::setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 0);
    return true;
  }();
  (void)done;
}

}  // namespace lgmd::io::detail
