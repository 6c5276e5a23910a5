#include "lgmd/stimulus/camera.hpp"

#include <cmath>
#include <numbers>

namespace lgmd::stimulus {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}

double focal_px(const Camera& camera) {
  return 0.5 * camera.size.width / std::tan(0.5 * camera.fov_deg / kDegPerRad);
}

double angular_size_deg(double half_size, double distance) {
  if (distance <= 0.0) {
    return 180.0;
  }
  return 2.0 * std::atan(half_size / distance) * kDegPerRad;
}

double projected_half_px(const Camera& camera, double half_size, double distance) {
  return focal_px(camera) * half_size / distance;
}

}  // namespace lgmd::stimulus
