// Time per frame of the core's float path at the paper's and common camera resolutions.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "lgmd/core/detector.hpp"
#include "lgmd/core/reference_detector.hpp"

namespace {

// Two noisy frames that alternate, so every layer has work to do.
std::vector<std::vector<std::uint8_t>> noise_frames(lgmd::Size size) {
  std::mt19937 rng(1);
  std::vector<std::vector<std::uint8_t>> frames(
      2, std::vector<std::uint8_t>(static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height)));
  for (auto& f : frames) {
    for (auto& px : f) {
      px = static_cast<std::uint8_t>(rng());
    }
  }
  return frames;
}

template <typename Detector>
void step_frames(benchmark::State& state) {
  const lgmd::Size size{static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
  std::vector<float> workspace(Detector::workspace_floats(size));
  Detector detector = *Detector::create(size, lgmd::Params{}, workspace);
  const auto frames = noise_frames(size);
  std::size_t k = 0;
  for (auto _ : state) {
    auto record = detector.step(lgmd::FrameView::gray(frames[k++ & 1U].data(), size));
    benchmark::DoNotOptimize(record);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DetectorStep(benchmark::State& state) {
  step_frames<lgmd::Detector>(state);
  const double cells = static_cast<double>(state.range(0)) * static_cast<double>(state.range(1));
  const auto iterations = static_cast<double>(state.iterations());
  state.counters["cells"] = cells;
  // Work model of the fast path (docs/performance.md), per cell: 19 float operations (I: 3 conversions,
  // 3 products, 2 adds; E: 1 conversion; S: 3 and a mask; Ce: 2 adds and 1 product; S * Ce 1; G and K 2) and
  // 15 16-bit integer operations (P, pair sums, class sums), the latter at twice the float lanes; and 12 bytes
  // of memory traffic (read L_f, L_{f-1}, L_{f-2}; write L_f's copy; write S * Ce and read it back in pass 2).
  state.counters["Gop/s"] =
      benchmark::Counter((19.0 + 15.0 / 2.0) * cells * iterations / 1e9, benchmark::Counter::kIsRate);
  state.counters["GB/s"] = benchmark::Counter(12.0 * cells * iterations / 1e9, benchmark::Counter::kIsRate);
}

BENCHMARK(BM_DetectorStep)
    ->Args({99, 72})
    ->Args({160, 120})
    ->Args({320, 240})
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Args({1920, 1080})
    ->Unit(benchmark::kMicrosecond)
    ->MeasureProcessCPUTime();

// The plain reference (ReferenceDetector), for the speed-up of the fast path.
void BM_ReferenceStep(benchmark::State& state) {
  step_frames<lgmd::ReferenceDetector>(state);
}

BENCHMARK(BM_ReferenceStep)->Args({99, 72})->Args({640, 480})->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
