// A one-line progress bar on stderr, drawn only when stderr is a terminal (Debian packages none for C++).
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

namespace lgmd::cli {

class Progress {
 public:
  /// `total` frames if known. Disabled unless `enabled` and stderr is a terminal.
  Progress(bool enabled, std::optional<std::int64_t> total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  /// Reports that `done` frames are finished; redraws at most 10 times a second.
  void update(std::int64_t done);
  /// Erases the bar.
  void finish();

 private:
  void draw(std::int64_t done);
  bool active_;
  std::optional<std::int64_t> total_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace lgmd::cli
