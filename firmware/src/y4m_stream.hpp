// A small allocation-free reader of YUV4MPEG2 (Y4M) streams for the firmware: luma only.
#pragma once

#include <cstddef>
#include <cstdint>

#include "lgmd/core/error.hpp"
#include "lgmd/core/frame_view.hpp"

namespace lgmd::fw {

/// Reads up to `len` bytes into `buf`; returns the count, 0 at the end of the input.
using ReadFn = std::size_t (*)(void* context, std::uint8_t* buf, std::size_t len);

/// Parses a Y4M stream from `read`: mono, 4:2:0, 4:2:2 or 4:4:4 (chroma is skipped).
class Y4mStream {
 public:
  Y4mStream(ReadFn read, void* context) : read_(read), context_(context) {}

  /// Reads the stream header. Errors name the problem ("input: not a Y4M stream").
  Expected<Size> open();

  /// Reads the next frame's luma into `luma` (capacity bytes, at least width * height).
  /// Returns false at a clean end; an Error for a truncated or malformed frame.
  Expected<bool> next(std::uint8_t* luma, std::size_t capacity);

  /// Frames read so far.
  [[nodiscard]] std::uint32_t frames() const { return frames_; }

 private:
  int get();  // next byte or -1
  std::size_t read_bytes(std::uint8_t* out, std::size_t len);

  ReadFn read_;
  void* context_;
  std::uint8_t buf_[512] = {};
  std::size_t pos_ = 0;
  std::size_t len_ = 0;
  Size size_{};
  std::size_t chroma_bytes_ = 0;
  std::uint32_t frames_ = 0;
};

}  // namespace lgmd::fw
