// Raw packed YUYV (YUV 4:2:2, bytes Y0 U Y1 V) frames, as the OV7670 camera sends them; luminance is
// every other byte, taken through FrameView::yuyv_luma without converting colour.
#include <cmath>

#include "input_file.hpp"
#include "sources.hpp"

namespace lgmd::io::detail {
namespace {

class YuyvSource final : public FrameSource {
 public:
  YuyvSource(const std::string& path, Size size, double fps) : file_(path) {
    info_.name = file_.name();
    if (size.width < 1 || size.height < 1 || size.width > kMaxSide || size.height > kMaxSide) {
      throw input_error(info_.name, "bad YUYV frame size " + size_text(size) + " (each side must be 1..8192)");
    }
    if (size.width % 2 != 0) {
      throw input_error(info_.name, "YUYV frame width must be even (got " + size_text(size) + ")");
    }
    info_.size = size;
    info_.fps = std::isfinite(fps) && fps > 0.0 ? fps : 0.0;
    frame_bytes_ = 2 * static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
    if (const auto left = file_.remaining()) info_.frames = static_cast<std::int64_t>(*left / frame_bytes_);
  }

  [[nodiscard]] const SourceInfo& info() const override { return info_; }
  [[nodiscard]] std::int64_t next_frame() const override { return next_; }

  bool read(GrayImage& out) override {
    const std::size_t got = file_.read_into(raw_, 0, frame_bytes_);
    if (got == 0) return false;
    if (got < frame_bytes_) {
      throw frame_error(info_.name, next_,
                        "truncated frame (" + std::to_string(got) + " of " + std::to_string(frame_bytes_) + " bytes)");
    }
    const FrameView luma =
        FrameView::yuyv_luma(raw_.data(), info_.size, 2 * static_cast<std::ptrdiff_t>(info_.size.width));
    out.resize(info_.size);
    std::uint8_t* dst = out.pixels.data();
    for (int y = 0; y < info_.size.height; ++y) {
      for (int x = 0; x < info_.size.width; ++x) *dst++ = luma.at(x, y);
    }
    ++next_;
    return true;
  }

 private:
  InputFile file_;
  SourceInfo info_;
  std::size_t frame_bytes_ = 0;
  std::vector<std::uint8_t> raw_;
  std::int64_t next_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_yuyv(const std::string& path, Size size, double fps) {
  return std::make_unique<YuyvSource>(path, size, fps);
}

}  // namespace lgmd::io::detail
