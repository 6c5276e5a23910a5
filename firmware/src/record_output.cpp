#include "record_output.hpp"

#include <cstring>

#include "lgmd/core/integer_detector.hpp"

namespace lgmd::fw {

void CsvOutput::header() {
  static const char kHeader[] = "frame,K,kappa,ffi,spike,collision,ffi_alarm,command\n";
  put(kHeader, sizeof kHeader - 1);
}

void CsvOutput::record(const Record& r) {
  char line[96];
  put(line, format_integer_record_csv(r, line, sizeof line));
}

void CsvOutput::put(const char* text, std::size_t len) {
  if (len_ + len > sizeof buf_) {
    flush();
  }
  std::memcpy(buf_ + len_, text, len);
  len_ += len;
}

bool CsvOutput::flush() {
  if (len_ > 0) {
    ok_ = write_(buf_, len_) && ok_;
    len_ = 0;
  }
  return ok_;
}

}  // namespace lgmd::fw
