// The fast Detector against the plain ReferenceDetector: on random and structured frame sequences at several
// sizes, every record must be identical (the fast path does the same float operations per cell in the same
// order, and sums K only where that is exact), and so must the layer maps. How close both are to docs/model.md
// evaluated in double precision is rounding_bound_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "lgmd/core/detector.hpp"
#include "lgmd/core/reference_detector.hpp"
#include "requires_arch.hpp"
#include "test_frames.hpp"

namespace lgmd {
namespace {

using Frames = std::vector<std::vector<std::uint8_t>>;

// Uniform noise: every layer busy, many cells past T_de.
Frames noise(Size size, int count, std::uint32_t seed) {
  return test::noise_frames(size, count, seed);
}

// A dark square growing on a bright background (a looming object), with mild noise.
Frames looming(Size size, int count, std::uint32_t seed) {
  std::mt19937 rng(seed);
  Frames frames;
  for (int f = 0; f < count; ++f) {
    std::vector<std::uint8_t> frame(static_cast<std::size_t>(size.width * size.height));
    const double half = 1.0 + 0.5 * f * std::min(size.width, size.height) / count;
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) {
        const bool inside = std::fabs(x - size.width / 2.0) < half && std::fabs(y - size.height / 2.0) < half;
        frame[static_cast<std::size_t>(y * size.width + x)] =
            static_cast<std::uint8_t>((inside ? 30 : 200) + static_cast<int>(rng() % 5));
      }
    }
    frames.push_back(std::move(frame));
  }
  return frames;
}

// Full-frame flashes (FFI alarms) and edges touching every border, then a still frame.
Frames flashes(Size size, int count) {
  Frames frames;
  for (int f = 0; f < count; ++f) {
    std::vector<std::uint8_t> frame(static_cast<std::size_t>(size.width * size.height));
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) {
        const int stripes = ((x + f) / 3 + y / 2) % 2 == 0 ? 255 : 0;
        frame[static_cast<std::size_t>(y * size.width + x)] =
            static_cast<std::uint8_t>(f % 4 == 3 ? 255 - stripes : stripes);
      }
    }
    frames.push_back(std::move(frame));
  }
  frames.push_back(frames.back());
  return frames;
}

void expect_same_maps(MapView fast, MapView ref, const char* name, int frame) {
  ASSERT_EQ(fast.cells(), ref.cells());
  for (std::size_t k = 0; k < ref.cells(); ++k) {
    ASSERT_EQ(fast.data[k], ref.data[k]) << name << " of frame " << frame << " at cell " << k;
  }
}

// Runs both detectors over `frames`; records must be equal bit for bit. Maps are compared every `map_every` frames.
// The fast detector's workspace starts as `fill` (create() owes nothing to its old contents); it is told that frame
// f lives `lifetime(f)` (all frames outlive the run).
void expect_same(Size size, const Frames& frames, const Params& params, int map_every = 1, float fill = 0.0f,
                 FrameLifetime (*lifetime)(int) = nullptr) {
  std::vector<float> fast_ws(Detector::workspace_floats(size), fill);
  std::vector<float> ref_ws(ReferenceDetector::workspace_floats(size));
  Expected<Detector> fast = Detector::create(size, params, fast_ws);
  Expected<ReferenceDetector> ref = ReferenceDetector::create(size, params, ref_ws);
  ASSERT_TRUE(fast && ref);
  int f = 0;
  int spikes = 0;
  for (const auto& pixels : frames) {
    const FrameView view = FrameView::gray(pixels.data(), size);
    const Record a = *fast->step(view, lifetime != nullptr ? lifetime(f) : FrameLifetime::until_return);
    const Record b = *ref->step(view);
    // Bound: exact equality (0 ulp) of K, kappa and ffi, and identical flags and command.
    ASSERT_EQ(a.K, b.K) << size.width << "x" << size.height << " frame " << f;
    ASSERT_EQ(a.kappa, b.kappa) << "frame " << f;
    ASSERT_EQ(a.ffi, b.ffi) << "frame " << f;
    ASSERT_EQ(a, b) << "frame " << f;
    spikes += a.spike ? 1 : 0;
    if (f % map_every == 0) {
      expect_same_maps(fast->p(), ref->p(), "P", f);
      expect_same_maps(fast->i(), ref->i(), "I", f);
      expect_same_maps(fast->s(), ref->s(), "S", f);
      expect_same_maps(fast->ce(), ref->ce(), "Ce", f);
      expect_same_maps(fast->g(), ref->g(), "G", f);
    }
    ++f;
  }
  testing::Test::RecordProperty("spikes", spikes);
}

// Small, odd and paper sizes; heights that end pass 1's last band (FastLayout::band_rows: 64 rows when narrow,
// 9 at 640 wide) with 1, 2 or many rows.
const Size kSizes[] = {{5, 5},   {6, 5},     {5, 9},  {7, 11}, {17, 13},  {33, 8},   {99, 72},
                       {100, 7}, {161, 121}, {5, 65}, {7, 66}, {640, 10}, {640, 11}, {300, 129}};

// The tests below check the fast path this CPU runs, so they must know which it is: the best this CPU can run
// (x86-64-v4 has the hand-written AVX-512 kernels), or the one instruction set this binary's core was built for.
TEST(FastPath, RunsTheBuildForThisCpu) {
  const std::string runs = Detector::instruction_set();
#if defined(LGMD_TEST_ARCH)
  EXPECT_EQ(runs, LGMD_TEST_ARCH);
#elif defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
  const char* best = __builtin_cpu_supports("x86-64-v4")   ? "x86-64-v4"
                     : __builtin_cpu_supports("x86-64-v3") ? "x86-64-v3"
                                                           : "x86-64";
  EXPECT_EQ(runs, best);
  testing::Test::RecordProperty("instruction_set", runs);
#else
  EXPECT_FALSE(runs.empty());
#endif
}

TEST(FastPath, NoiseMatchesReferenceAtManySizes) {
  std::uint32_t seed = 1;
  for (const Size size : kSizes) {
    SCOPED_TRACE(testing::Message() << size.width << "x" << size.height);
    expect_same(size, noise(size, 8, seed++), Params{});
  }
}

TEST(FastPath, StructuredSequencesMatchReference) {
  for (const Size size : kSizes) {
    SCOPED_TRACE(testing::Message() << size.width << "x" << size.height);
    expect_same(size, looming(size, 12, 7), Params{});
    expect_same(size, flashes(size, 9), Params{});
  }
}

TEST(FastPath, RectifiedRuleAndOtherParametersMatchReference) {
  Params rectified;
  rectified.s_rule = SRule::rectified;
  Params low_threshold;  // T_de = 0: every non-negative G counts, K is summed in cell order
  low_threshold.T_de = 0.0;
  low_threshold.W_I = 2.5;
  Params odd;
  odd.T_de = 37.3;
  odd.C_w = 0.7;
  odd.W_I = 0.3;
  for (const Params& params : {rectified, low_threshold, odd}) {
    expect_same({99, 72}, noise({99, 72}, 6, 3), params);
    expect_same({99, 72}, looming({99, 72}, 10, 4), params);
    expect_same({13, 7}, noise({13, 7}, 6, 5), params);
  }
}

// The fast path works with 8 * I and W_I / 8 (fast_pass.cpp): exact down to W_I = 2^-123; below it (W_I / 8
// subnormal and rounded) S = E either way. Both rules, at both ends of W_I's range and across that boundary.
TEST(FastPath, ExtremeInhibitionCoefficientsMatchReference) {
  for (const double w_i : {0.0, 1e-45, 3e-39, 1e-38, 0x1p-123, 0x1.8p-126, 1e-30, 1e6}) {
    for (const SRule rule : {SRule::literal, SRule::rectified}) {
      SCOPED_TRACE(testing::Message() << "W_I " << w_i << (rule == SRule::literal ? " literal" : " rectified"));
      Params params;
      params.W_I = w_i;
      params.s_rule = rule;
      expect_same({99, 72}, noise({99, 72}, 4, 8), params);
      expect_same({37, 11}, looming({37, 11}, 6, 2), params);
    }
  }
}

// A workspace full of NaNs (as a caller's reused buffer might be) must not reach a record: the loops run past
// row ends into cells no step has written yet, whose values must stay out of every result. Narrow frames run
// furthest past their rows; no maps are read in between, so the workspace is never rewritten by them.
TEST(FastPath, GarbageInTheWorkspaceNeverReachesARecord) {
  Params low_threshold;
  low_threshold.T_de = 5.0;
  const float nan = std::nanf("");
  for (const Size size : {Size{5, 5}, Size{6, 9}, Size{7, 8}, Size{9, 12}, Size{13, 7}, Size{14, 10}, Size{99, 72}}) {
    SCOPED_TRACE(testing::Message() << size.width << "x" << size.height);
    expect_same(size, noise(size, 6, 21), Params{}, 1000, nan);
    expect_same(size, noise(size, 6, 22), low_threshold, 1000, nan);
    expect_same(size, looming(size, 8, 23), low_threshold, 1000, nan);
  }
}

TEST(FastPath, FullSizeFramesMatchReference) {
  expect_same({640, 480}, noise({640, 480}, 4, 9), Params{}, 3);
  expect_same({640, 480}, looming({640, 480}, 5, 10), Params{}, 4);
}

// Frames whose product plane would not stay in the L2 cache make each 4-row block in a staging buffer and keep
// only those that can pass T_de with the frame's omega (FastLayout::stages_products); pass 2 must skip every
// block left out, whose plane cells are stale (here: NaN).
TEST(FastPath, StagedProductBlocksMatchReference) {
  const Size size{400, 340};
  Params rectified;
  rectified.s_rule = SRule::rectified;
  Params low_threshold;  // T_de = 0: every block with a product >= 0 is kept
  low_threshold.T_de = 0.0;
  low_threshold.W_I = 2.5;
  Params odd;
  odd.T_de = 37.3;
  odd.C_w = 0.7;
  odd.W_I = 0.3;
  Params strict;  // few blocks kept
  strict.T_de = 3000.0;
  const float nan = std::nanf("");
  for (const Params& params : {Params{}, rectified, low_threshold, odd, strict}) {
    expect_same(size, looming(size, 6, 31), params, 1000, nan);
    expect_same(size, flashes(size, 5), params, 1000, nan);
  }
  expect_same(size, noise(size, 3, 32), Params{}, 1000, nan);
}

TEST(FastPath, StridedYuyvViewsMatchReference) {
  const Size size{21, 10};
  std::mt19937 rng(12);
  std::vector<float> fast_ws(Detector::workspace_floats(size));
  std::vector<float> ref_ws(ReferenceDetector::workspace_floats(size));
  Detector fast = *Detector::create(size, Params{}, fast_ws);
  ReferenceDetector ref = *ReferenceDetector::create(size, Params{}, ref_ws);
  std::vector<std::uint8_t> yuyv(static_cast<std::size_t>(2 * size.width + 6) * size.height);
  for (int f = 0; f < 6; ++f) {
    for (auto& b : yuyv) b = static_cast<std::uint8_t>(rng());
    const FrameView view = FrameView::yuyv_luma(yuyv.data(), size, 2 * size.width + 6);
    ASSERT_EQ(*fast.step(view), *ref.step(view)) << "frame " << f;
  }
}

// K summed in fixed point (the AVX-512 version, where every kept G / ulp(T_de) is an integer below 2^29) and in
// double (elsewhere, and where the largest G is 64 T_de or more, or T_de is tiny): the same bits as the reference's
// in-order sum for thresholds from far below to far above the G of these frames.
TEST(FastPath, KIsExactAcrossThresholds) {
  const Size size{99, 72};
  for (const double t_de : {1e-35, 1e-6, 0.75, 7.0, 37.3, 250.0, 500.0, 1999.0, 1e6}) {
    SCOPED_TRACE(testing::Message() << "T_de " << t_de);
    Params params;
    params.T_de = t_de;
    expect_same(size, noise(size, 4, 45), params, 1000);
    expect_same(size, looming(size, 6, 46), params, 1000);
  }
}

// Frames the caller keeps (FrameLifetime::until_next_step) are read in place as L_{f-1}; the records must not
// change, whether every frame is kept, or kept and copied frames alternate (L_{f-1} then moves between the
// caller's frame and the detector's plane), at sizes whose rows the loops cannot run as one.
FrameLifetime always_kept(int) {
  return FrameLifetime::until_next_step;
}
FrameLifetime kept_at_odd(int f) {
  return f % 2 == 1 ? FrameLifetime::until_next_step : FrameLifetime::until_return;
}
FrameLifetime kept_in_runs(int f) {
  return f % 5 < 3 ? FrameLifetime::until_next_step : FrameLifetime::until_return;
}

TEST(FastPath, KeptFramesMatchReference) {
  for (const Size size : kSizes) {
    SCOPED_TRACE(testing::Message() << size.width << "x" << size.height);
    expect_same(size, noise(size, 6, 41), Params{}, 2, 0.0f, always_kept);
    expect_same(size, looming(size, 7, 42), Params{}, 3, 0.0f, kept_at_odd);
    expect_same(size, flashes(size, 9), Params{}, 4, 0.0f, kept_in_runs);
  }
  // Rows that end on, just before and just after a 64-byte step (difference_rows' last step).
  for (const int width : {62, 63, 64, 65, 127, 128, 129}) {
    const Size size{width, 9};
    expect_same(size, noise(size, 4, 47), Params{}, 2, 0.0f, always_kept);
    expect_same(size, noise(size, 4, 48), Params{}, 2, 0.0f, kept_at_odd);
    expect_same(size, noise(size, 4, 49), Params{}, 2);
  }
  const Size full{640, 480};
  expect_same(full, looming(full, 4, 43), Params{}, 1000, 0.0f, kept_at_odd);
}

// A kept frame is L_{f-1} of the next step as it then is: if the caller breaks the promise and changes it, the
// next step sees the change (so nothing was copied). Padded rows (row_pitch > width) are read row by row.
TEST(FastPath, KeptFramesAreReadInPlace) {
  const Size size{37, 21};
  const std::ptrdiff_t pitch = size.width + 5;
  Frames frames = noise(Size{static_cast<int>(pitch), size.height}, 3, 44);
  std::vector<float> fast_ws(Detector::workspace_floats(size));
  std::vector<float> ref_ws(ReferenceDetector::workspace_floats(size));
  Detector fast = *Detector::create(size, Params{}, fast_ws);
  ReferenceDetector ref = *ReferenceDetector::create(size, Params{}, ref_ws);
  const auto view = [&](std::size_t f) { return FrameView{frames[f].data(), size, pitch, 1}; };
  ASSERT_EQ(*fast.step(view(0), FrameLifetime::until_next_step), *ref.step(view(0)));
  ASSERT_EQ(*fast.step(view(1), FrameLifetime::until_next_step), *ref.step(view(1)));
  const Record promised = *ref.step(view(2));
  std::fill(frames[1].begin(), frames[1].end(), std::uint8_t{0});
  const Record broken = *fast.step(view(2));
  EXPECT_NE(broken.K, promised.K);
  EXPECT_EQ(broken.ffi, promised.ffi) << "the FFI is |P_{f-1}|, made in the last step from the frame as it was";
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      ASSERT_EQ(fast.p().at(x, y), static_cast<float>(view(2).at(x, y))) << "P = L_f - 0 at " << x << "," << y;
    }
  }
}

// Frames with pixel_stride != 1 are copied even when the caller keeps them: changing them after the step changes
// nothing. And reset() forgets a kept frame.
TEST(FastPath, StridedKeptFramesAreCopiedAndResetForgetsKeptFrames) {
  const Size size{21, 10};
  std::mt19937 rng(13);
  std::vector<float> fast_ws(Detector::workspace_floats(size));
  std::vector<float> ref_ws(ReferenceDetector::workspace_floats(size));
  Detector fast = *Detector::create(size, Params{}, fast_ws);
  ReferenceDetector ref = *ReferenceDetector::create(size, Params{}, ref_ws);
  std::vector<std::uint8_t> yuyv(static_cast<std::size_t>(2 * size.width) * size.height);
  for (int f = 0; f < 6; ++f) {
    for (auto& b : yuyv) b = static_cast<std::uint8_t>(rng());
    const FrameView view = FrameView::yuyv_luma(yuyv.data(), size, 2 * size.width);
    ASSERT_EQ(*fast.step(view, FrameLifetime::until_next_step), *ref.step(view)) << "frame " << f;
  }
  const Frames frames = looming(size, 4, 14);
  fast.reset();
  ref.reset();
  for (const auto& pixels : frames) {
    const FrameView view = FrameView::gray(pixels.data(), size);
    ASSERT_EQ(*fast.step(view, FrameLifetime::until_next_step), *ref.step(view));
  }
  fast.reset();
  ref.reset();
  const FrameView first = FrameView::gray(frames[3].data(), size);
  const FrameView second = FrameView::gray(frames[0].data(), size);
  ASSERT_EQ(*fast.step(first), *ref.step(first));
  ASSERT_EQ(*fast.step(second), *ref.step(second));
}

TEST(FastPath, ResetAndLiveParameterChangesMatchReference) {
  const Size size{31, 17};
  const Frames frames = looming(size, 10, 21);
  std::vector<float> fast_ws(Detector::workspace_floats(size));
  std::vector<float> ref_ws(ReferenceDetector::workspace_floats(size));
  Detector fast = *Detector::create(size, Params{}, fast_ws);
  ReferenceDetector ref = *ReferenceDetector::create(size, Params{}, ref_ws);
  for (int f = 0; f < 10; ++f) {
    const FrameView view = FrameView::gray(frames[static_cast<std::size_t>(f)].data(), size);
    ASSERT_EQ(*fast.step(view), *ref.step(view));
  }
  fast.reset();
  ref.reset();
  for (std::size_t k = 0; k < fast.g().cells(); ++k) ASSERT_EQ(fast.g().data[k], 0.0f);
  for (int f = 0; f < 10; ++f) {
    const FrameView view = FrameView::gray(frames[static_cast<std::size_t>(9 - f)].data(), size);
    ASSERT_EQ(*fast.step(view), *ref.step(view));
  }
}

TEST(FastPath, MapsKeepTheParametersOfTheirStep) {
  const Size size{15, 12};
  const Frames frames = noise(size, 3, 5);
  std::vector<float> a_ws(Detector::workspace_floats(size));
  std::vector<float> b_ws(Detector::workspace_floats(size));
  Detector a = *Detector::create(size, Params{}, a_ws);
  Detector b = *Detector::create(size, Params{}, b_ws);
  for (const auto& px : frames) {
    (void)a.step(FrameView::gray(px.data(), size));
    (void)b.step(FrameView::gray(px.data(), size));
  }
  Params changed;
  changed.W_I = 3.0;
  ASSERT_TRUE(a.set_params(changed));  // before the maps were read
  expect_same_maps(a.s(), b.s(), "S after set_params", 2);
}

}  // namespace
}  // namespace lgmd
