// Internal: OpenCV images to our packed gray frames (BT.601 luma), shared by the imgcodecs and videoio readers.
#pragma once

#include <opencv2/core.hpp>

#include "lgmd/io/frame_source.hpp"

namespace lgmd::io::detail {

/// Converts an 8-bit gray, BGR or BGRA image into `out` (resized to the image's size, so a stream of one size
/// reuses its buffer). Colour uses cv::COLOR_BGR2GRAY, i.e. Y = 0.299 R + 0.587 G + 0.114 B (BT.601) in
/// OpenCV's 14-bit fixed point. Returns false, leaving `out` unchanged, for any other pixel type.
bool to_gray(const cv::Mat& image, GrayImage& out);

/// Silences OpenCV's and FFmpeg's own log lines (we report errors ourselves, in one line), unless the user set
/// OPENCV_LOG_LEVEL / OPENCV_FFMPEG_LOGLEVEL / OPENCV_FFMPEG_DEBUG. Must run before the first video is opened.
void quiet_opencv_log();

}  // namespace lgmd::io::detail
