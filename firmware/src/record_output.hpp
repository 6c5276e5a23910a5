// CSV record output shared by the QEMU and host boards: the header and lines of `lgmd detect`.
#pragma once

#include <cstddef>

#include "lgmd/core/record.hpp"

namespace lgmd::fw {

/// Sends `len` bytes somewhere (semihosting or stdio); returns false on failure.
using WriteFn = bool (*)(const char* text, std::size_t len);

/// Buffers CSV text and hands it to `write` in blocks (each semihosting call is a trap).
class CsvOutput {
 public:
  explicit CsvOutput(WriteFn write) : write_(write) {}
  void header();
  void record(const Record& r);
  /// Writes out what is buffered; false if the sink failed at any point.
  bool flush();

 private:
  void put(const char* text, std::size_t len);
  WriteFn write_;
  char buf_[1024] = {};
  std::size_t len_ = 0;
  bool ok_ = true;
};

}  // namespace lgmd::fw
