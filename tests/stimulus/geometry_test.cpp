// Stimulus geometry: visual angle against 2 * atan(l / d), and the rendered width against the pinhole
// projection 2 * f * l / d with f = (W / 2) / tan(fov / 2).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "lgmd/stimulus/camera.hpp"
#include "lgmd/stimulus/stimulus.hpp"

namespace lgmd::stimulus {
namespace {

constexpr double kPi = std::numbers::pi;

// Object coverage of a pixel, from its luminance (0 = background, 1 = object).
double coverage(std::uint8_t pixel, const StimulusOptions& o) {
  return (o.background - pixel) / (o.background - o.foreground);
}

StimulusOptions clean_approach() {
  StimulusOptions o;
  o.kind = Kind::approach;
  o.noise_sigma = 0.0;
  o.supersample = 16;
  o.half_size = 0.25;
  o.speed = 1.0;
  o.distance = 3.0;
  o.foreground = 0.0;
  o.background = 255.0;  // the widest luminance range keeps the 8-bit rounding error of coverage small
  return o;
}

TEST(Camera, FocalLengthOfThePapersCamera) {
  const Camera camera;  // 99 px, 70 degrees
  EXPECT_NEAR(focal_px(camera), 49.5 / std::tan(35.0 * kPi / 180.0), 1e-12);
  EXPECT_NEAR(focal_px(camera), 70.6933, 1e-4);
  EXPECT_NEAR(focal_px(Camera{{100, 100}, 90.0, 30.0}), 50.0, 1e-12);
}

TEST(Camera, AngularSizeIsTwiceTheArctangent) {
  EXPECT_NEAR(angular_size_deg(1.0, 1.0), 90.0, 1e-12);
  EXPECT_NEAR(angular_size_deg(0.25, 3.0), 2.0 * std::atan(0.25 / 3.0) * 180.0 / kPi, 1e-12);
  EXPECT_EQ(angular_size_deg(0.25, 0.0), 180.0);
  EXPECT_NEAR(projected_half_px(Camera{{100, 100}, 90.0, 30.0}, 0.5, 2.0), 12.5, 1e-12);
}

TEST(Geometry, ApproachTruthFollowsDistanceAndAngle) {
  const Stimulus stimulus(clean_approach());
  EXPECT_EQ(stimulus.contact_frame(), 90);  // 3 m at 1 m/s, 30 fps
  EXPECT_EQ(stimulus.frames(), 91);
  for (int f : {0, 30, 60, 89}) {
    const FrameTruth truth = stimulus.truth(f);
    const double d = 3.0 - f / 30.0;
    EXPECT_NEAR(truth.distance_m, d, 1e-12);
    EXPECT_NEAR(truth.angular_size_deg, 2.0 * std::atan(0.25 / d) * 180.0 / kPi, 1e-9);
  }
  EXPECT_EQ(stimulus.truth(90).distance_m, 0.0);
  EXPECT_EQ(stimulus.truth(90).angular_size_deg, 180.0);
}

TEST(Geometry, RenderedSquareWidthMatchesPinholeProjection) {
  const StimulusOptions o = clean_approach();
  const Stimulus stimulus(o);
  const double f = focal_px(o.camera);
  std::vector<std::uint8_t> frame;
  for (int k : {0, 30, 60, 66, 70}) {
    stimulus.render(k, frame);
    const FrameTruth truth = stimulus.truth(k);
    const double expected = 2.0 * f * o.half_size / truth.distance_m;
    ASSERT_LT(expected, o.camera.size.height - 2);
    // Width: coverage summed along the centre row; height: along the centre column.
    double width = 0.0;
    for (int x = 0; x < o.camera.size.width; ++x) {
      width += coverage(frame[36 * 99 + x], o);
    }
    double height = 0.0;
    for (int y = 0; y < o.camera.size.height; ++y) {
      height += coverage(frame[y * 99 + 49], o);
    }
    // 1/16-pixel sampling at each edge plus up to half a grey level of rounding per pixel.
    const double tolerance = 2.0 / 16.0 + o.camera.size.width * 0.5 / 255.0;
    EXPECT_NEAR(width, expected, tolerance) << "frame " << k;
    EXPECT_NEAR(height, expected, tolerance) << "frame " << k;
    // The same width from the visual angle: 2 f tan(theta / 2).
    EXPECT_NEAR(expected, 2.0 * f * std::tan(truth.angular_size_deg * kPi / 360.0), 1e-9);
  }
}

TEST(Geometry, RenderedDiscAreaMatchesProjectedCircle) {
  StimulusOptions o = clean_approach();
  o.shape = Shape::disc;
  const Stimulus stimulus(o);
  std::vector<std::uint8_t> frame;
  stimulus.render(60, frame);  // d = 1 m, radius f * 0.25 = 17.7 px
  double area = 0.0;
  for (const std::uint8_t pixel : frame) {
    area += coverage(pixel, o);
  }
  const double r = focal_px(o.camera) * 0.25 / 1.0;
  EXPECT_NEAR(area, kPi * r * r, 0.01 * kPi * r * r);
}

TEST(Geometry, ContactFrameIsFullyCovered) {
  const StimulusOptions o = clean_approach();
  const Stimulus stimulus(o);
  std::vector<std::uint8_t> frame;
  stimulus.render(stimulus.contact_frame(), frame);
  for (const std::uint8_t pixel : frame) {
    ASSERT_EQ(pixel, 0);
  }
}

TEST(Geometry, TranslatingObjectCentreFollowsProjection) {
  StimulusOptions o = clean_approach();
  o.kind = Kind::translate;
  o.distance = 2.0;
  o.speed = 1.0;
  const Stimulus stimulus(o);
  // It starts just outside the left edge and has left the view on the last frame.
  const double edge = 2.0 * std::tan(35.0 * kPi / 180.0) + 0.25;
  EXPECT_NEAR(stimulus.truth(0).lateral_m, -edge, 1e-12);
  EXPECT_EQ(stimulus.frames(), static_cast<int>(std::ceil(2.0 * edge * 30.0)) + 1);
  std::vector<std::uint8_t> frame;
  for (int k : {40, 50, 60}) {
    stimulus.render(k, frame);
    double sum = 0.0;
    double moment = 0.0;
    for (int x = 0; x < 99; ++x) {
      const double c = coverage(frame[36 * 99 + x], o);
      sum += c;
      moment += c * (x + 0.5 - 49.5);
    }
    const FrameTruth truth = stimulus.truth(k);
    EXPECT_NEAR(truth.distance_m, 2.0, 1e-12);
    const double centre = focal_px(o.camera) * truth.lateral_m / 2.0;
    if (std::fabs(centre) + focal_px(o.camera) * 0.125 < 49.0) {  // fully in view
      EXPECT_NEAR(moment / sum, centre, 0.1) << "frame " << k;
      EXPECT_NEAR(sum, 2.0 * focal_px(o.camera) * 0.25 / 2.0, 0.3);
    }
  }
}

TEST(Geometry, RecedingObjectShrinks) {
  StimulusOptions o = clean_approach();
  o.kind = Kind::recede;
  o.distance = 0.5;
  const Stimulus stimulus(o);
  EXPECT_EQ(stimulus.contact_frame(), -1);
  EXPECT_EQ(stimulus.frames(), 60);
  double previous = 181.0;
  for (int f = 0; f < stimulus.frames(); ++f) {
    const double angle = stimulus.truth(f).angular_size_deg;
    EXPECT_LT(angle, previous);
    previous = angle;
  }
  EXPECT_NEAR(stimulus.truth(30).distance_m, 1.5, 1e-12);
}

}  // namespace
}  // namespace lgmd::stimulus
