// Video files (FFmpeg backend) and V4L2 cameras through OpenCV videoio (in the OpenCV plugin).
#include <cmath>
#include <opencv2/videoio.hpp>

#include "plugin.hpp"
#include "sources.hpp"

namespace lgmd::io::detail {
namespace {

class VideoSource final : public FrameSource {
 public:
  VideoSource(const std::string& path, bool device) {
    quiet_opencv_log();
    info_.name = path;
    try {
      // Name the backend: a device path goes to V4L2, a file to FFmpeg (no silent fallback to another reader).
      if (!capture_.open(path, device ? cv::CAP_V4L2 : cv::CAP_FFMPEG) || !capture_.isOpened()) {
        throw input_error(
            path, device ? "cannot open camera (V4L2)" : "cannot open as a video (OpenCV/FFmpeg cannot read it)");
      }
      const double fps = capture_.get(cv::CAP_PROP_FPS);
      if (std::isfinite(fps) && fps > 0.0 && fps < 10000.0) info_.fps = fps;
      const double frames = capture_.get(cv::CAP_PROP_FRAME_COUNT);
      if (!device && std::isfinite(frames) && frames >= 1.0 && frames < 1e12) {
        info_.frames = static_cast<std::int64_t>(frames);
      }
      // Decode the first frame now: it fixes the stream's size, and an undecodable file fails at open.
      if (!grab(pending_)) throw input_error(path, device ? "camera gave no frame" : "video has no frames");
    } catch (const cv::Exception& e) {
      throw input_error(path, std::string("OpenCV: ") + first_line(e.what()));
    }
    info_.size = pending_.size;
    have_pending_ = true;
  }

  [[nodiscard]] const SourceInfo& info() const override { return info_; }
  [[nodiscard]] std::int64_t next_frame() const override { return next_; }

  bool read(GrayImage& out) override {
    if (have_pending_) {
      std::swap(out, pending_);
      have_pending_ = false;
    } else {
      try {
        if (!grab(out)) return false;
      } catch (const cv::Exception& e) {
        throw frame_error(info_.name, next_, std::string("OpenCV: ") + first_line(e.what()));
      }
    }
    ++next_;
    return true;
  }

 private:
  static std::string first_line(const char* text) {
    std::string line(text);
    line = line.substr(0, line.find('\n'));
    return line.size() > 200 ? line.substr(0, 200) : line;
  }

  /// The next frame as gray; false at the end of the stream.
  bool grab(GrayImage& out) {
    if (!capture_.read(frame_)) return false;
    if (frame_.empty()) throw frame_error(info_.name, next_, "decoder returned an empty frame");
    const Size size{frame_.cols, frame_.rows};
    if (size.width > kMaxSide || size.height > kMaxSide) {
      throw frame_error(info_.name, next_, "frame of " + size_text(size) + " is larger than 8192x8192");
    }
    if (next_ > 0 && !(size == info_.size)) {
      throw frame_error(info_.name, next_,
                        "frame size changed from " + size_text(info_.size) + " to " + size_text(size));
    }
    if (!to_gray(frame_, out)) throw frame_error(info_.name, next_, "unsupported pixel format from the decoder");
    return true;
  }

  cv::VideoCapture capture_;
  SourceInfo info_;
  cv::Mat frame_;
  GrayImage pending_;
  bool have_pending_ = false;
  std::int64_t next_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> plugin::open_video(const std::string& path, bool v4l2_device) {
  quiet_opencv_log();  // before any cv::VideoCapture exists: the FFmpeg backend reads its log level once
  return std::make_unique<VideoSource>(path, v4l2_device);
}

}  // namespace lgmd::io::detail
