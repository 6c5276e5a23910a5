// Time per frame of the core's float path at the paper's and common camera resolutions.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <type_traits>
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

// A looming scene: a dark disc growing over a textured background that drifts sideways, 60 frames (then again).
// Most cells change a little, few pass T_de: the typical case, where noise is the worst.
std::vector<std::vector<std::uint8_t>> looming_frames(lgmd::Size size) {
  std::mt19937 rng(2);
  std::vector<std::uint8_t> texture(static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height));
  for (auto& t : texture) {
    t = static_cast<std::uint8_t>(100 + rng() % 80);
  }
  std::vector<std::vector<std::uint8_t>> frames;
  for (int f = 0; f < 60; ++f) {
    std::vector<std::uint8_t> frame(texture.size());
    const double radius = 2.0 + 0.008 * f * f * std::min(size.width, size.height) / 60.0;
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) {
        const double dx = x - size.width / 2.0;
        const double dy = y - size.height / 2.0;
        const auto k = static_cast<std::size_t>(y * size.width + x);
        const auto t = static_cast<std::size_t>(y * size.width + (x + f) % size.width);
        frame[k] = dx * dx + dy * dy < radius * radius ? std::uint8_t{20} : texture[t];
      }
    }
    frames.push_back(std::move(frame));
  }
  return frames;
}

// This machine shares its cores with other virtual machines: repeat each benchmark and report the fastest
// repetition too (min), the least disturbed estimate of what one core does, beside mean and median.
double fastest(const std::vector<double>& v) {
  return *std::min_element(v.begin(), v.end());
}

// Microseconds of CPU time per frame, 8 repetitions, mean, median, spread and the fastest.
void timed_per_frame(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMicrosecond)->MeasureProcessCPUTime()->Repetitions(8)->ReportAggregatesOnly(true);
  b->ComputeStatistics("min", fastest);
}

// kKept: the frames (all in memory for the run) are read in place, FrameLifetime::until_next_step.
template <typename Detector, auto kFrames = &noise_frames, bool kKept = false>
void step_frames(benchmark::State& state, const lgmd::Params& params = lgmd::Params{}) {
  const lgmd::Size size{static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
  std::vector<float> workspace = [&] {
    if constexpr (std::is_same_v<Detector, lgmd::Detector>) {
      return std::vector<float>(Detector::workspace_floats(size, params));
    } else {
      return std::vector<float>(Detector::workspace_floats(size));
    }
  }();
  Detector detector = *Detector::create(size, params, workspace);
  const auto frames = kFrames(size);
  std::size_t k = 0;
  for (auto _ : state) {
    const lgmd::FrameView frame = lgmd::FrameView::gray(frames[k++ % frames.size()].data(), size);
    auto record = [&] {
      if constexpr (kKept) {
        return detector.step(frame, lgmd::FrameLifetime::until_next_step);
      } else {
        return detector.step(frame);
      }
    }();
    benchmark::DoNotOptimize(record);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DetectorStep(benchmark::State& state) {
  step_frames<lgmd::Detector>(state);
  const double cells = static_cast<double>(state.range(0)) * static_cast<double>(state.range(1));
  const auto iterations = static_cast<double>(state.iterations());
  state.counters["cells"] = cells;
  // Work model of the fast path (docs/performance.md), per cell: 2.3 vector ALU instructions (loads and stores
  // excluded) in its AVX-512 kernels (counted in the disassembly of their loops, core/src/avx512_kernels.cpp: I and
  // S 1.41, Ce and S * Ce 0.56, E 0.16, K about 0.2 on noise), all on the two 512-bit vector ports; and 15 bytes of
  // memory traffic (read L_f, L_{f-1} and the 16-bit P_{f-1}; write L_f's copy, the 16-bit E_f and S * Ce, and
  // read S * Ce back in pass 2).
  state.counters["Gvec/s"] = benchmark::Counter(2.3 * cells * iterations / 1e9, benchmark::Counter::kIsRate);
  state.counters["GB/s"] = benchmark::Counter(15.0 * cells * iterations / 1e9, benchmark::Counter::kIsRate);
}

BENCHMARK(BM_DetectorStep)
    ->Args({99, 72})
    ->Args({160, 120})
    ->Args({320, 240})
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Args({1920, 1080})
    ->Apply(timed_per_frame);

// The same frames read in place (no copy of L_f), as `lgmd detect` reads a memory-mapped Y4M file.
void BM_DetectorStepKept(benchmark::State& state) {
  step_frames<lgmd::Detector, &noise_frames, true>(state);
}

BENCHMARK(BM_DetectorStepKept)
    ->Args({99, 72})
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Args({1920, 1080})
    ->Apply(timed_per_frame);

// The same detector on the looming scene.
void BM_DetectorStepLooming(benchmark::State& state) {
  step_frames<lgmd::Detector, &looming_frames>(state);
}

BENCHMARK(BM_DetectorStepLooming)->Args({99, 72})->Args({640, 480})->Apply(timed_per_frame);

// The plain reference (ReferenceDetector), for the speed-up of the fast path.
void BM_ReferenceStep(benchmark::State& state) {
  step_frames<lgmd::ReferenceDetector>(state);
}

BENCHMARK(BM_ReferenceStep)->Args({99, 72})->Args({640, 480})->Apply(timed_per_frame);

// The opt-in models of docs/models/ with their defaults, through Detector, on the same noise frames.
void BM_ModelStep(benchmark::State& state, lgmd::Model model) {
  step_frames<lgmd::Detector>(state, lgmd::default_params(model));
}

BENCHMARK_CAPTURE(BM_ModelStep, onoff, lgmd::Model::onoff)->Args({99, 72})->Args({640, 480})->Apply(timed_per_frame);
BENCHMARK_CAPTURE(BM_ModelStep, adaptive, lgmd::Model::adaptive)->Args({99, 72})->Apply(timed_per_frame);
BENCHMARK_CAPTURE(BM_ModelStep, dlgmd, lgmd::Model::dlgmd)->Args({99, 72})->Args({640, 480})->Apply(timed_per_frame);
BENCHMARK_CAPTURE(BM_ModelStep, horn, lgmd::Model::horn)->Args({99, 72})->Args({640, 480})->Apply(timed_per_frame);
BENCHMARK_CAPTURE(BM_ModelStep, lplc2, lgmd::Model::lplc2)->Args({99, 72})->Args({640, 480})->Apply(timed_per_frame);

}  // namespace

int main(int argc, char** argv) {
  // Which build of the fast path the numbers are for (x86-64-v4: the AVX-512 kernels).
  benchmark::AddCustomContext("lgmd_fast_path", lgmd::Detector::instruction_set());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
