// YUV4MPEG2 (Y4M) reading and writing of our own; luminance is the Y plane.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "lgmd/io/frame_source.hpp"

namespace lgmd::io {

/// Chroma layouts of the Y4M 'C' tag that we read ("mono" is what we write).
enum class Y4mChroma : std::uint8_t { mono, c420, c422, c444 };

/// Parsed stream header of a Y4M file.
struct Y4mHeader {
  Size size{};
  int fps_num = 0;  ///< F<num>:<den>; 0:0 when the header has no F tag or says "F0:0" (unknown)
  int fps_den = 0;
  Y4mChroma chroma = Y4mChroma::c420;  ///< the format's default when there is no C tag (420jpeg)
  /// Bytes of one frame's payload after its "FRAME" line (Y plane plus chroma planes).
  [[nodiscard]] std::size_t frame_bytes() const;
};

/// Opens a Y4M file ("-" for stdin); throws InputError on a bad header. Accepts W and H of 1..8192,
/// frames up to 256 MB, F<num>:<den> with both positive (or 0:0), C mono/420jpeg/420paldv/420mpeg2/420/
/// 422/444 (default 420jpeg); ignores I, A, X and unknown tags, and parameters after "FRAME".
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
  /// Flushes and closes; throws InputError if that fails. Called by the destructor otherwise
  /// (which swallows the error: call close() to see it).
  void close();

 private:
  [[noreturn]] void fail();

  std::string path_;
  Size size_;
  std::FILE* file_ = nullptr;
  bool owns_ = false;
  std::int64_t frames_ = 0;
  std::vector<std::uint8_t> row_;  ///< gathers one row of a strided view
};

}  // namespace lgmd::io
