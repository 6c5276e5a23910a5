// Area-averaging resize (cv::resize with cv::INTER_AREA, in the OpenCV plugin), and the source wrapper behind
// OpenOptions::resize.
#include "opencv_backend.hpp"
#include "sources.hpp"

namespace lgmd::io {

void resize_area(const FrameView& in, Size size, GrayImage& out) {
  if (size.width < 1 || size.height < 1 || in.size.width < 1 || in.size.height < 1) {
    throw InputError("cannot resize " + detail::size_text(in.size) + " to " + detail::size_text(size));
  }
  thread_local std::vector<std::uint8_t> packed;  // only for strided views (e.g. YUYV luma); reused
  const std::uint8_t* data = in.data;
  std::ptrdiff_t pitch = in.row_pitch;
  if (in.pixel_stride != 1) {
    packed.resize(static_cast<std::size_t>(in.size.width) * static_cast<std::size_t>(in.size.height));
    std::uint8_t* p = packed.data();
    for (int y = 0; y < in.size.height; ++y) {
      for (int x = 0; x < in.size.width; ++x) *p++ = in.at(x, y);
    }
    data = packed.data();
    pitch = in.size.width;
  }
  const detail::OpenCvBackend& opencv = detail::opencv_backend("", "resize backend");
  out.resize(size);
  opencv.resize_area(data, pitch, in.size, out.pixels.data(), size);
}

namespace detail {
namespace {

class ResizeSource final : public FrameSource {
 public:
  ResizeSource(std::unique_ptr<FrameSource> inner, Size size) : inner_(std::move(inner)), info_(inner_->info()) {
    info_.size = size;
    (void)opencv_backend(info_.name, "resize backend");  // a missing plugin fails at open, naming the input
  }
  [[nodiscard]] const SourceInfo& info() const override { return info_; }
  [[nodiscard]] std::int64_t next_frame() const override { return inner_->next_frame(); }
  bool read(GrayImage& out) override {
    if (!inner_->read(frame_)) return false;
    resize_area(frame_.view(), info_.size, out);
    return true;
  }

 private:
  std::unique_ptr<FrameSource> inner_;
  SourceInfo info_;
  GrayImage frame_;
};

}  // namespace

std::unique_ptr<FrameSource> wrap_resize(std::unique_ptr<FrameSource> inner, Size size) {
  return std::make_unique<ResizeSource>(std::move(inner), size);
}

}  // namespace detail
}  // namespace lgmd::io
