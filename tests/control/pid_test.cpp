// PID: step response on a first-order plant, derivative on measurement, output limits, anti-windup, reset.
#include "lgmd/control/pid.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lgmd::control {
namespace {

// Plant x' = (u - x) / tau, Euler-integrated at dt; returns x after `steps` steps from x0.
struct FirstOrderPlant {
  float tau = 0.5f;
  float x = 0.0f;
  void step(float u, float dt) { x += dt * (u - x) / tau; }
};

TEST(Pid, ProportionalOnlyLeavesTheHandComputedSteadyStateError) {
  // x_ss = kp / (1 + kp) * r for this plant: kp = 4, r = 1 -> 0.8.
  Pid pid(PidConfig{4.0f, 0.0f, 0.0f, 0.0f, -100.0f, 100.0f, 0.0f});
  FirstOrderPlant plant;
  for (int k = 0; k < 5000; ++k) plant.step(pid.update(1.0f, plant.x, 0.002f), 0.002f);
  EXPECT_NEAR(plant.x, 0.8f, 1e-3f);
}

TEST(Pid, IntegralRemovesTheSteadyStateErrorWithoutLargeOvershoot) {
  Pid pid(PidConfig{4.0f, 4.0f, 0.0f, 10.0f, -100.0f, 100.0f, 0.0f});
  FirstOrderPlant plant;
  float peak = 0.0f;
  float t_90 = -1.0f;
  for (int k = 0; k < 5000; ++k) {
    plant.step(pid.update(1.0f, plant.x, 0.002f), 0.002f);
    peak = std::fmax(peak, plant.x);
    if (t_90 < 0.0f && plant.x >= 0.9f) t_90 = static_cast<float>(k) * 0.002f;
  }
  EXPECT_NEAR(plant.x, 1.0f, 1e-3f);
  EXPECT_LT(peak, 1.1f);  // a well-damped PI loop (closed-loop poles are real here)
  EXPECT_GT(t_90, 0.1f);
  EXPECT_LT(t_90, 1.0f);
}

TEST(Pid, ProportionalTermIsExact) {
  Pid pid(PidConfig{2.5f, 0.0f, 0.0f, 0.0f, -100.0f, 100.0f, 0.0f});
  EXPECT_FLOAT_EQ(pid.update(3.0f, 1.0f, 0.01f), 5.0f);
}

TEST(Pid, IntegralAccumulatesKiTimesErrorTimesDt) {
  Pid pid(PidConfig{0.0f, 2.0f, 0.0f, 100.0f, -100.0f, 100.0f, 0.0f});
  float u = 0.0f;
  for (int k = 0; k < 10; ++k) u = pid.update(1.0f, 0.0f, 0.1f);
  EXPECT_NEAR(u, 2.0f, 1e-5f);  // 10 steps * 2 * 1 * 0.1
}

TEST(Pid, DerivativeActsOnTheMeasurementSoASetpointStepGivesNoKick) {
  Pid pid(PidConfig{0.0f, 0.0f, 1.0f, 0.0f, -100.0f, 100.0f, 0.0f});
  pid.update(0.0f, 0.0f, 0.01f);
  EXPECT_FLOAT_EQ(pid.update(10.0f, 0.0f, 0.01f), 0.0f);
  // The measurement rising by 0.01 in 0.01 s: derivative 1, output -kd * 1.
  EXPECT_NEAR(pid.update(10.0f, 0.01f, 0.01f), -1.0f, 1e-4f);
}

TEST(Pid, DerivativeLowPassConvergesToTheSlopeAndDampsNoise) {
  Pid filtered(PidConfig{0.0f, 0.0f, 1.0f, 0.0f, -1e6f, 1e6f, 5.0f});
  Pid raw(PidConfig{0.0f, 0.0f, 1.0f, 0.0f, -1e6f, 1e6f, 0.0f});
  // A ramp of slope 2 with an alternating +-0.01 ripple.
  float max_raw = 0.0f, max_filtered_late = 0.0f, out_f = 0.0f;
  for (int k = 0; k < 2000; ++k) {
    const float m = 2.0f * static_cast<float>(k) * 0.001f + ((k % 2) != 0 ? 0.01f : -0.01f);
    out_f = filtered.update(0.0f, m, 0.001f);
    const float out_r = raw.update(0.0f, m, 0.001f);
    if (k > 1000) {
      max_raw = std::fmax(max_raw, std::fabs(out_r + 2.0f));
      max_filtered_late = std::fmax(max_filtered_late, std::fabs(out_f + 2.0f));
    }
  }
  EXPECT_NEAR(out_f, -2.0f, 1.0f);  // the slope, within the attenuated ripple
  EXPECT_GT(max_raw, 15.0f);        // unfiltered: +-20 of ripple derivative
  EXPECT_LT(max_filtered_late, 0.8f * max_raw / 10.0f);
}

TEST(Pid, OutputIsClampedToItsLimits) {
  Pid pid(PidConfig{100.0f, 0.0f, 0.0f, 0.0f, -1.0f, 2.0f, 0.0f});
  EXPECT_FLOAT_EQ(pid.update(1.0f, 0.0f, 0.01f), 2.0f);
  EXPECT_FLOAT_EQ(pid.update(-1.0f, 0.0f, 0.01f), -1.0f);
}

TEST(Pid, IntegratorIsClampedUnderSustainedError) {
  Pid pid(PidConfig{0.0f, 10.0f, 0.0f, 0.5f, -100.0f, 100.0f, 0.0f});
  for (int k = 0; k < 1000; ++k) pid.update(1.0f, 0.0f, 0.01f);
  EXPECT_FLOAT_EQ(pid.integral_term(), 0.5f);
}

// Windup: the plant is held at 0 for 5 s (the actuator saturates), then released. A naive PI (written out
// here) integrates the whole time and overshoots far; the clamped, conditionally integrating PID does not.
constexpr float kKp = 1.0f, kKi = 5.0f, kUMax = 1.5f, kDt = 0.001f;

template <typename Controller>
float overshoot_after_hold(Controller&& control, float* final_x) {
  FirstOrderPlant plant;
  float peak = 0.0f;
  for (int k = 0; k < 10000; ++k) {
    const float u = control(plant.x);
    if (k < 5000) {
      plant.x = 0.0f;  // held
    } else {
      plant.step(u, kDt);
      peak = std::fmax(peak, plant.x);
    }
  }
  *final_x = plant.x;
  return peak - 1.0f;
}

TEST(Pid, AntiWindupLimitsOvershootAfterSaturation) {
  float naive_integral = 0.0f, naive_final = 0.0f, final_x = 0.0f;
  const float naive = overshoot_after_hold(
      [&](float x) {
        naive_integral += kKi * (1.0f - x) * kDt;
        const float u = kKp * (1.0f - x) + naive_integral;
        return u > kUMax ? kUMax : (u < -kUMax ? -kUMax : u);
      },
      &naive_final);
  Pid pid(PidConfig{kKp, kKi, 0.0f, 1.2f, -kUMax, kUMax, 0.0f});
  const float ours = overshoot_after_hold([&](float x) { return pid.update(1.0f, x, kDt); }, &final_x);
  EXPECT_GT(naive, 0.3f);
  EXPECT_LT(ours, 0.1f);
  EXPECT_NEAR(final_x, 1.0f, 0.02f);  // settled 5 s after the release
  EXPECT_GT(naive_final, 1.2f);       // the naive loop is still unwinding its integral
}

TEST(Pid, IntegralStopsWhereTheOutputSaturates) {
  // P = 1 of the 1.5 limit: the integral grows to 0.5 and no further.
  Pid pid(PidConfig{kKp, kKi, 0.0f, 1.2f, -kUMax, kUMax, 0.0f});
  for (int k = 0; k < 5000; ++k) pid.update(1.0f, 0.0f, kDt);
  EXPECT_NEAR(pid.integral_term(), 0.5f, 0.01f);
}

TEST(Pid, ConditionalIntegrationStopsGrowthWhileSaturated) {
  // kp alone saturates the output: the integral must not grow at all.
  Pid pid(PidConfig{10.0f, 1.0f, 0.0f, 100.0f, -1.0f, 1.0f, 0.0f});
  for (int k = 0; k < 1000; ++k) pid.update(1.0f, 0.0f, 0.01f);
  EXPECT_FLOAT_EQ(pid.integral_term(), 0.0f);
}

TEST(Pid, ResetForgetsTheState) {
  Pid pid(PidConfig{1.0f, 1.0f, 1.0f, 10.0f, -100.0f, 100.0f, 10.0f});
  for (int k = 0; k < 100; ++k) pid.update(1.0f, static_cast<float>(k) * 0.01f, 0.01f);
  pid.reset();
  EXPECT_FLOAT_EQ(pid.integral_term(), 0.0f);
  // First update after reset: no derivative (no previous measurement), integral = ki*e*dt.
  EXPECT_NEAR(pid.update(1.0f, 0.5f, 0.01f), 0.5f + 0.005f, 1e-6f);
}

TEST(Pid, NonPositiveDtKeepsTheLastOutput) {
  Pid pid(PidConfig{1.0f, 0.0f, 0.0f, 0.0f, -100.0f, 100.0f, 0.0f});
  const float u = pid.update(2.0f, 0.0f, 0.01f);
  EXPECT_FLOAT_EQ(pid.update(5.0f, 0.0f, 0.0f), u);
}

}  // namespace
}  // namespace lgmd::control
