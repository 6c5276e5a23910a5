// The half the QEMU and host boards share: frames from a Y4M clip into a 99x72 luma buffer, records
// out as the CSV of `lgmd detect`. Each board supplies only where the bytes come from and go to.
#pragma once

#include <cstddef>
#include <cstdint>

#include "lgmd/core/error.hpp"
#include "lgmd/core/frame_view.hpp"
#include "lgmd/core/record.hpp"
#include "record_output.hpp"
#include "y4m_stream.hpp"

namespace lgmd::fw {

class ClipBoard {
 public:
  ClipBoard(ReadFn read, WriteFn write) : stream_(read, nullptr), csv_(write) {}

  /// Reads the clip's header and writes the CSV header; an Error for a bad header or a frame over 99x72.
  Expected<Size> open() {
    Expected<Size> size = stream_.open();
    if (!size) {
      return size;
    }
    if (static_cast<std::size_t>(size->width) * static_cast<std::size_t>(size->height) > sizeof luma_) {
      return Error{"frame size", "is too large for the firmware's 99x72 buffers"};
    }
    size_ = *size;
    csv_.header();
    return size;
  }

  /// Reads the next frame into the buffer and points `frame` at it; false at the end of the clip.
  Expected<bool> next_frame(FrameView& frame) {
    Expected<bool> got = stream_.next(luma_, sizeof luma_);
    if (got && *got) {
      frame = FrameView::gray(luma_, size_);
    }
    return got;
  }

  /// Appends `record` as one CSV line.
  void publish(const Record& record) { csv_.record(record); }

  /// Writes out the buffered CSV; false if the output failed at any point.
  bool flush() { return csv_.flush(); }

 private:
  Y4mStream stream_;
  CsvOutput csv_;
  std::uint8_t luma_[99 * 72];  // zeroed as a static, like every board buffer
  Size size_{};
};

}  // namespace lgmd::fw
