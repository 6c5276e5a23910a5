#include "lgmd/control/pid.hpp"

#include "lgmd/control/math.hpp"

namespace lgmd::control {

void Pid::configure(const PidConfig& config) {
  config_ = config;
  integral_ = clampf(integral_, -config_.integral_limit, config_.integral_limit);
}

void Pid::reset() {
  integral_ = 0.0f;
  derivative_ = 0.0f;
  last_measurement_ = 0.0f;
  output_ = 0.0f;
  primed_ = false;
}

float Pid::update(float setpoint, float measurement, float dt) {
  if (!(dt > 0.0f)) {
    return output_;
  }
  const float error = setpoint - measurement;

  // Derivative on the measurement: d(error)/dt = -d(measurement)/dt for a constant setpoint, and a
  // setpoint step does not kick the output. The first update has no previous measurement.
  if (primed_) {
    const float raw = (measurement - last_measurement_) / dt;
    if (config_.d_cutoff_hz > 0.0f) {
      const float rc = 1.0f / (2.0f * kPi * config_.d_cutoff_hz);
      const float alpha = dt / (rc + dt);
      derivative_ += alpha * (raw - derivative_);
    } else {
      derivative_ = raw;
    }
  }
  last_measurement_ = measurement;
  primed_ = true;

  const float unsaturated_pd = config_.kp * error - config_.kd * derivative_;
  const float candidate = integral_ + config_.ki * error * dt;
  const float trial = unsaturated_pd + candidate;
  // Anti-windup: clamp the integral, and do not let it grow further into a saturated output.
  const bool pushes_high = trial > config_.output_max && config_.ki * error > 0.0f;
  const bool pushes_low = trial < config_.output_min && config_.ki * error < 0.0f;
  if (!pushes_high && !pushes_low) {
    integral_ = clampf(candidate, -config_.integral_limit, config_.integral_limit);
  }
  output_ = clampf(unsaturated_pd + integral_, config_.output_min, config_.output_max);
  return output_;
}

}  // namespace lgmd::control
