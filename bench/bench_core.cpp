// Time per frame of the core's float path at the paper's and common camera resolutions.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <vector>

#include "lgmd/core/detector.hpp"

namespace {

void BM_DetectorStep(benchmark::State& state) {
  const lgmd::Size size{static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
  std::vector<float> workspace(lgmd::Detector::workspace_floats(size));
  lgmd::Detector detector = *lgmd::Detector::create(size, lgmd::Params{}, workspace);
  // Two noisy frames alternate so every layer has work to do.
  std::mt19937 rng(1);
  std::vector<std::vector<std::uint8_t>> frames(2, std::vector<std::uint8_t>(
                                                       static_cast<std::size_t>(size.width * size.height)));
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
  state.counters["cells"] = static_cast<double>(size.width * size.height);
}

BENCHMARK(BM_DetectorStep)->Args({99, 72})->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
