// The pinhole camera the stimuli are rendered for, and its projection formulas.
#pragma once

#include "lgmd/core/frame_view.hpp"

namespace lgmd::stimulus {

/// A pinhole camera with square pixels looking along +z; image x to the right, y down.
struct Camera {
  Size size{99, 72};    ///< pixels (the paper's 99 x 72)
  double fov_deg = 70;  ///< horizontal field of view, degrees
  double fps = 30;      ///< frames per second
};

/// Focal length in pixels: f = (W / 2) / tan(fov / 2).
double focal_px(const Camera& camera);

/// Full visual angle of an object of half-size `half_size` at distance `distance` (same units), degrees:
/// 2 * atan(half_size / distance). 180 at or past contact (distance <= 0).
double angular_size_deg(double half_size, double distance);

/// Half-width in pixels of the image of a frontal object of half-size `half_size` centred on the axis at
/// `distance`: f * half_size / distance. Precondition: distance > 0.
double projected_half_px(const Camera& camera, double half_size, double distance);

}  // namespace lgmd::stimulus
