// Each stimulus kind's defining property, determinism per seed, the sensor model and option checking.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "lgmd/stimulus/stimulus.hpp"

namespace lgmd::stimulus {
namespace {

using Frame = std::vector<std::uint8_t>;

Frame render(const Stimulus& stimulus, int frame) {
  Frame out;
  stimulus.render(frame, out);
  return out;
}

double mean(const Frame& frame) {
  return std::accumulate(frame.begin(), frame.end(), 0.0) / static_cast<double>(frame.size());
}

TEST(Kinds, NamesRoundTrip) {
  for (const Kind kind : {Kind::approach, Kind::recede, Kind::translate, Kind::grating, Kind::rotation,
                          Kind::static_noise, Kind::flicker}) {
    EXPECT_EQ(parse_kind(kind_name(kind)), kind);
  }
  EXPECT_EQ(parse_kind("static"), Kind::static_noise);
  EXPECT_FALSE(parse_kind("loom").has_value());
}

TEST(Determinism, SameSeedSameClipOtherSeedOtherNoise) {
  StimulusOptions o;
  o.kind = Kind::approach;
  o.background_kind = Background::textured;
  o.noise_sigma = 3.0;
  const Stimulus a(o);
  const Stimulus b(o);
  o.seed = 2;
  const Stimulus c(o);
  for (int f : {0, 10, 45}) {
    EXPECT_EQ(render(a, f), render(b, f)) << "frame " << f;
    EXPECT_NE(render(a, f), render(c, f)) << "frame " << f;
  }
}

TEST(Determinism, FramesDoNotDependOnRenderingOrder) {
  StimulusOptions o;
  o.kind = Kind::rotation;
  o.noise_sigma = 2.0;
  const Stimulus stimulus(o);
  const Frame late_first = render(stimulus, 20);
  for (int f = 0; f < 20; ++f) {
    render(stimulus, f);
  }
  EXPECT_EQ(render(stimulus, 20), late_first);
}

TEST(Determinism, NoiseDiffersBetweenFramesOfAStaticScene) {
  StimulusOptions o;
  o.kind = Kind::static_noise;
  o.noise_sigma = 2.0;
  const Stimulus stimulus(o);
  EXPECT_NE(render(stimulus, 0), render(stimulus, 1));
}

TEST(SensorModel, StaticNoiseHasTheRequestedSigma) {
  StimulusOptions o;
  o.kind = Kind::static_noise;
  o.background = 128.0;
  o.noise_sigma = 5.0;
  const Stimulus stimulus(o);
  double sum = 0.0;
  double sum2 = 0.0;
  double n = 0.0;
  for (int f = 0; f < 10; ++f) {
    for (const std::uint8_t pixel : render(stimulus, f)) {
      sum += pixel;
      sum2 += static_cast<double>(pixel) * pixel;
      n += 1.0;
    }
  }
  const double m = sum / n;
  EXPECT_NEAR(m, 128.0, 0.1);
  // Rounding to integers adds a variance of 1/12.
  EXPECT_NEAR(std::sqrt(sum2 / n - m * m), std::sqrt(25.0 + 1.0 / 12.0), 0.1);
}

TEST(SensorModel, NoNoiseMeansExactUniformField) {
  StimulusOptions o;
  o.kind = Kind::static_noise;
  o.background = 100.4;
  o.noise_sigma = 0.0;
  for (const std::uint8_t pixel : render(Stimulus(o), 3)) {
    ASSERT_EQ(pixel, 100);
  }
}

TEST(SensorModel, QuantisationClampsToEightBits) {
  StimulusOptions o;
  o.kind = Kind::static_noise;
  o.background = 255.0;
  o.noise_sigma = 50.0;
  const Frame frame = render(Stimulus(o), 0);
  EXPECT_EQ(*std::max_element(frame.begin(), frame.end()), 255);
  EXPECT_LT(mean(frame), 255.0);
}

TEST(SensorModel, AntiAliasingGivesIntermediateEdgePixels) {
  StimulusOptions o;
  o.kind = Kind::approach;
  o.noise_sigma = 0.0;
  o.distance = 2.9;  // edge at a fractional pixel position
  const auto intermediate = [](const Frame& frame) {
    return std::count_if(frame.begin(), frame.end(), [](std::uint8_t p) { return p != 30 && p != 200; });
  };
  o.supersample = 1;
  EXPECT_EQ(intermediate(render(Stimulus(o), 0)), 0);
  o.supersample = 4;
  EXPECT_GT(intermediate(render(Stimulus(o), 0)), 0);
}

TEST(SensorModel, MotionBlurSpreadsAMovingEdge) {
  StimulusOptions o;
  o.kind = Kind::translate;
  o.noise_sigma = 0.0;
  o.speed = 3.0;  // about 3.5 px per frame at 2 m
  const auto intermediate_in_row = [](const Frame& frame) {
    int count = 0;
    for (int x = 0; x < 99; ++x) {
      const std::uint8_t p = frame[36 * 99 + x];
      count += (p > 35 && p < 195) ? 1 : 0;
    }
    return count;
  };
  const int sharp = intermediate_in_row(render(Stimulus(o), 20));
  o.blur_samples = 8;
  const int blurred = intermediate_in_row(render(Stimulus(o), 20));
  EXPECT_LE(sharp, 2);
  EXPECT_GE(blurred, 4);  // two edges, each smeared over the ~3.5 px travelled during the exposure
}

TEST(Grating, DriftsByItsSpeedEachFrame) {
  StimulusOptions o;
  o.kind = Kind::grating;
  o.wave = Wave::sine;
  o.noise_sigma = 0.0;
  o.drift_px = 3.0;
  o.period_px = 16.0;
  const Stimulus stimulus(o);
  const Frame f0 = render(stimulus, 0);
  const Frame f1 = render(stimulus, 1);
  // Frame 1 is frame 0 moved 3 px to the right.
  for (int y = 0; y < 72; ++y) {
    for (int x = 3; x < 99; ++x) {
      ASSERT_NEAR(f1[y * 99 + x], f0[y * 99 + x - 3], 1) << x << "," << y;
    }
  }
  EXPECT_NEAR(mean(f0), 128.0, 3.0);
}

TEST(Grating, SquareWaveHasTheRequestedContrast) {
  StimulusOptions o;
  o.kind = Kind::grating;
  o.noise_sigma = 0.0;
  o.contrast = 0.5;
  o.mean = 100.0;
  o.period_px = 20.0;
  o.direction_deg = 90.0;  // horizontal bars drifting down: every row is uniform
  const Frame frame = render(Stimulus(o), 0);
  EXPECT_EQ(*std::min_element(frame.begin(), frame.end()), 50);
  EXPECT_EQ(*std::max_element(frame.begin(), frame.end()), 150);
  for (int y = 0; y < 72; ++y) {
    for (int x = 1; x < 99; ++x) {
      ASSERT_EQ(frame[y * 99 + x], frame[y * 99]);
    }
  }
}

TEST(Rotation, PanoramaWrapsAfterAFullTurn) {
  StimulusOptions o;
  o.kind = Kind::rotation;
  o.noise_sigma = 0.0;
  o.yaw_rate_deg = 360.0;  // one turn per second: frame 30 looks where frame 0 did
  const Stimulus stimulus(o);
  const Frame f0 = render(stimulus, 0);
  const Frame f30 = render(stimulus, 30);
  int same = 0;
  for (std::size_t k = 0; k < f0.size(); ++k) {
    same += std::abs(f0[k] - f30[k]) <= 1 ? 1 : 0;
  }
  EXPECT_GE(same, static_cast<int>(f0.size() * 99 / 100));
  EXPECT_NE(render(stimulus, 1), f0);  // and it does move in between
}

TEST(Rotation, ImageMovesOppositeToTheYaw) {
  StimulusOptions o;
  o.kind = Kind::rotation;
  o.noise_sigma = 0.0;
  o.supersample = 1;
  o.texture_px = 8.0;
  // 1 px at the centre per frame: atan(1 / f) radians per frame.
  o.yaw_rate_deg = std::atan(1.0 / focal_px(o.camera)) * 180.0 / 3.141592653589793 * 30.0;
  const Stimulus stimulus(o);
  const Frame f0 = render(stimulus, 0);
  const Frame f1 = render(stimulus, 1);
  // Near the centre, frame 1 at x equals frame 0 at x + 1 (turning right moves the scene left).
  int same = 0;
  int total = 0;
  for (int y = 30; y < 42; ++y) {
    for (int x = 40; x < 58; ++x) {
      same += f1[y * 99 + x] == f0[y * 99 + x + 1] ? 1 : 0;
      ++total;
    }
  }
  EXPECT_GE(same, total * 9 / 10);
}

TEST(Flicker, WholeFieldStepsEveryHalfPeriod) {
  StimulusOptions o;
  o.kind = Kind::flicker;
  o.background = 60.0;
  o.flicker_step = 120.0;
  o.flicker_period = 10;
  o.noise_sigma = 1.0;
  const Stimulus stimulus(o);
  for (int f = 0; f < 20; ++f) {
    const double expected = (f % 10) >= 5 ? 180.0 : 60.0;
    EXPECT_NEAR(mean(render(stimulus, f)), expected, 0.1) << "frame " << f;
  }
}

TEST(Options, BadValuesAreRejectedWithAReason) {
  const auto rejects = [](StimulusOptions o, const char* word) {
    try {
      Stimulus stimulus(o);
      ADD_FAILURE() << "accepted, expected an error about " << word;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
  };
  StimulusOptions o;
  o.camera.size = {4, 72};
  rejects(o, "frame size");
  o = {};
  o.camera.fov_deg = 180.0;
  rejects(o, "fov");
  o = {};
  o.noise_sigma = -1.0;
  rejects(o, "noise");
  o = {};
  o.half_size = 0.0;
  rejects(o, "size");
  o = {};
  o.speed = std::nan("");
  rejects(o, "speed");
  o = {};
  o.contrast = 1.5;
  rejects(o, "contrast");
  o = {};
  o.supersample = 0;
  rejects(o, "supersample");
  o = {};
  o.speed = 1e-9;
  rejects(o, "frames");
}

}  // namespace
}  // namespace lgmd::stimulus
