#include "lgmd/control/mixer.hpp"

#include <cmath>

#include "lgmd/control/math.hpp"

namespace lgmd::control {

namespace {

// Per-motor signs of roll, pitch and yaw (see mixer.hpp for the layout).
constexpr float kRoll[kMotorCount] = {-1.0f, 1.0f, 1.0f, -1.0f};
constexpr float kPitch[kMotorCount] = {-1.0f, 1.0f, -1.0f, 1.0f};
constexpr float kYaw[kMotorCount] = {-1.0f, -1.0f, 1.0f, 1.0f};

void span_of(const float* v, float& lo, float& hi) {
  lo = v[0];
  hi = v[0];
  for (int i = 1; i < kMotorCount; ++i) {
    lo = v[i] < lo ? v[i] : lo;
    hi = v[i] > hi ? v[i] : hi;
  }
}

}  // namespace

MixerResult mix(const MixerInput& in) {
  MixerResult out;
  const float thrust = clampf(in.thrust, 0.0f, 1.0f);
  float rp[kMotorCount];
  float yw[kMotorCount];
  for (int i = 0; i < kMotorCount; ++i) {
    rp[i] = kRoll[i] * in.roll + kPitch[i] * in.pitch;
    yw[i] = kYaw[i] * in.yaw;
  }
  float lo = 0.0f, hi = 0.0f;
  span_of(rp, lo, hi);
  // Roll and pitch alone wider than the motors' range: scale them to fit, drop yaw.
  if (hi - lo > 1.0f) {
    out.attitude_scale = 1.0f / (hi - lo);
    out.yaw_scale = 0.0f;
  } else {
    // Yaw gets what range is left after roll and pitch.
    float sum[kMotorCount];
    for (int i = 0; i < kMotorCount; ++i) sum[i] = rp[i] + yw[i];
    float slo = 0.0f, shi = 0.0f;
    span_of(sum, slo, shi);
    if (shi - slo > 1.0f) {
      const float room = 1.0f - (hi - lo);
      const float yaw_span = 2.0f * std::fabs(in.yaw);
      out.yaw_scale = yaw_span > room ? room / yaw_span : 1.0f;
    }
  }
  float m[kMotorCount];
  for (int i = 0; i < kMotorCount; ++i) m[i] = out.attitude_scale * rp[i] + out.yaw_scale * yw[i];
  span_of(m, lo, hi);
  // Shift thrust so that the motors fit in [0, 1]; attitude authority wins over thrust.
  float t = thrust;
  if (t + hi > 1.0f) t = 1.0f - hi;
  if (t + lo < 0.0f) t = -lo;
  for (int i = 0; i < kMotorCount; ++i) {
    const float v = clampf(t + m[i], 0.0f, 1.0f);
    out.motors[i] = v;
    const float raw = thrust + kRoll[i] * in.roll + kPitch[i] * in.pitch + kYaw[i] * in.yaw;
    if (std::fabs(raw - v) > 1e-6f) out.saturated = true;
  }
  return out;
}

}  // namespace lgmd::control
