// PNG decoding (cv::imdecode) and area-averaging resize (cv::resize INTER_AREA), in the OpenCV plugin.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "plugin.hpp"

namespace lgmd::io::detail {
namespace {

class OpenCvImageDecoder final : public ImageDecoder {
 public:
  bool decode(const std::uint8_t* bytes, std::size_t size) override {
    try {
      // IMREAD_ANYCOLOR: 8-bit gray stays gray; colour (alpha dropped) comes as BGR, which to_gray converts.
      // A fresh Mat each time: imdecode into a placeholder leaves the old image there when decoding fails.
      // cv::Mat has no const view; the bytes are only read.
      decoded_ = cv::imdecode(cv::Mat(1, static_cast<int>(size), CV_8UC1, const_cast<std::uint8_t*>(bytes)),  // NOLINT
                              cv::IMREAD_ANYCOLOR);
    } catch (const cv::Exception&) {
      decoded_.release();
    }
    return !decoded_.empty();
  }
  [[nodiscard]] Size size() const override { return Size{decoded_.cols, decoded_.rows}; }
  bool to_gray(GrayImage& out) const override { return detail::to_gray(decoded_, out); }

 private:
  cv::Mat decoded_;
};

}  // namespace

std::unique_ptr<ImageDecoder> plugin::make_image_decoder() {
  return std::make_unique<OpenCvImageDecoder>();
}

void plugin::resize_area(const std::uint8_t* in, std::ptrdiff_t in_pitch, Size in_size, std::uint8_t* out,
                         Size out_size) {
  // cv::Mat has no const view; the source is only read.
  const cv::Mat src(in_size.height, in_size.width, CV_8UC1, const_cast<std::uint8_t*>(in),  // NOLINT
                    static_cast<std::size_t>(in_pitch));
  cv::Mat dst(out_size.height, out_size.width, CV_8UC1, out);
  cv::resize(src, dst, dst.size(), 0.0, 0.0, cv::INTER_AREA);
}

}  // namespace lgmd::io::detail
