// The simulator's double-precision vectors, quaternions and Euler angles (lgmd/math/vec.hpp with
// T = double; world frame ENU-like: x, y level, z up).
#pragma once

#include "lgmd/math/vec.hpp"

namespace lgmd::sim {

using Vec3 = math::Vec3<double>;
using Quat = math::Quat<double>;
using Euler = math::Euler<double>;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kGravity = 9.81;

}  // namespace lgmd::sim
