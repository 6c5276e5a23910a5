// Optic-flow position/velocity control and sonar altitude hold -> attitude setpoint.
#pragma once

#include "lgmd/control/attitude_controller.hpp"
#include "lgmd/control/control_params.hpp"
#include "lgmd/control/estimator.hpp"

namespace lgmd::control {

/// Where the vehicle should be: world x/y (m), velocity feed-forward (m/s), height (m), yaw (rad).
struct PositionSetpoint {
  float x = 0.0f;
  float y = 0.0f;
  float vx = 0.0f;
  float vy = 0.0f;
  float height = 0.0f;
  float yaw = 0.0f;
};

/// The pilot's sticks: angles (rad) added to the flow loop's output, as in the paper.
struct RemoteControl {
  float roll = 0.0f;
  float pitch = 0.0f;
};

class PositionController {
 public:
  void configure(const ControlParams& params);
  void reset();
  /// position error -> velocity setpoint -> velocity PID (flow) -> acceleration -> tilt angles;
  /// expected angle = RC input + flow PID output. Height -> altitude PID -> thrust.
  AttitudeSetpoint update(const PositionSetpoint& sp, const PositionEstimate& est, const Euler& attitude,
                          const RemoteControl& rc, float dt);

 private:
  ControlParams p_{};
  Pid vel_x_, vel_y_, alt_;
};

}  // namespace lgmd::control
