// model = "lplc2" (docs/models/lplc2.md): the blur and the motion correlators by hand, then what the radial
// opponency is for: looming passes, translation and whole-view change do not.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_frames.hpp"

namespace lgmd {
namespace {

using test::Frame;
using test::OwnedDetector;

double map_sum(MapView m) {
  double s = 0.0;
  for (int y = 0; y < m.size.height; ++y) {
    for (int x = 0; x < m.size.width; ++x) s += m.at(x, y);
  }
  return s;
}

// A `base` frame with a square of value `inside` centred at (cx, cy), half-size `half` (cells |x - cx| <= half).
Frame square(Size size, int cx, int cy, int half, std::uint8_t base, std::uint8_t inside) {
  Frame f(size, base);
  for (int y = std::max(0, cy - half); y <= std::min(size.height - 1, cy + half); ++y) {
    for (int x = std::max(0, cx - half); x <= std::min(size.width - 1, cx + half); ++x) f.at(x, y) = inside;
  }
  return f;
}

TEST(Lplc2, BlurIsTheHandComputedGaussian) {
  // sigma = 1: taps to 2, weights e^(-k^2/2) / (1 + 2 e^-0.5 + 2 e^-2) = 0.402620, 0.244201, 0.054489. An impulse of
  // 255 gives 255 w0^2 = 41.3362 at its cell, 255 w0 w1 = 25.0717 beside it, 255 w2^2 = 0.7571 two cells diagonally.
  const Size size{15, 15};
  OwnedDetector d(size, default_params(Model::lplc2));
  Frame f(size, 0);
  f.at(7, 7) = 255;
  const Record r = d.step(f);
  EXPECT_EQ(r.K, 0.0);  // frame 0: no change yet
  const MapView b = d.detector.i();
  EXPECT_NEAR(b.at(7, 7), 41.3362f, 1e-3f);
  EXPECT_NEAR(b.at(8, 7), 25.0717f, 1e-3f);
  EXPECT_NEAR(b.at(7, 6), 25.0717f, 1e-3f);
  EXPECT_NEAR(b.at(9, 9), 0.7571f, 1e-4f);
  EXPECT_EQ(b.at(10, 7), 0.0f);
  EXPECT_NEAR(map_sum(b), 255.0, 1e-3);  // the weights sum to 1 and nothing reaches the border
}

TEST(Lplc2, LiveBlurWidthRebuildsTheWeights) {
  // lplc_sigma set on a running detector: the next frame is blurred as a detector created with it blurs it.
  const Size size{15, 15};
  Params wide = default_params(Model::lplc2);
  wide.lplc_sigma = 2.0;
  OwnedDetector live(size, default_params(Model::lplc2));
  OwnedDetector fresh(size, wide);
  Frame f(size, 0);
  f.at(7, 7) = 255;
  ASSERT_TRUE(live.detector.set_params(wide).ok());
  (void)live.step(f);
  (void)fresh.step(f);
  for (int x = 0; x < size.width; ++x) EXPECT_EQ(live.detector.i().at(x, 7), fresh.detector.i().at(x, 7)) << x;
  EXPECT_NEAR(live.detector.i().at(7, 7), 255.0 * 0.204164 * 0.204164, 1e-3);  // sigma 2: w0 = 1 / 4.8980
}

TEST(Lplc2, CorrelatorsFollowTheirEquationAndSignOfMotion) {
  // L3 from the maps themselves: R_x(x, y) = H_f(x + D, y) H_{f-1}(x, y) - H_f(x, y) H_{f-1}(x + D, y). A bright
  // bar moving right gives sum R_x > 0; the mirrored clip gives exactly the opposite correlator values.
  const Size size{24, 12};
  const auto run = [&](bool mirrored) {
    OwnedDetector d(size, default_params(Model::lplc2));
    std::vector<float> h_prev(static_cast<std::size_t>(size.width * size.height), 0.0f);
    double sum_rx = 0.0;
    for (int f = 0; f < 6; ++f) {
      Frame frame(size, 20);
      for (int y = 0; y < size.height; ++y) {
        for (int x = 6 + f; x < 9 + f; ++x) frame.at(mirrored ? size.width - 1 - x : x, y) = 220;
      }
      (void)d.step(frame);
      const MapView h = d.detector.s();
      const MapView rx = d.detector.ce();
      for (int y = 0; y < size.height; ++y) {
        for (int x = 0; x + 2 < size.width; ++x) {
          const float expected = h.at(x + 2, y) * h_prev[static_cast<std::size_t>(y * size.width + x)] -
                                 h.at(x, y) * h_prev[static_cast<std::size_t>(y * size.width + x + 2)];
          EXPECT_FLOAT_EQ(rx.at(x, y), expected) << f << " " << x << " " << y;
        }
        EXPECT_EQ(rx.at(size.width - 1, y), 0.0f);  // no partner D cells to the right
      }
      for (int y = 0; y < size.height; ++y) {
        for (int x = 0; x < size.width; ++x) h_prev[static_cast<std::size_t>(y * size.width + x)] = h.at(x, y);
      }
      sum_rx = map_sum(rx);
    }
    return sum_rx;
  };
  const double right = run(false);
  const double left = run(true);
  EXPECT_GT(right, 1000.0);
  EXPECT_NEAR(left, -right, 1e-9 * right);
}

TEST(Lplc2, WholeViewBrightnessChangeGivesNoMotion) {
  // A uniform change makes H the same everywhere, so every correlator is H_f H_{f-1} - H_f H_{f-1} = 0 exactly.
  const Size size{40, 30};
  OwnedDetector d(size, default_params(Model::lplc2));
  for (int f = 0; f < 6; ++f) {
    const Record r = d.step(Frame(size, static_cast<std::uint8_t>(40 + 30 * f)));
    EXPECT_EQ(r.K, 0.0) << f;
    EXPECT_EQ(map_sum(d.detector.ce()), 0.0);
    EXPECT_EQ(map_sum(d.detector.g()), 0.0);
  }
}

TEST(Lplc2, ExpansionPassesAndTranslationDoesNot) {
  // The same dark square on a light background, growing by a pixel a side per frame about the image centre, or
  // crossing the view at 2 pixels a frame: only the growth moves every side of a unit outward.
  const Size size{99, 72};
  OwnedDetector grow(size, default_params(Model::lplc2));
  OwnedDetector cross(size, default_params(Model::lplc2));
  double grow_min = 1e9;
  double cross_max = 0.0;
  for (int f = 0; f < 13; ++f) {
    const Record g = grow.step(square(size, 48, 36, 4 + f, 200, 60));
    const Record c = cross.step(square(size, 20 + 2 * f, 36, 10, 200, 60));
    if (f >= 4) grow_min = std::min(grow_min, g.K);
    cross_max = std::max(cross_max, c.K);
    EXPECT_GE(g.K, 0.0);
    EXPECT_LE(g.K_left, g.K);
    EXPECT_LE(g.K_right, g.K);
    EXPECT_EQ(std::max(g.K_left, g.K_right), g.K);
  }
  EXPECT_GT(grow_min, 10.0 * cross_max);
  EXPECT_GT(grow_min, 20.0);
}

TEST(Lplc2, ParametersAreCheckedByName) {
  Params p = default_params(Model::lplc2);
  EXPECT_EQ(p.T_s, 50.0);
  EXPECT_EQ(p.n_sp, 2);
  EXPECT_EQ(p.T_FFI, 15.0);
  const auto id = [](const char* name) { return static_cast<std::size_t>(find_param(name) - param_table().data()); };
  EXPECT_STREQ(set_param(p, id("lplc_base"), 0).error().subject, "lplc_base");
  EXPECT_STREQ(set_param(p, id("lplc_base"), 1.5).error().problem, "must be an integer");
  EXPECT_STREQ(set_param(p, id("lplc_sigma"), 5).error().problem, "is above its maximum");
  EXPECT_STREQ(set_param(p, id("lplc_k"), 0).error().problem, "must be greater than 0");
  p.W_I = 0.5;  // a parameter of the paper's network
  EXPECT_STREQ(validate(p).error().subject, "W_I");
}

}  // namespace
}  // namespace lgmd
