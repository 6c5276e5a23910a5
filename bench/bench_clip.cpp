// The core alone on a real clip: all frames are read into memory first (through the same lgmd_io reader as
// `lgmd detect`), then a fresh Detector steps through them REPEAT times. Set against the whole-process time of
// `lgmd detect` on the same clip (script/bench), the difference is the CLI's own per-frame cost: reading and
// mapping the file, handing frames over, formatting records. The frames in memory outlive the run, so the core
// reads them in place (FrameLifetime::until_next_step), as `lgmd detect` does with a memory-mapped Y4M file;
// --copy makes it copy each frame instead, as for frames from a decoder or a camera. --resize WxH area-averages
// the frames first (as `lgmd detect --resize`), to time the core on real video at the paper's 99x72.
// Usage: bench_clip INPUT [--repeat N] [--copy] [--resize WxH]   prints the fastest and the median CPU time per
// frame, in microseconds.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <memory>
#include <vector>

#include "lgmd/core/detector.hpp"
#include "lgmd/io/frame_source.hpp"

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

int usage() {
  std::fprintf(stderr, "usage: bench_clip INPUT [--repeat N] [--copy] [--resize WxH]   (N from 1 to 1000)\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  const char* input = nullptr;
  int repeat = 5;
  lgmd::FrameLifetime lifetime = lgmd::FrameLifetime::until_next_step;
  const char* resize = nullptr;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--resize") == 0 && a + 1 < argc) {
      resize = argv[++a];
    } else if (std::strcmp(argv[a], "--copy") == 0) {
      lifetime = lgmd::FrameLifetime::until_return;
    } else if (std::strcmp(argv[a], "--repeat") == 0 && a + 1 < argc) {
      char* end = nullptr;
      const long n = std::strtol(argv[++a], &end, 10);
      if (*end != '\0' || n < 1 || n > 1000) return usage();
      repeat = static_cast<int>(n);
    } else if (input == nullptr) {
      input = argv[a];
    } else {
      return usage();
    }
  }
  if (input == nullptr) return usage();
  try {
    lgmd::io::OpenOptions options;
    if (resize != nullptr) {
      options.resize = lgmd::io::parse_size(resize);
    }
    std::unique_ptr<lgmd::io::FrameSource> source = lgmd::io::open_source(input, options);
    const lgmd::Size size = source->info().size;
    const std::size_t bytes = static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
    std::vector<std::uint8_t> frames;
    lgmd::FrameView view;  // packed rows: every source gives width-byte rows
    std::size_t count = 0;
    while (source->read_view(view)) {
      frames.insert(frames.end(), view.data, view.data + bytes);
      ++count;
    }
    if (count == 0) {
      std::fprintf(stderr, "bench_clip: %s: no frames\n", input);
      return 1;
    }
    std::vector<float> workspace(lgmd::Detector::workspace_floats(size));
    std::vector<double> per_frame;
    double checksum = 0.0;
    for (int r = 0; r < repeat; ++r) {
      lgmd::Detector detector = *lgmd::Detector::create(size, lgmd::Params{}, workspace);
      const double start = cpu_seconds();
      for (std::size_t f = 0; f < count; ++f) {
        checksum += detector.step(lgmd::FrameView::gray(frames.data() + f * bytes, size), lifetime)->K;
      }
      per_frame.push_back((cpu_seconds() - start) / static_cast<double>(count));
    }
    std::sort(per_frame.begin(), per_frame.end());
    std::printf(
        "core alone, %zu frames of %dx%d in memory (%s), %d runs: %.2f us per frame fastest, %.2f median "
        "(checksum %.6g)\n",
        count, size.width, size.height, lifetime == lgmd::FrameLifetime::until_return ? "copied" : "read in place",
        repeat, 1e6 * per_frame.front(), 1e6 * per_frame[per_frame.size() / 2], checksum / repeat);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_clip: %s\n", e.what());
    return 1;
  }
}
