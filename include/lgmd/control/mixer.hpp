// The motor mixer of an X-configuration quadcopter, with saturation handling.
#pragma once

#include <array>

namespace lgmd::control {

/// Motor order and geometry (body frame FLU: x forward, y left, z up; seen from above):
///   motor 0 front-right, spins CCW;  motor 1 rear-left, CCW;
///   motor 2 front-left,  spins CW;   motor 3 rear-right, CW.
/// A CW rotor's drag torque turns the body CCW (+z yaw). Each motor command is a fraction of the
/// motor's maximum thrust, in [0, 1].
inline constexpr int kMotorCount = 4;
using MotorCommands = std::array<float, kMotorCount>;

/// Normalised demands: roll, pitch, yaw in [-1, 1] (a per-motor thrust fraction each motor adds or
/// removes), thrust in [0, 1] (the mean motor command).
struct MixerInput {
  float roll = 0.0f;   ///< + rolls right side down (torque about +x)
  float pitch = 0.0f;  ///< + pitches nose down (torque about +y)
  float yaw = 0.0f;    ///< + yaws left, CCW seen from above (torque about +z)
  float thrust = 0.0f;
};

/// What the mixer had to give up to stay in [0, 1].
struct MixerResult {
  MotorCommands motors{};
  bool saturated = false;       ///< the output differs from the unconstrained mix
  float attitude_scale = 1.0f;  ///< factor applied to roll/pitch (1 = none)
  float yaw_scale = 1.0f;       ///< factor applied to yaw (1 = none)
};

/// m0 = T - r - p - y, m1 = T + r + p - y, m2 = T + r - p + y, m3 = T - r + p + y, then, when a motor
/// leaves [0, 1]: yaw is reduced first (it matters least for staying upright), then roll/pitch are scaled,
/// and finally thrust is shifted so that the motors fit (attitude authority has priority over thrust).
MixerResult mix(const MixerInput& input);

}  // namespace lgmd::control
