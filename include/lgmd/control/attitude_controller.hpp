// Cascaded attitude control: angle loop (outer, slow) -> angular-rate loop (inner, fast) -> mixer.
#pragma once

#include "lgmd/control/control_params.hpp"
#include "lgmd/control/math.hpp"
#include "lgmd/control/mixer.hpp"
#include "lgmd/control/pid.hpp"

namespace lgmd::control {

/// Attitude setpoint: roll, pitch, yaw in rad and the total thrust in N.
struct AttitudeSetpoint {
  float roll = 0.0f;
  float pitch = 0.0f;
  float yaw = 0.0f;
  float thrust_n = 0.0f;
};

class AttitudeController {
 public:
  void configure(const ControlParams& params);
  void reset();
  /// Angle loop: angle error -> body-rate setpoint (P with limits). Call at angle_loop_hz.
  void update_angle(const AttitudeSetpoint& sp, const Euler& attitude);
  /// Rate loop: rate error -> angular acceleration -> torque -> mixer. Call at rate_loop_hz.
  MixerResult update_rate(Vec3f gyro, float dt);
  [[nodiscard]] Vec3f rate_setpoint() const { return rate_sp_; }

 private:
  ControlParams p_{};
  Pid roll_rate_, pitch_rate_, yaw_rate_;
  Vec3f rate_sp_{};
  float thrust_n_ = 0.0f;
};

}  // namespace lgmd::control
