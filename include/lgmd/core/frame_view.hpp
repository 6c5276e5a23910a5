// A non-owning view of an 8-bit luminance frame with arbitrary row pitch and pixel stride.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lgmd {

/// Width and height of a frame in pixels.
struct Size {
  int width = 0;
  int height = 0;
  friend bool operator==(const Size&, const Size&) = default;
};

/// Luminance pixels L(x, y) = data[y * row_pitch + x * pixel_stride], each in [0, 255].
/// A packed gray image has pixel_stride 1 and row_pitch == width. The Y bytes of a YUYV
/// (YUV 4:2:2) row are pixel_stride 2 from the first byte, row_pitch 2 * width: no copy needed.
struct FrameView {
  const std::uint8_t* data = nullptr;
  Size size{};
  std::ptrdiff_t row_pitch = 0;     ///< bytes from one row to the next
  std::ptrdiff_t pixel_stride = 1;  ///< bytes from one pixel to the next in a row

  [[nodiscard]] std::uint8_t at(int x, int y) const {
    return data[static_cast<std::ptrdiff_t>(y) * row_pitch + static_cast<std::ptrdiff_t>(x) * pixel_stride];
  }

  /// A packed gray view (pixel_stride 1, row_pitch width).
  static FrameView gray(const std::uint8_t* pixels, Size size) { return FrameView{pixels, size, size.width, 1}; }
  /// The Y channel of packed YUYV (Y0 U Y1 V ...) with `row_bytes` per row (2 * width if unpadded).
  static FrameView yuyv_luma(const std::uint8_t* yuyv, Size size, std::ptrdiff_t row_bytes) {
    return FrameView{yuyv, size, row_bytes, 2};
  }
};

/// A read-only view of one float layer map (row-major, packed, width * height values).
struct MapView {
  const float* data = nullptr;
  Size size{};
  [[nodiscard]] float at(int x, int y) const { return data[static_cast<std::ptrdiff_t>(y) * size.width + x]; }
  [[nodiscard]] std::size_t cells() const {
    return static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
  }
};

}  // namespace lgmd
