// The opt-in models' fast kernels (core/src/models/model_avx512.cpp, model_passes.cpp) on random inputs, against
// the plain loops they stand for, bit for bit: the AVX-512 O3-O5 rows of onoff against the scalar taps in kernel
// order, and whole detectors with random parameters (each of dlgmd's ring masks, onoff's taps) against their
// reference paths. Built once more for each instruction set alone (tests/core/CMakeLists.txt), so the AVX2 and
// baseline versions of the row loops are checked on any machine that runs them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "lgmd/core/models/dlgmd_detector.hpp"
#include "lgmd/core/models/onoff_detector.hpp"
#include "models/model_avx512.hpp"
#include "requires_arch.hpp"
#include "test_frames.hpp"

namespace lgmd {
namespace {

// (The AVX-512 kernels exist in the dispatching core only, not in the builds for one instruction set.)
#if defined(LGMD_AVX512_KERNELS) && !defined(LGMD_TEST_ARCH)
// onoff_row's operations (model_passes.cpp) for one cell: I from +0 over the now taps on X_f then the before taps
// on X_{f-1}, in kernel order, then S.
struct OnOffCell {
  float s;
  float inh;
};
OnOffCell onoff_cell(const float* on, const float* on_prev, const float* off, const float* off_prev,
                     std::ptrdiff_t stride, const float* now, const float* before, float w_on, float w_off,
                     float w_onoff) {
  const auto taps = [&](float sum, const float* w, const float* x) {
    int k = 0;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx, ++k) sum += w[k] * x[dy * stride + dx];
    }
    return sum;
  };
  const float i_on = taps(taps(0.0f, now, on), before, on_prev);
  const float i_off = taps(taps(0.0f, now, off), before, off_prev);
  const float son = std::max(0.0f, on[0] - w_on * i_on);
  const float soff = std::max(0.0f, off[0] - w_off * i_off);
  return {son + soff + w_onoff * son * soff, i_on + i_off};
}

TEST(ModelKernels, OnOffRowsGiveTheScalarLoopsBits) {
  if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512bw") ||
      !__builtin_cpu_supports("avx512dq") || !__builtin_cpu_supports("avx512vl")) {
    GTEST_SKIP() << "this CPU has no AVX-512";
  }
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(0.0f, 255.0f);
  std::uniform_real_distribution<float> weight(0.0f, 1.0f);
  for (const std::ptrdiff_t count : {16, 48, 112}) {
    const std::ptrdiff_t stride = count + 5;
    for (int rows = 1; rows <= 4; ++rows) {
      // Planes of rows + 2 rows with a cell before and after each: random everywhere (zeros included), as the
      // kernel reads them.
      const std::size_t cells = static_cast<std::size_t>((rows + 2) * stride + 2);
      std::vector<float> planes[4];
      for (auto& plane : planes) {
        plane.resize(cells);
        for (float& v : plane) v = rng() % 4 == 0 ? 0.0f : value(rng);
      }
      float now[9];
      float before[9];
      for (int k = 0; k < 9; ++k) {
        now[k] = weight(rng);
        before[k] = weight(rng);
      }
      const float w_on = weight(rng);
      const float w_off = weight(rng);
      const float w_onoff = weight(rng);
      std::vector<float> s(cells, -1.0f);
      std::vector<float> inh(cells, -1.0f);
      const std::ptrdiff_t first = stride + 1;  // row 0's first cell
      detail::avx512::onoff_rows(planes[0].data() + first, planes[1].data() + first, planes[2].data() + first,
                                 planes[3].data() + first, stride, count, rows, now, before, w_on, w_off, w_onoff,
                                 s.data() + first, inh.data() + first);
      for (int y = 0; y < rows; ++y) {
        for (std::ptrdiff_t x = 0; x < count; ++x) {
          const std::ptrdiff_t at = first + y * stride + x;
          const OnOffCell want = onoff_cell(planes[0].data() + at, planes[1].data() + at, planes[2].data() + at,
                                            planes[3].data() + at, stride, now, before, w_on, w_off, w_onoff);
          ASSERT_EQ(std::memcmp(&s[static_cast<std::size_t>(at)], &want.s, sizeof(float)), 0)
              << "count " << count << " rows " << rows << " at " << x << "," << y;
          ASSERT_EQ(std::memcmp(&inh[static_cast<std::size_t>(at)], &want.inh, sizeof(float)), 0)
              << "count " << count << " rows " << rows << " at " << x << "," << y;
        }
      }
    }
  }
}

TEST(ModelKernels, PhotoreceptorRowGivesTheScalarLoopsBits) {
  if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512bw") ||
      !__builtin_cpu_supports("avx512dq") || !__builtin_cpu_supports("avx512vl")) {
    GTEST_SKIP() << "this CPU has no AVX-512";
  }
  std::mt19937 rng(5);
  for (const std::ptrdiff_t width : {5, 15, 16, 17, 99, 640}) {
    for (const bool first : {false, true}) {
      std::vector<std::uint8_t> in(static_cast<std::size_t>(width) + 64);
      std::vector<float> prev(static_cast<std::size_t>(width) + 64);
      for (auto& v : in) v = static_cast<std::uint8_t>(rng());
      for (auto& v : prev) v = static_cast<float>(rng() % 256);
      // Sentinels after the row: the kernel must not write there.
      std::vector<float> luma(static_cast<std::size_t>(width) + 64, -7.0f);
      std::vector<float> p(static_cast<std::size_t>(width) + 64, -7.0f);
      const std::uint32_t sum =
          detail::avx512::photoreceptor_row(in.data(), luma.data(), prev.data(), p.data(), width, first);
      std::uint32_t want = 0;
      for (std::ptrdiff_t x = 0; x < width; ++x) {
        const auto i = static_cast<std::size_t>(x);
        const auto l = static_cast<float>(in[i]);
        const float d = first ? 0.0f : l - prev[i];
        want += first ? 0U : static_cast<std::uint32_t>(static_cast<std::int32_t>(std::fabs(d)));
        ASSERT_EQ(std::memcmp(&luma[i], &l, sizeof l), 0) << width << " at " << x;
        ASSERT_EQ(std::memcmp(&p[i], &d, sizeof d), 0) << width << " at " << x;
      }
      for (std::size_t i = static_cast<std::size_t>(width); i < luma.size(); ++i) {
        ASSERT_EQ(luma[i], -7.0f);
        ASSERT_EQ(p[i], -7.0f);
      }
      EXPECT_EQ(sum, want) << width;
    }
  }
}

TEST(ModelKernels, HornRowGivesTheScalarLoopsBits) {
  if (!__builtin_cpu_supports("avx512f") || !__builtin_cpu_supports("avx512vl") ||
      !__builtin_cpu_supports("avx512dq")) {
    GTEST_SKIP() << "this CPU has no AVX-512";
  }
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> gradient(-128.0f, 128.0f);
  std::uniform_real_distribution<double> start(-1e4, 1e4);
  // Runs that start anywhere and end anywhere, full blocks of 16 and tails of every length.
  for (const auto& [x0, x1] :
       std::vector<std::pair<int, int>>{{0, 49}, {50, 99}, {0, 16}, {3, 11}, {7, 40}, {0, 320}}) {
    const auto n = static_cast<std::size_t>(x1) + 16;
    std::vector<float> ex(n), ey(n), et(n);
    for (std::size_t i = 0; i < n; ++i) {
      ex[i] = gradient(rng);
      ey[i] = gradient(rng);
      et[i] = gradient(rng);
    }
    const double cx = 49.0;
    const double dy = -13.5;
    double ge[16], gg[16], want_ge[16], want_gg[16];
    for (int j = 0; j < 16; ++j) {
      want_ge[j] = ge[j] = start(rng);
      want_gg[j] = gg[j] = start(rng);
    }
    std::vector<float> radial(n, -7.0f), want_radial(n, -7.0f);
    detail::avx512::horn_row(ex.data(), ey.data(), et.data(), radial.data(), x0, x1, cx, dy, ge, gg);
    // horn_run's order (model_passes.cpp): lane j takes cells x0 + j, x0 + j + 16, ..., the tail lanes 0, 1, ...
    for (int x = x0; x < x1; ++x) {
      const int j = (x - x0) % 16;
      const auto k = static_cast<std::size_t>(x);
      const double g = (x - cx) * static_cast<double>(ex[k]) + dy * static_cast<double>(ey[k]);
      want_radial[k] = static_cast<float>(g);
      want_ge[j] += g * static_cast<double>(et[k]);
      want_gg[j] += g * g;
    }
    ASSERT_EQ(std::memcmp(radial.data(), want_radial.data(), n * sizeof(float)), 0) << x0 << "-" << x1;
    ASSERT_EQ(std::memcmp(ge, want_ge, sizeof ge), 0) << x0 << "-" << x1;
    ASSERT_EQ(std::memcmp(gg, want_gg, sizeof gg), 0) << x0 << "-" << x1;
  }
}
#endif

// One model on both paths, on noise, with the given parameters: the same records and maps, bit for bit.
template <class D>
void expect_paths_agree(Size size, const Params& params, const std::string& where) {
  std::vector<float> fast_ws(D::workspace_floats(size));
  std::vector<float> ref_ws(D::workspace_floats(size));
  D fast = *D::create(size, params, fast_ws, ModelPath::fast);
  D ref = *D::create(size, params, ref_ws, ModelPath::reference);
  const auto frames = test::noise_frames(size, 5, 3U + static_cast<std::uint32_t>(size.width));
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const FrameView frame = FrameView::gray(frames[f].data(), size);
    const Record a = *fast.step(frame);
    const Record b = *ref.step(frame);
    ASSERT_EQ(a, b) << where << " frame " << f;
    for (int m = 0; m < kModelLayerCount; ++m) {
      const MapView x = fast.map(static_cast<ModelLayer>(m));
      const MapView y = ref.map(static_cast<ModelLayer>(m));
      ASSERT_EQ(std::memcmp(x.data, y.data, x.cells() * sizeof(float)), 0) << where << " frame " << f << " map " << m;
    }
  }
}

TEST(ModelKernels, DlgmdWithRandomKernelsGivesTheReferenceBits) {
  // Widths, distances and rings at random: each ring's rows are suffixes, segments or empty, and a ring may be
  // empty altogether (rho1 = rho2).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> sigma(0.3, 3.0);
  std::uniform_real_distribution<double> gain(0.0, 3.0);
  std::uniform_real_distribution<double> rho(0.0, 4.25);
  for (int trial = 0; trial < 24; ++trial) {
    Params p = default_params(Model::dlgmd);
    p.dlgmd_sigma_e = sigma(rng);
    p.dlgmd_sigma_i = sigma(rng);
    p.dlgmd_a = gain(rng);
    const double r1 = rho(rng);
    const double r2 = rho(rng);
    p.dlgmd_rho1 = std::min(r1, r2);
    p.dlgmd_rho2 = trial % 6 == 0 ? p.dlgmd_rho1 : std::max(r1, r2);
    const Size size = trial % 2 == 0 ? Size{33, 24} : Size{99, 72};
    expect_paths_agree<DlgmdDetector>(size, p, "trial " + std::to_string(trial));
    if (testing::Test::HasFatalFailure()) return;
  }
}

TEST(ModelKernels, OnOffWithRandomTapsGivesTheReferenceBits) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 12; ++trial) {
    Params p = default_params(Model::onoff);
    p.onoff_tau = 5.0 * unit(rng);
    p.onoff_dc = 0.99 * unit(rng);
    p.onoff_w_on = 2.0 * unit(rng);
    p.onoff_w_off = 2.0 * unit(rng);
    p.onoff_w_onoff = 3.0 * unit(rng);
    const Size size = trial % 2 == 0 ? Size{17, 11} : Size{99, 72};
    expect_paths_agree<OnOffDetector>(size, p, "trial " + std::to_string(trial));
    if (testing::Test::HasFatalFailure()) return;
  }
}

}  // namespace
}  // namespace lgmd
