// The X-quad mixer against hand-computed motor commands, and its saturation handling.
#include "lgmd/control/mixer.hpp"

#include <gtest/gtest.h>

namespace lgmd::control {
namespace {

void expect_motors(const MixerResult& r, float m0, float m1, float m2, float m3) {
  EXPECT_NEAR(r.motors[0], m0, 1e-6f);
  EXPECT_NEAR(r.motors[1], m1, 1e-6f);
  EXPECT_NEAR(r.motors[2], m2, 1e-6f);
  EXPECT_NEAR(r.motors[3], m3, 1e-6f);
}

TEST(Mixer, ThrustOnlyDrivesAllMotorsEqually) {
  const MixerResult r = mix(MixerInput{0.0f, 0.0f, 0.0f, 0.6f});
  expect_motors(r, 0.6f, 0.6f, 0.6f, 0.6f);
  EXPECT_FALSE(r.saturated);
}

TEST(Mixer, RollRaisesTheLeftMotors) {
  // Motors 1 (rear-left) and 2 (front-left) are on +y: +roll torque about +x.
  expect_motors(mix(MixerInput{0.1f, 0.0f, 0.0f, 0.5f}), 0.4f, 0.6f, 0.6f, 0.4f);
}

TEST(Mixer, PitchRaisesTheRearMotors) {
  // Motors 1 (rear-left) and 3 (rear-right) are on -x: nose-down torque about +y.
  expect_motors(mix(MixerInput{0.0f, 0.1f, 0.0f, 0.5f}), 0.4f, 0.6f, 0.4f, 0.6f);
}

TEST(Mixer, YawRaisesTheClockwiseMotors) {
  // Motors 2 and 3 spin CW; their drag torque turns the body CCW (+z).
  expect_motors(mix(MixerInput{0.0f, 0.0f, 0.1f, 0.5f}), 0.4f, 0.4f, 0.6f, 0.6f);
}

TEST(Mixer, CombinedDemandsAdd) {
  // m0 = .5-.1-.05-.02, m1 = .5+.1+.05-.02, m2 = .5+.1-.05+.02, m3 = .5-.1+.05+.02
  expect_motors(mix(MixerInput{0.1f, 0.05f, 0.02f, 0.5f}), 0.33f, 0.63f, 0.57f, 0.47f);
}

TEST(Mixer, ThrustIsShiftedDownToKeepAttitudeAuthority) {
  const MixerResult r = mix(MixerInput{0.1f, 0.0f, 0.0f, 0.95f});
  expect_motors(r, 0.8f, 1.0f, 1.0f, 0.8f);  // thrust lowered to 0.9
  EXPECT_TRUE(r.saturated);
}

TEST(Mixer, ThrustIsShiftedUpNearIdle) {
  expect_motors(mix(MixerInput{0.0f, 0.2f, 0.0f, 0.1f}), 0.0f, 0.4f, 0.0f, 0.4f);  // thrust raised to 0.2
}

TEST(Mixer, OversizedRollAndPitchAreScaledAndYawDropped) {
  const MixerResult r = mix(MixerInput{0.8f, 0.0f, 0.3f, 0.5f});
  EXPECT_NEAR(r.attitude_scale, 1.0f / 1.6f, 1e-6f);
  EXPECT_FLOAT_EQ(r.yaw_scale, 0.0f);
  expect_motors(r, 0.0f, 1.0f, 1.0f, 0.0f);
}

TEST(Mixer, YawIsReducedFirstWhenItDoesNotFit) {
  // Roll span 0.8 leaves 0.2 for yaw's span 0.6: yaw scaled by 1/3 to 0.1.
  const MixerResult r = mix(MixerInput{0.4f, 0.0f, 0.3f, 0.5f});
  EXPECT_NEAR(r.yaw_scale, 1.0f / 3.0f, 1e-6f);
  EXPECT_FLOAT_EQ(r.attitude_scale, 1.0f);
  expect_motors(r, 0.0f, 0.8f, 1.0f, 0.2f);
  EXPECT_TRUE(r.saturated);
}

TEST(Mixer, OutputsStayInRangeForAnyInput) {
  for (float roll = -2.0f; roll <= 2.0f; roll += 0.25f) {
    for (float yaw = -1.0f; yaw <= 1.0f; yaw += 0.25f) {
      for (float thrust = -0.5f; thrust <= 1.5f; thrust += 0.25f) {
        const MixerResult r = mix(MixerInput{roll, -0.5f * roll, yaw, thrust});
        for (float m : r.motors) {
          EXPECT_GE(m, 0.0f);
          EXPECT_LE(m, 1.0f);
        }
        // The sign of the roll torque (left minus right) is kept.
        const float torque = r.motors[1] + r.motors[2] - r.motors[0] - r.motors[3];
        if (roll > 0.0f) {
          EXPECT_GT(torque, 0.0f);
        }
        if (roll < 0.0f) {
          EXPECT_LT(torque, 0.0f);
        }
      }
    }
  }
}

}  // namespace
}  // namespace lgmd::control
