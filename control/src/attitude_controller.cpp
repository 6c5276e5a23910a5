#include "lgmd/control/attitude_controller.hpp"

namespace lgmd::control {

namespace {

// Angular-acceleration limit of the rate loop's output, rad/s^2: far beyond what the motors give,
// so the mixer's saturation handling, not this clamp, decides what is possible.
constexpr float kMaxAngularAccel = 400.0f;

PidConfig rate_config(float kp, float ki, float kd, float i_limit, float cutoff) {
  return PidConfig{kp, ki, kd, i_limit, -kMaxAngularAccel, kMaxAngularAccel, cutoff};
}

}  // namespace

void AttitudeController::configure(const ControlParams& params) {
  p_ = params;
  roll_rate_.configure(rate_config(p_.rate_kp, p_.rate_ki, p_.rate_kd, p_.rate_i_limit, p_.rate_d_cutoff_hz));
  pitch_rate_.configure(rate_config(p_.rate_kp, p_.rate_ki, p_.rate_kd, p_.rate_i_limit, p_.rate_d_cutoff_hz));
  yaw_rate_.configure(rate_config(p_.yaw_rate_kp, p_.yaw_rate_ki, 0.0f, p_.rate_i_limit, 0.0f));
}

void AttitudeController::reset() {
  roll_rate_.reset();
  pitch_rate_.reset();
  yaw_rate_.reset();
  rate_sp_ = Vec3f{};
  thrust_n_ = 0.0f;
}

void AttitudeController::update_angle(const AttitudeSetpoint& sp, const Euler& att) {
  rate_sp_.x = clampf(p_.angle_kp * (sp.roll - att.roll), -p_.max_rate_rad_s, p_.max_rate_rad_s);
  rate_sp_.y = clampf(p_.angle_kp * (sp.pitch - att.pitch), -p_.max_rate_rad_s, p_.max_rate_rad_s);
  rate_sp_.z = clampf(p_.yaw_angle_kp * wrap_pi(sp.yaw - att.yaw), -p_.max_yaw_rate_rad_s, p_.max_yaw_rate_rad_s);
  thrust_n_ = sp.thrust_n;
}

MixerResult AttitudeController::update_rate(Vec3f gyro, float dt) {
  const float ax = roll_rate_.update(rate_sp_.x, gyro.x, dt);
  const float ay = pitch_rate_.update(rate_sp_.y, gyro.y, dt);
  const float az = yaw_rate_.update(rate_sp_.z, gyro.z, dt);
  // torque = J * alpha; per-motor thrust fractions from the X geometry (lever arm = arm / sqrt 2).
  const float lever = p_.arm_m * 0.70710678f;
  const float f4 = 4.0f * p_.max_motor_thrust_n;
  MixerInput in;
  in.roll = p_.inertia_xx * ax / (f4 * lever);
  in.pitch = p_.inertia_yy * ay / (f4 * lever);
  in.yaw = p_.inertia_zz * az / (f4 * p_.yaw_moment_ratio_m);
  in.thrust = thrust_n_ / f4;
  return mix(in);
}

}  // namespace lgmd::control
