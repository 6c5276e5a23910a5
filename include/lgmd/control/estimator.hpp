// Attitude, height and optic-flow position estimation from the flight controller's sensors.
#pragma once

#include "lgmd/control/math.hpp"

namespace lgmd::control {

/// A complementary filter (Mahony, proportional only): integrates the gyro and pulls roll and pitch
/// towards the accelerometer's gravity direction. Yaw is gyro-only (no magnetometer indoors), so it
/// drifts with the gyro bias, as on the paper's vehicle.
class AttitudeEstimator {
 public:
  void reset(Quatf q) { q_ = q; }
  /// gyro in rad/s (body), accel in m/s^2 (body specific force), dt in s.
  void update(Vec3f gyro, Vec3f accel, float accel_gain, float dt);
  [[nodiscard]] Quatf attitude() const { return q_; }

 private:
  Quatf q_{};
};

/// Horizontal position by integrating optic-flow velocity, and height from the sonar.
/// The flow sensor gives the ground's angular rate seen from the body (rad/s, body x/y, rotation
/// already compensated); times the height it is the body-frame velocity.
struct PositionEstimate {
  float x = 0.0f;  ///< world x, m (integrated)
  float y = 0.0f;
  float vx = 0.0f;  ///< world velocity from flow, m/s
  float vy = 0.0f;
  float height = 0.0f;  ///< above the floor, from the sonar, m
  bool height_valid = false;
};

class PositionEstimator {
 public:
  void reset(float x, float y);
  /// A sonar range (m, along body -z) with the current tilt: height = range * cos(roll) * cos(pitch).
  void sonar(float range_m, const Euler& attitude);
  /// A flow sample (rad/s, body x and y) `dt` s after the previous one; rotated into the world by yaw.
  void flow(float flow_x, float flow_y, const Euler& attitude, float dt);
  [[nodiscard]] const PositionEstimate& estimate() const { return est_; }

 private:
  PositionEstimate est_{};
};

}  // namespace lgmd::control
