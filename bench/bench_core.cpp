// Time per frame of the core's float path at the paper's and common camera resolutions.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "lgmd/core/detector.hpp"
#include "lgmd/core/reference_detector.hpp"

namespace {

void BM_DetectorStep(benchmark::State& state) {
  const lgmd::Size size{static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
  std::vector<float> workspace(lgmd::Detector::workspace_floats(size));
  lgmd::Detector detector = *lgmd::Detector::create(size, lgmd::Params{}, workspace);
  // Two noisy frames alternate so every layer has work to do.
  std::mt19937 rng(1);
  std::vector<std::vector<std::uint8_t>> frames(
      2, std::vector<std::uint8_t>(static_cast<std::size_t>(size.width * size.height)));
  for (auto& f : frames) {
    for (auto& px : f) {
      px = static_cast<std::uint8_t>(rng());
    }
  }
  std::size_t k = 0;
  for (auto _ : state) {
    auto record = detector.step(lgmd::FrameView::gray(frames[k++ & 1U].data(), size));
    benchmark::DoNotOptimize(record);
  }
  const double cells = static_cast<double>(size.width) * size.height;
  state.SetItemsProcessed(state.iterations());
  state.counters["cells"] = cells;
  // Work model of the fast path (docs/performance.md): 62 float adds/muls per cell (P_{f-1} and E 1 each, I 45,
  // S 3, Ce 9, S*Ce 1, G and K 2) and 12 bytes of memory traffic per cell (read L_f, L_{f-1}, L_{f-2}; write
  // L_f's copy; write S*Ce and read it back in pass 2).
  state.counters["GFLOP/s"] =
      benchmark::Counter(62.0 * cells * static_cast<double>(state.iterations()) / 1e9, benchmark::Counter::kIsRate);
  state.counters["GB/s"] =
      benchmark::Counter(12.0 * cells * static_cast<double>(state.iterations()) / 1e9, benchmark::Counter::kIsRate);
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
  const lgmd::Size size{static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
  std::vector<float> workspace(lgmd::ReferenceDetector::workspace_floats(size));
  lgmd::ReferenceDetector detector = *lgmd::ReferenceDetector::create(size, lgmd::Params{}, workspace);
  std::mt19937 rng(1);
  std::vector<std::vector<std::uint8_t>> frames(
      2, std::vector<std::uint8_t>(static_cast<std::size_t>(size.width * size.height)));
  for (auto& f : frames) {
    for (auto& px : f) {
      px = static_cast<std::uint8_t>(rng());
    }
  }
  std::size_t k = 0;
  for (auto _ : state) {
    auto record = detector.step(lgmd::FrameView::gray(frames[k++ & 1U].data(), size));
    benchmark::DoNotOptimize(record);
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_ReferenceStep)->Args({99, 72})->Args({640, 480})->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
