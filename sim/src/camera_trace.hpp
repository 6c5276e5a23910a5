// The ray caster's per-frame constants, shared by the scalar path (camera.cpp) and the vector one
// (camera_simd.cpp). The vector path does, lane by lane, the same IEEE operations in the same order as
// trace_ray, so both give the same bits; lanes it does not handle (pole hits, photographs, cells out of
// int32 range) it hands to trace_ray.
#pragma once

#include <cstddef>
#include <cstdint>

#include "lgmd/sim/camera.hpp"
#include "lgmd/sim/scene.hpp"
#include "lgmd/sim/vec.hpp"

namespace lgmd::sim::detail {

// Face illumination: a fixed light from above and one side gives the box's faces distinct greys.
inline constexpr double kFaceLight[6] = {0.80, 0.90, 0.85, 0.75, 0.70, 1.00};  // -x, +x, -y, +y, -z, +z normals

struct TraceFrame {
  const Scene* scene = nullptr;
  const double* inv_cell = nullptr;  ///< 1 / cell per surface
  const SurfaceShade* surfaces = nullptr;
  const ObstacleGeom* obstacles = nullptr;
  std::size_t obstacle_count = 0;
  Vec3 ex{}, ey{}, ez{};  ///< body axes in the world
  double o[3] = {};
  double rmin[3] = {}, rmax[3] = {};
  double pixel_angle = 0.0;
  int ss = 1;
};

/// The frame's constants for a ray origin and body axes (ex, ey, ez in the world), kept in `scratch`.
TraceFrame make_frame(const Scene& scene, Vec3 origin, Vec3 ex, Vec3 ey, Vec3 ez, double pixel_angle, int ss,
                      TraceScratch& scratch);

/// One ray's light (the shade times its face's illumination), the reference for every path.
double trace_ray(const TraceFrame& f, Vec3 r);

/// Light of rays [0, n) given as separate x, y, z arrays into out; false if this CPU has no vector path
/// (nothing written). path: 0 best available, 1 AVX2 (x86-64-v3), 2 AVX-512 (x86-64-v4).
bool trace_rays_simd(const TraceFrame& f, const double* rx, const double* ry, const double* rz, std::size_t n,
                     double* out, int path);

/// Camera::finish's per-pixel pass (vignetting, noise, gain, 8 bits) as the vector path needs it.
struct FinishArgs {
  const float* grey = nullptr;
  const float* vignette = nullptr;  ///< per-pixel light factor, or none
  std::uint8_t* out = nullptr;
  std::uint64_t* total = nullptr;  ///< the sum of the pixels written
  std::size_t pixels = 0;
  bool noisy = false, cmos = false;
  float sigma = 0.0f, unit = 0.0f, shot_per_grey = 0.0f, read2 = 0.0f, gain = 1.0f;
  std::uint64_t state = 0;  ///< the SplitMix64 state before the first pixel
};

/// The pixels [0, returned count) of Camera::finish, the same bytes; 0 if the CPU has no vector path.
std::size_t finish_simd(const FinishArgs& a, int path);

/// Camera::render_smeared's smear of the end image along each pixel's image motion.
inline constexpr int kTaps = 8;  // two per pixel of blur, at most eight (only fast rotations need many)
struct SmearArgs {
  const float* image = nullptr;  ///< the end image, w x h
  float* out = nullptr;
  int w = 0, h = 0;
  double cx = 0.0, cy = 0.0, inv_f = 0.0, focal = 0.0, fraction_per_s = 0.0, exposure = 0.0, readout = 0.0;
  double wx = 0.0, wy = 0.0, wz = 0.0;  ///< the rotation over the span in camera axes
  double tap_age[kTaps + 1][kTaps] = {};
};
/// Row yi's readout lag and ray z.
void smear_row(const SmearArgs& a, int yi, double& lag, double& z);
/// One smeared pixel, the reference for every path.
float smear_pixel(const SmearArgs& a, int xi, int yi, double lag, double z);
/// The whole smear into a.out, the same floats as smear_pixel; false if the CPU has no vector path.
bool smear_simd(const SmearArgs& a, int path);

/// Whether the vector path `path` (as above) can run on this CPU.
bool simd_available(int path);

}  // namespace lgmd::sim::detail
