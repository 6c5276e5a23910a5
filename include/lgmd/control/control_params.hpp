// Every tunable of the flight controller, registered once (name, unit, range) for logging and tuning.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "lgmd/core/error.hpp"

namespace lgmd::control {

/// All tunables. Units: SI (m, s, rad, N, kg). Defaults fly the simulator's 33 cm, 1 kg quad.
struct ControlParams {
  // Loop rates: the rate loop runs every tick; the others every Nth tick (must divide evenly).
  float rate_loop_hz = 500.0f;
  float angle_loop_hz = 100.0f;
  float position_loop_hz = 50.0f;
  // Vehicle model, used to turn angular accelerations and thrust into mixer units.
  float mass_kg = 1.0f;
  float arm_m = 0.165f;               ///< motor distance from the centre
  float max_motor_thrust_n = 6.13f;   ///< per motor, at full command
  float yaw_moment_ratio_m = 0.016f;  ///< rotor drag torque per newton of thrust (kQ / kT)
  float inertia_xx = 0.0095f;
  float inertia_yy = 0.0095f;
  float inertia_zz = 0.0186f;
  // Attitude estimator (complementary filter): accelerometer correction gain.
  float att_accel_gain = 0.5f;
  // Angle loop (outer): angle error -> rate setpoint.
  float angle_kp = 7.0f;
  float yaw_angle_kp = 3.0f;
  float max_rate_rad_s = 3.5f;
  float max_yaw_rate_rad_s = 1.5f;
  // Rate loop (inner): rate error -> angular acceleration.
  float rate_kp = 18.0f;
  float rate_ki = 10.0f;
  float rate_kd = 0.25f;
  float rate_i_limit = 5.0f;
  float rate_d_cutoff_hz = 40.0f;
  float yaw_rate_kp = 8.0f;
  float yaw_rate_ki = 2.0f;
  // Optic-flow velocity and integrated position (expected angle = RC input + flow PID output).
  float pos_kp = 1.2f;
  float max_speed_m_s = 2.0f;
  float vel_kp = 2.5f;
  float vel_ki = 0.6f;
  float vel_kd = 0.05f;
  float vel_i_limit = 1.5f;
  float vel_d_cutoff_hz = 5.0f;
  float max_tilt_rad = 0.35f;
  // Altitude hold from the sonar.
  float alt_kp = 6.0f;
  float alt_ki = 2.0f;
  float alt_kd = 3.5f;
  float alt_i_limit = 2.0f;
  float alt_d_cutoff_hz = 5.0f;
  float max_climb_accel = 4.0f;
  // Task scheduler (the paper's Fig. 4).
  float cruise_speed_m_s = 1.0f;
  float cruise_altitude_m = 1.0f;
  float takeoff_settle_s = 1.5f;
  float avoid_distance_m = 1.0f;  ///< sideways shift of an avoid
  float avoid_side = 1.0f;        ///< +1 shifts left, -1 right
  float avoid_tolerance_m = 0.15f;
  float avoid_timeout_s = 6.0f;
  float slowdown_speed_m_s = 0.2f;
  float slowdown_time_s = 2.0f;
  float goal_tolerance_m = 0.2f;
  float turn_hover_s = 2.5f;       ///< hover (and turn round) at the destination before the way back
  float round_trip = 1.0f;         ///< 1: fly back to the start after the destination; 0: land there
  float carrot_lead_m = 0.6f;      ///< how far the cruise setpoint may run ahead of the vehicle
  float cruise_accel_m_s2 = 0.6f;  ///< the cruise setpoint's speed changes at most this fast (gentle pitch)
  float command_holdoff_s = 0.5f;  ///< LGMD commands are ignored this long after entering cruise
};

/// One registered tunable.
struct ControlParamInfo {
  const char* name;
  const char* description;  ///< one line, with units
  float min;
  float max;
  float ControlParams::*member;
};

/// All tunables in a fixed order (append only: the index may be used on a link).
std::span<const ControlParamInfo> control_param_table();

/// The entry named `name`, or nullptr.
const ControlParamInfo* find_control_param(std::string_view name);

/// Sets one tunable after a range check; on error `params` is unchanged.
Expected<bool> set_control_param(ControlParams& params, std::string_view name, float value);

/// Checks every range and that the loop rates divide evenly (rate >= 4x angle >= position).
Expected<bool> validate(const ControlParams& params);

}  // namespace lgmd::control
