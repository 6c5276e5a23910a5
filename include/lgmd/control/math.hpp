// Small float vector and quaternion types for flight control (no allocation, no dependencies).
#pragma once

#include <cmath>

namespace lgmd::control {

struct Vec3f {
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
  friend Vec3f operator+(Vec3f a, Vec3f b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3f operator-(Vec3f a, Vec3f b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3f operator*(float s, Vec3f a) { return {s * a.x, s * a.y, s * a.z}; }
};

inline float dot(Vec3f a, Vec3f b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3f cross(Vec3f a, Vec3f b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float norm(Vec3f a) {
  return std::sqrt(dot(a, a));
}

/// Unit quaternion w + xi + yj + zk rotating body vectors into the world frame.
struct Quatf {
  float w = 1.0f;
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
};

inline Quatf operator*(Quatf a, Quatf b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

inline Quatf normalized(Quatf q) {
  const float n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return n > 0.0f ? Quatf{q.w / n, q.x / n, q.y / n, q.z / n} : Quatf{};
}

/// World-frame vector v expressed in the body frame (R^T v).
inline Vec3f rotate_inverse(Quatf q, Vec3f v) {
  const Vec3f u{-q.x, -q.y, -q.z};
  const Vec3f t = 2.0f * cross(u, v);
  return v + q.w * t + cross(u, t);
}

/// Roll, pitch, yaw (ZYX Tait-Bryan, radians) of q.
struct Euler {
  float roll = 0.0f;
  float pitch = 0.0f;
  float yaw = 0.0f;
};

inline Euler to_euler(Quatf q) {
  const float sinp = 2.0f * (q.w * q.y - q.z * q.x);
  return {std::atan2(2.0f * (q.w * q.x + q.y * q.z), 1.0f - 2.0f * (q.x * q.x + q.y * q.y)),
          std::asin(sinp > 1.0f ? 1.0f : (sinp < -1.0f ? -1.0f : sinp)),
          std::atan2(2.0f * (q.w * q.z + q.x * q.y), 1.0f - 2.0f * (q.y * q.y + q.z * q.z))};
}

inline Quatf from_euler(Euler e) {
  const float cr = std::cos(0.5f * e.roll), sr = std::sin(0.5f * e.roll);
  const float cp = std::cos(0.5f * e.pitch), sp = std::sin(0.5f * e.pitch);
  const float cy = std::cos(0.5f * e.yaw), sy = std::sin(0.5f * e.yaw);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

inline constexpr float kPi = 3.14159265358979f;

/// a wrapped into (-pi, pi].
inline float wrap_pi(float a) {
  while (a > kPi) a -= 2.0f * kPi;
  while (a <= -kPi) a += 2.0f * kPi;
  return a;
}

inline float clampf(float v, float lo, float hi) {
  return v < lo ? lo : (v > hi ? hi : v);
}

}  // namespace lgmd::control
