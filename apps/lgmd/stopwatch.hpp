// Wall-clock seconds since construction, for the summaries commands print.
#pragma once

#include <chrono>

namespace lgmd::cli {

class Stopwatch {
 public:
  [[nodiscard]] double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace lgmd::cli
