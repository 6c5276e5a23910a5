#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace lgmd::cli {

Progress::Progress(bool enabled, std::optional<std::int64_t> total)
    : active_(enabled && isatty(STDERR_FILENO) == 1),
      total_(total && *total > 0 ? total : std::nullopt),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  finish();
}

void Progress::update(std::int64_t done) {
  if (!active_) {
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(100)) {
    return;
  }
  last_draw_ = now;
  draw(done);
}

void Progress::draw(std::int64_t done) {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fps = seconds > 0 ? static_cast<double>(done) / seconds : 0.0;
  if (total_) {
    constexpr int kWidth = 30;
    const double fraction = std::clamp(static_cast<double>(done) / static_cast<double>(*total_), 0.0, 1.0);
    const int filled = static_cast<int>(fraction * kWidth);
    char bar[kWidth + 1];
    for (int k = 0; k < kWidth; ++k) {
      bar[k] = k < filled ? '#' : '.';
    }
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\r[%s] %3d%% %lld/%lld frames, %.0f fps ", bar, static_cast<int>(fraction * 100),
                 static_cast<long long>(done), static_cast<long long>(*total_), fps);
  } else {
    std::fprintf(stderr, "\r%lld frames, %.0f fps ", static_cast<long long>(done), fps);
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (active_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    active_ = false;
  }
}

}  // namespace lgmd::cli
