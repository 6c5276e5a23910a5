// The opt-in models of docs/models/: hand-computed layers (each docs/models page's worked numbers), then properties
// every model must have.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lgmd/core/integer_detector.hpp"
#include "test_frames.hpp"

namespace lgmd {
namespace {

using test::Frame;
using test::OwnedDetector;

// Frame 0 uniform at `base`, frame 1 the same with the centre pixel of a 5 x 5 frame at `centre`.
std::vector<Record> centre_flash(const Params& params, std::uint8_t base, std::uint8_t centre) {
  OwnedDetector d({5, 5}, params);
  Frame f0({5, 5}, base);
  Frame f1 = f0;
  f1.at(2, 2) = centre;
  return {d.step(f0), d.step(f1)};
}

TEST(OnOff, BrighteningCentreFollowsTheHandComputedLayers) {
  // docs/models/onoff.md worked example. P = 100 at the centre. ON = 100, OFF = 0.
  // I_on(centre) = w(0,0) * alpha_0 * 100 = 100 / (1 + 1.8) = 35.714; S = 100 - 1.0 * 35.714 = 64.286 (centre only).
  // Ce = S / 9 = 7.1429 on the centre's 3 x 3; omega = 0.01 + 7.1429 / 4 = 1.79571; G = 64.286 * 7.1429 / omega
  // = 255.71 >= T_de = 30, so K = 255.71. smp = 1 / (1 + e^(-255.71 / 25)); its rise passes SFA: a = 24/25 * smp
  // = 0.959965, kappa = 2 * (a - 0.5) = 0.91993.
  const std::vector<Record> r = centre_flash(default_params(Model::onoff), 0, 100);
  EXPECT_EQ(r[0].K, 0.0);
  EXPECT_EQ(r[0].kappa, 0.0);
  EXPECT_NEAR(r[1].K, 255.7109, 1e-3);
  EXPECT_NEAR(r[1].kappa, 0.919931, 1e-5);
  EXPECT_NEAR(r[1].K_left + r[1].K_right, r[1].K, 1e-3);
}

TEST(OnOff, DarkeningGoesThroughTheLessInhibitedOffPathway) {
  // The same change darker: OFF = 100, and w_off = 0.5 gives S = 100 - 0.5 * 35.714 = 82.143, Ce = 9.127,
  // omega = 2.29175, G = 327.14.
  const std::vector<Record> r = centre_flash(default_params(Model::onoff), 100, 0);
  EXPECT_NEAR(r[1].K, 327.1377, 1e-3);
  OwnedDetector d({5, 5}, default_params(Model::onoff));
  Frame f0({5, 5}, 100);
  Frame f1 = f0;
  f1.at(2, 2) = 0;
  (void)d.step(f0);
  (void)d.step(f1);
  EXPECT_NEAR(d.detector.s().at(2, 2), 82.1429f, 1e-3f);
  EXPECT_NEAR(d.detector.i().at(2, 2), 35.7143f, 1e-3f);  // the map i holds I_on + I_off
}

TEST(OnOff, SpikeFrequencyAdaptationSilencesSustainedMotion) {
  // A checkerboard that inverts every frame: the same K on every frame from frame 1. SFA passes the first rise,
  // then decays by 24/25 per frame towards 0.5 (kappa towards 0).
  const Size size{16, 16};
  OwnedDetector d(size, default_params(Model::onoff));
  std::vector<Record> r;
  for (int f = 0; f < 80; ++f) {
    Frame frame(size, 0);
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) frame.at(x, y) = ((x / 2 + y / 2 + f) % 2) != 0 ? 200 : 50;
    }
    r.push_back(d.step(frame));
  }
  EXPECT_GT(r[2].kappa, 0.5);
  for (int f = 3; f < 80; ++f)
    EXPECT_LE(r[static_cast<std::size_t>(f)].kappa, r[static_cast<std::size_t>(f - 1)].kappa + 1e-12) << f;
  EXPECT_LT(r[79].kappa, 0.1);
}

TEST(Adaptive, FfiLevelShortensTheLatencyOfTheGroupingLayer) {
  // docs/models/adaptive.md worked example: mean |P_1| = 100 / 25 = 4, F-bar = 4 / (1 + 2.7) = 1.0811; the biases
  // stay at 1 and 0.5 (F-bar / adapt_T = 0.108); sigma = 1 - 0.108 = 0.8919, alpha_E = 1 / (1 + 0.3 * 0.8919) =
  // 0.78892, so K = 0.78892 * 255.71 = 201.73.
  const std::vector<Record> r = centre_flash(default_params(Model::adaptive), 0, 100);
  EXPECT_NEAR(r[1].K, 201.7335, 1e-3);
}

TEST(Adaptive, StrongWholeFieldChangeRaisesTheInhibitionBias) {
  // With most of the frame changing, F-bar / adapt_T passes the base biases and S falls below onoff's.
  const Size size{20, 20};
  Params onoff = default_params(Model::onoff);
  Params adaptive = default_params(Model::adaptive);
  adaptive.adapt_tau_ffi = 0.0;  // F-bar = mean |P_f| at once
  adaptive.adapt_tau_e = 0.0;    // no latency: only the bias differs
  OwnedDetector a(size, onoff);
  OwnedDetector b(size, adaptive);
  Frame f0(size, 0);
  Frame f1(size, 200);  // mean |P| = 200: bias 200 / 10 = 20
  (void)a.step(f0);
  (void)b.step(f0);
  const Record ra = a.step(f1);
  const Record rb = b.step(f1);
  EXPECT_GT(ra.K, 0.0);
  EXPECT_EQ(rb.K, 0.0);  // S = max(0, 200 - 20 * I) = 0 wherever I >= 10
}

// The sum over the 7 x 7 of e^(-r^2 / (2 sigma^2)): the Gaussians' normalisation.
double gaussian_norm(double sigma) {
  double norm = 0.0;
  for (int dy = -3; dy <= 3; ++dy) {
    for (int dx = -3; dx <= 3; ++dx) norm += std::exp(-(dx * dx + dy * dy) / (2.0 * sigma * sigma));
  }
  return norm;
}

// A 9 x 9 dlgmd detector after frame 0 (all 0) and frame 1, where the centre pixel has stepped to 255.
struct CentreStep {
  Size size{9, 9};
  OwnedDetector d{size, default_params(Model::dlgmd)};
  Frame f1{size, 0};
  CentreStep() {
    (void)d.step(f1);
    f1.at(4, 4) = 255;
    (void)d.step(f1);
  }
};

TEST(Dlgmd, InhibitionArrivesOneFrameLaterOnTheNearRingAndTwoOnTheFarRing) {
  // A centre pixel steps from 0 to 255 at frame 1 and stays: |P| = 1 (0-1 units) at the centre on frame 1 only.
  // Frame 2's I is a * g_I(d) * 1 on 1.5 <= d < 2.5 and 0 elsewhere; frame 3's on d >= 2.5 (within the 7 x 7).
  CentreStep c;
  const double norm = gaussian_norm(2.0);
  for (int frame = 2; frame <= 3; ++frame) {
    (void)c.d.step(c.f1);
    for (int y = 0; y < c.size.height; ++y) {
      for (int x = 0; x < c.size.width; ++x) {
        const int dx = x - 4;
        const int dy = y - 4;
        const double dist = std::sqrt(static_cast<double>(dx * dx + dy * dy));
        const bool near_ring = dist >= 1.5 && dist < 2.5;
        const bool far_ring = dist >= 2.5 && std::abs(dx) <= 3 && std::abs(dy) <= 3;
        const bool on = frame == 2 ? near_ring : far_ring;
        const double expected = on ? 1.5 * std::exp(-(dx * dx + dy * dy) / 8.0) / norm : 0.0;
        EXPECT_NEAR(c.d.detector.i().at(x, y), expected, 1e-6) << "frame " << frame << " at " << x << "," << y;
      }
    }
  }
}

TEST(Dlgmd, LiveParametersRebuildTheKernels) {
  // With no inhibition gain set live after frame 1, frame 2's I is 0 everywhere.
  CentreStep c;
  Params p = c.d.detector.params();
  p.dlgmd_a = 0.0;
  ASSERT_TRUE(c.d.detector.set_params(p).ok());
  (void)c.d.step(c.f1);
  EXPECT_EQ(c.d.detector.i().at(6, 4), 0.0f);  // distance 2: on the near ring
}

TEST(OnOff, LiveParametersRebuildTheInhibitionTaps) {
  // The worked example with onoff_tau = 0 set live before frame 1: alpha = 1, I = 100, S = 0, K = 0.
  Params p = default_params(Model::onoff);
  OwnedDetector d({5, 5}, p);
  Frame f({5, 5}, 0);
  (void)d.step(f);
  p.onoff_tau = 0.0;
  ASSERT_TRUE(d.detector.set_params(p).ok());
  f.at(2, 2) = 100;
  EXPECT_EQ(d.step(f).K, 0.0);
}

TEST(Dlgmd, ExcitationIsTheGaussianOfTheChange) {
  // Frame 1 of the same step: E = g_E * 1, S = E (no inhibition yet), Ce = box mean of S, G = S * Ce.
  CentreStep c;
  OwnedDetector& d = c.d;
  const double norm = gaussian_norm(1.0);
  EXPECT_NEAR(d.detector.s().at(4, 4), 1.0 / norm, 1e-6);
  EXPECT_NEAR(d.detector.s().at(5, 4), std::exp(-0.5) / norm, 1e-6);
  double box = 0.0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) box += std::exp(-(dx * dx + dy * dy) / 2.0) / norm;
  }
  EXPECT_NEAR(d.detector.ce().at(4, 4), box / 9.0, 1e-6);
  // The threshold is min(0.3, 0.2 * mean |P| ) = 0.2 / 81; G(centre) = S * Ce is above it.
  EXPECT_NEAR(d.detector.g().at(4, 4), (1.0 / norm) * (box / 9.0), 1e-6);
}

// A horizontal ramp L = 128 + 2 (x - cx) / s; frame 1 magnifies it by 1.1 about the centre (s = 1.1). For a ramp,
// E_x = 2 * (1 + 1/1.1) / 2 = 1.90909 and E_t = 2 (x - cx)(1/1.1 - 1), so C = -E_t / (x E_x) = 0.09091 / 0.95455
// = 0.095238 = 2 / 21 per frame: a time to contact of 10.5 frames. Pixels are rounded to 8 bits, hence 3 %.
Frame ramp(Size size, double scale) {
  Frame f(size, 0);
  const double cx = (size.width - 1) / 2.0;
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x)
      f.at(x, y) = static_cast<std::uint8_t>(std::lround(128.0 + 2.0 * (x - cx) / scale));
  }
  return f;
}

TEST(Horn, ExpansionRateOfAMagnifiedRamp) {
  Params p = default_params(Model::horn);
  p.horn_tau = 5.0;
  const Size size{99, 9};
  OwnedDetector d(size, p);
  (void)d.step(ramp(size, 1.0));
  const Record r = d.step(ramp(size, 1.1));
  EXPECT_NEAR(r.K, 2.0 / 21.0, 0.03 * 2.0 / 21.0);
  EXPECT_NEAR(r.kappa, 5.0 * r.K, 1e-12);  // clamp(horn_tau * C), below 1 here
  EXPECT_NEAR(r.K_left, r.K, 0.05 * r.K);  // each half sees the same expansion
  EXPECT_NEAR(r.K_right, r.K, 0.05 * r.K);
  // Shrinking instead: receding, C < 0, kappa 0.
  OwnedDetector back(size, p);
  (void)back.step(ramp(size, 1.1));
  const Record away = back.step(ramp(size, 1.0));
  EXPECT_LT(away.K, 0.0);
  EXPECT_EQ(away.kappa, 0.0);
}

TEST(Horn, UniformFramesHaveNoRate) {
  OwnedDetector d({8, 8}, default_params(Model::horn));
  EXPECT_EQ(d.step(Frame({8, 8}, 10)).K, 0.0);
  EXPECT_EQ(d.step(Frame({8, 8}, 90)).K, 0.0);  // E_t everywhere but no gradient
}

class EveryModel : public testing::TestWithParam<Model> {};

TEST_P(EveryModel, RecordsAreReproducibleBoundedAndDecided) {
  const Size size{33, 24};
  const Params p = default_params(GetParam());
  OwnedDetector d(size, p);
  const auto frames = test::noise_frames(size, 12, 7);
  std::vector<Record> first;
  for (const auto& f : frames) first.push_back(*d.detector.step(FrameView::gray(f.data(), size)));
  d.detector.reset();
  EXPECT_EQ(d.detector.frames(), 0U);
  DecisionState state;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Record again = *d.detector.step(FrameView::gray(frames[k].data(), size));
    EXPECT_EQ(again, first[k]) << k;
    EXPECT_EQ(again.frame, k);
    EXPECT_GE(again.kappa, 0.0);
    EXPECT_LE(again.kappa, 1.0);
    Record redone = again;
    decide(redone, p, state);
    EXPECT_EQ(redone, again) << "the record's decision is decide()'s";
  }
  EXPECT_EQ(d.detector.frames(), frames.size());
}

TEST_P(EveryModel, StillFramesNeverSpike) {
  const Size size{20, 20};
  OwnedDetector d(size, default_params(GetParam()));
  Frame f(size, 0);
  for (int y = 0; y < 20; ++y) {
    for (int x = 0; x < 20; ++x) f.at(x, y) = static_cast<std::uint8_t>(x * 12 + y);
  }
  for (int k = 0; k < 10; ++k) {
    const Record r = d.step(f);
    EXPECT_EQ(r.kappa, 0.0);
    EXPECT_FALSE(r.spike);
  }
}

TEST_P(EveryModel, RejectsWrongFramesAndAModelChange) {
  const Size size{10, 10};
  Params p = default_params(GetParam());
  OwnedDetector d(size, p);
  Frame wrong({11, 10}, 0);
  EXPECT_FALSE(d.detector.step(wrong.view()).ok());
  EXPECT_FALSE(d.detector.step(FrameView{nullptr, size, 10, 1}).ok());
  Params other = default_params(GetParam() == Model::horn ? Model::paper : Model::horn);
  const Expected<bool> changed = d.detector.set_params(other);
  ASSERT_FALSE(changed.ok());
  EXPECT_STREQ(changed.error().subject, "model");
  p.T_s = 12.0;
  EXPECT_TRUE(d.detector.set_params(p).ok());
  EXPECT_EQ(d.detector.params().T_s, 12.0);
}

TEST_P(EveryModel, WorkspaceIsCheckedAndFramesOfYuyvWork) {
  const Size size{12, 10};
  const Params p = default_params(GetParam());
  std::vector<float> small(Detector::workspace_floats(size, p) - 1);
  EXPECT_FALSE(Detector::create(size, p, small).ok());
  // The Y bytes of a YUYV frame give the same records as the packed gray frame.
  OwnedDetector gray(size, p);
  OwnedDetector yuyv(size, p);
  const auto frames = test::noise_frames(size, 4, 3);
  for (const auto& f : frames) {
    std::vector<std::uint8_t> packed(f.size() * 2, 128);
    for (std::size_t k = 0; k < f.size(); ++k) packed[2 * k] = f[k];
    EXPECT_EQ(*gray.detector.step(FrameView::gray(f.data(), size)),
              *yuyv.detector.step(FrameView::yuyv_luma(packed.data(), size, 2 * size.width)));
  }
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel,
                         testing::Values(Model::onoff, Model::adaptive, Model::dlgmd, Model::horn, Model::lplc2),
                         test::model_test_name);

TEST(Models, TheIntegerPathRunsOnlyThePapersNetwork) {
  std::vector<std::int32_t> words(IntegerDetector::workspace_words({10, 10}));
  const Expected<IntegerDetector> made = IntegerDetector::create({10, 10}, default_params(Model::onoff), words);
  ASSERT_FALSE(made.ok());
  EXPECT_STREQ(made.error().subject, "model");
}

}  // namespace
}  // namespace lgmd
