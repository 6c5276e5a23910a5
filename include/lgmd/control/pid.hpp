// A PID controller for flight control, in the style of PX4's src/lib/pid: float math, no allocation.
#pragma once

namespace lgmd::control {

/// Gains and limits of one PID. All values are in the units of the loop that uses it.
struct PidConfig {
  float kp = 0.0f;
  float ki = 0.0f;
  float kd = 0.0f;
  float integral_limit = 0.0f;  ///< |ki * integral| is clamped to this (anti-windup); 0 disables the I term
  float output_min = -1e30f;
  float output_max = 1e30f;
  float d_cutoff_hz = 0.0f;  ///< first-order low-pass on the derivative; 0 = unfiltered
};

/// u = kp*e + ki*integral(e) - kd * d(measurement)/dt, with the derivative taken on the measurement (so a
/// setpoint step gives no derivative kick) and low-pass filtered (sensor noise would dominate it otherwise).
/// The integrator is clamped, and it stops growing in the direction that would deepen output saturation.
class Pid {
 public:
  Pid() = default;
  explicit Pid(const PidConfig& config) : config_(config) {}

  /// Replaces gains and limits; the state is kept (live tuning), the integral re-clamped.
  void configure(const PidConfig& config);
  [[nodiscard]] const PidConfig& config() const { return config_; }

  /// One update `dt` seconds after the previous one; dt <= 0 returns the last output unchanged.
  float update(float setpoint, float measurement, float dt);

  /// Forgets the integral, the derivative filter and the previous measurement.
  void reset();

  /// The integrator's contribution (ki * integral of the error), for logging.
  [[nodiscard]] float integral_term() const { return integral_; }
  [[nodiscard]] float output() const { return output_; }

 private:
  PidConfig config_{};
  float integral_ = 0.0f;  ///< ki * integral(e), clamped to +-integral_limit
  float derivative_ = 0.0f;
  float last_measurement_ = 0.0f;
  float output_ = 0.0f;
  bool primed_ = false;  ///< a previous measurement exists
};

}  // namespace lgmd::control
