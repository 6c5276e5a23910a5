// YUV4MPEG2 (Y4M) reading and writing of our own; luminance is the Y plane.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "lgmd/io/frame_source.hpp"

namespace lgmd::io {

/// Chroma layouts of the Y4M 'C' tag that we read ("mono" is what we write).
enum class Y4mChroma : std::uint8_t { mono, c420, c422, c444 };

/// Parsed stream header of a Y4M file.
struct Y4mHeader {
  Size size{};
  int fps_num = 30;
  int fps_den = 1;
  Y4mChroma chroma = Y4mChroma::c420;
  /// Bytes of one frame's payload after its "FRAME" line (Y plane plus chroma planes).
  [[nodiscard]] std::size_t frame_bytes() const;
};

/// Opens a Y4M file ("-" for stdin); throws InputError on a bad header.
std::unique_ptr<FrameSource> open_y4m(const std::string& path);

/// Writes a mono (C mono) Y4M stream, frame by frame.
class Y4mWriter {
 public:
  /// Throws InputError when the file cannot be created. "-" writes to stdout.
  Y4mWriter(const std::string& path, Size size, int fps_num = 30, int fps_den = 1);
  ~Y4mWriter();
  Y4mWriter(const Y4mWriter&) = delete;
  Y4mWriter& operator=(const Y4mWriter&) = delete;
  /// Appends one frame; its size must be the stream's. Throws InputError on a write error.
  void write(const FrameView& frame);
  /// Flushes and closes; throws InputError if that fails. Called by the destructor otherwise.
  void close();

 private:
  std::string path_;
  Size size_;
  std::FILE* file_ = nullptr;
  bool owns_ = false;
};

}  // namespace lgmd::io
