#include "lgmd/sim/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "camera_trace.hpp"
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace lgmd::sim {

namespace {

constexpr double kFar = std::numeric_limits<double>::infinity();

// A 32-bit integer hash (lowbias32) of a cell and a seed: the tiles' random grey levels.
inline std::uint32_t hash3(std::int64_t a, std::int64_t b, std::uint32_t seed) {
  std::uint32_t h = static_cast<std::uint32_t>(a) * 0x9E3779B1u ^ static_cast<std::uint32_t>(b) * 0x85EBCA77u ^ seed;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  h *= 0x846CA68Bu;
  h ^= h >> 16;
  return h;
}

// floor() for the texture cells: without SSE4.1 (the x86-64 baseline) std::floor is a library call per use.
inline std::int64_t floor_cell(double x) {
  const auto i = static_cast<std::int64_t>(x);
  return static_cast<double>(i) > x ? i - 1 : i;
}

// A photograph's grey level at face coordinates (u, v): the pyramid level whose texels are about the pixel's
// footprint (the coarsest finer than it), nearest texel, the photo repeating every `cell` metres across and its
// aspect's height up; each face starts at its own place in the photo (a hash of face and seed).
inline double shade_photo(const Texture& t, double u, double v, double footprint, std::uint32_t face) {
  const Photo& ph = (*t.photos)[t.seed % t.photos->size()];
  const int levels = static_cast<int>(ph.levels.size());
  int k = 0;
  for (double size = t.cell / ph.levels[0].width; size * 2.0 <= footprint && k + 1 < levels; size *= 2.0) ++k;
  const Photo::Level& level = ph.levels[static_cast<std::size_t>(k)];
  const double per_m = level.width / t.cell;
  const std::uint32_t h = hash3(face, 0x51ED27, t.seed);
  std::int64_t iu = (floor_cell(u * per_m) + (h & 0xFFFFu)) % level.width;
  std::int64_t iv = (floor_cell(-v * per_m) + (h >> 16)) % level.height;
  if (iu < 0) iu += level.width;
  if (iv < 0) iv += level.height;
  const double g = level.grey[static_cast<std::size_t>(iv * level.width + iu)];
  return t.low + (t.high - t.low) * g * (1.0 / 255.0);
}

// The texture's grey level at face coordinates (u, v). The pixel's size on the surface (m), its footprint, is
// `num / den` (distance times the pixel's angle, over the supersampling times the incidence): patterns finer
// than it fade to their mean, a cheap stand-in for area sampling that keeps distant and grazing surfaces from
// aliasing into flicker (which the LGMD would see as motion). `inv_cell` is 1 / t.cell.
inline double shade(const Texture& t, double inv_cell, double u, double v, double num, double den, std::uint32_t face) {
  if (t.kind == Texture::Kind::photo) return shade_photo(t, u, v, num / den, face);
  const double mean = 0.5 * (t.low + t.high);
  if (t.kind == Texture::Kind::plain) return mean;
  const std::int64_t cu = floor_cell(u * inv_cell);
  const std::int64_t cv = floor_cell(v * inv_cell);
  double raw = 0.0;
  switch (t.kind) {
    case Texture::Kind::checker: raw = ((cu + cv) & 1) != 0 ? t.high : t.low; break;
    case Texture::Kind::stripes: raw = (cu & 1) != 0 ? t.high : t.low; break;
    case Texture::Kind::tiles: {
      const std::uint32_t h = hash3(cu, cv, t.seed * 0x27D4EB2Fu + face);
      raw = t.low + (t.high - t.low) * static_cast<double>(h >> 8) * (1.0 / 16777216.0);
      break;
    }
    case Texture::Kind::plain:
    case Texture::Kind::photo: break;
  }
  // keep = clamp(1.25 - footprint / cell, 0, 1). Where the footprint is clearly under a quarter of a cell
  // (a margin of 4 % against the few ulps of rounding) keep is exactly 1 without the division: the same
  // value the division gives, so the image does not change by a bit.
  double keep = 1.0;
  if (!(num * inv_cell < 0.24 * den)) keep = std::clamp(1.25 - (num / den) * inv_cell, 0.0, 1.0);
  return mean + (raw - mean) * keep;
}

// Face coordinates of the hit point on a face perpendicular to `axis`.
inline void face_uv(int axis, Vec3 p, double& u, double& v) {
  if (axis == 0) {
    u = p.y;
    v = p.z;
  } else if (axis == 1) {
    u = p.x;
    v = p.z;
  } else {
    u = p.x;
    v = p.y;
  }
}

inline double comp(Vec3 v, int axis) {
  return axis == 0 ? v.x : (axis == 1 ? v.y : v.z);
}

}  // namespace

Camera::Camera(const CameraConfig& config) : config_(config) {
  const int ss = std::max(1, config_.supersample);
  config_.supersample = ss;
  focal_ = (0.5 * config_.width) / std::tan(0.5 * config_.hfov_deg * kPi / 180.0);
  pixel_angle_ = 1.0 / focal_;
  const double tilt = config_.tilt_deg * kPi / 180.0;
  const double ct = std::cos(tilt), st = std::sin(tilt);
  rays_.reserve(static_cast<std::size_t>(config_.width) * config_.height * ss * ss);
  for (int y = 0; y < config_.height; ++y) {
    for (int x = 0; x < config_.width; ++x) {
      for (int sy = 0; sy < ss; ++sy) {
        for (int sx = 0; sx < ss; ++sx) {
          const double px = x + (sx + 0.5) / ss - 0.5 * config_.width;   // right of centre
          const double py = y + (sy + 0.5) / ss - 0.5 * config_.height;  // below centre
          // Camera frame: forward f, left -px, up -py; then tilted down about body y.
          const Vec3 c{focal_, -px, -py};
          const Vec3 b{ct * c.x - st * c.z, c.y, st * c.x + ct * c.z};
          rays_.push_back((1.0 / norm(b)) * b);
        }
      }
    }
  }
  accum_.resize(static_cast<std::size_t>(config_.width) * config_.height);
  // The same directions one array per component, for the vector path's loads.
  for (const Vec3& r : rays_) {
    ray_x_.push_back(r.x);
    ray_y_.push_back(r.y);
    ray_z_.push_back(r.z);
  }
}

bool parse_noise_model(const std::string& name, CameraConfig::Noise& out) {
  if (name == "gaussian")
    out = CameraConfig::Noise::gaussian;
  else if (name == "cmos")
    out = CameraConfig::Noise::cmos;
  else
    return false;
  return true;
}

namespace detail {

double trace_ray(const TraceFrame& f, Vec3 r) {
  const Scene& scene = *f.scene;
  const Vec3 ex = f.ex, ey = f.ey, ez = f.ez;
  const double* o = f.o;
  const double* rmin = f.rmin;
  const double* rmax = f.rmax;
  const double* inv_cell = f.inv_cell;
  const int ss = f.ss;
  const double d[3] = {ex.x * r.x + ey.x * r.y + ez.x * r.z, ex.y * r.x + ey.y * r.y + ez.y * r.z,
                       ex.z * r.x + ey.z * r.y + ez.z * r.z};
  double inv[3];
#if defined(__SSE2__)
  // Two of the three divisions in one instruction (correctly rounded either way: the same values), built
  // from registers (a 16-byte load of two 8-byte stores would stall on store forwarding).
  const __m128d q = _mm_div_pd(_mm_set1_pd(1.0), _mm_set_pd(d[1], d[0]));
  inv[0] = _mm_cvtsd_f64(q);
  inv[1] = _mm_cvtsd_f64(_mm_unpackhi_pd(q, q));
  inv[2] = 1.0 / d[2];
#else
  inv[0] = 1.0 / d[0];
  inv[1] = 1.0 / d[1];
  inv[2] = 1.0 / d[2];
#endif
  // The room from inside: the nearest exit plane.
  double t_best = kFar;
  int axis = 0;
  int face = 0;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) continue;
    const double t = ((d[a] > 0.0 ? rmax[a] : rmin[a]) - o[a]) * inv[a];
    if (t < t_best) {
      t_best = t;
      axis = a;
      face = 2 * a + (d[a] > 0.0 ? 0 : 1);  // the wall's normal points back at the camera
    }
  }
  const Texture* tex = &scene.room.texture;
  std::size_t surface = 0;  // index into inv_cell: walls, floor, ceiling, then the obstacles
  std::uint32_t face_id = static_cast<std::uint32_t>(face);
  // A pole's hit: its own surface coordinates, light and incidence (the boxes' come from axis and face).
  bool pole_hit = false;
  double pole_u = 0.0, pole_v = 0.0, pole_light = 1.0, pole_incidence = 1.0;
  // Obstacles from outside: slab test for boxes, a quadratic for the side of a pole and a plane for its top.
  for (std::size_t b = 0; b < scene.obstacles.size(); ++b) {
    const Box& box = scene.obstacles[b];
    if (box.shape == Box::Shape::pole) {
      const double cx = 0.5 * (box.min.x + box.max.x), cy = 0.5 * (box.min.y + box.max.y);
      const double radius = box.pole_radius();
      const double fx = o[0] - cx, fy = o[1] - cy;
      const double qa = d[0] * d[0] + d[1] * d[1];
      const double qb = 2.0 * (fx * d[0] + fy * d[1]);
      const double qc = fx * fx + fy * fy - radius * radius;
      const double disc = qb * qb - 4.0 * qa * qc;
      if (qa > 0.0 && disc >= 0.0) {
        const double t = (-qb - std::sqrt(disc)) / (2.0 * qa);
        const double z = o[2] + t * d[2];
        if (t > 0.0 && t < t_best && z >= box.min.z && z <= box.max.z) {
          const double nx = (fx + t * d[0]) / radius, ny = (fy + t * d[1]) / radius;
          t_best = t;
          tex = &box.texture;
          surface = 3 + b;
          face_id = static_cast<std::uint32_t>(16 + 8 * b + 6);
          pole_hit = true;
          pole_u = radius * std::atan2(ny, nx);
          pole_v = z;
          pole_light = 0.8 + 0.1 * nx + 0.05 * ny;  // the boxes' faces range from 0.70 to 0.90
          pole_incidence = std::fabs(nx * d[0] + ny * d[1]);
          continue;
        }
      }
      if (d[2] != 0.0) {
        const double t = (box.max.z - o[2]) * inv[2];
        const double px = fx + t * d[0], py = fy + t * d[1];
        if (t > 0.0 && t < t_best && px * px + py * py <= radius * radius) {
          t_best = t;
          tex = &box.texture;
          surface = 3 + b;
          face_id = static_cast<std::uint32_t>(16 + 8 * b + 7);
          pole_hit = true;
          pole_u = o[0] + t * d[0];
          pole_v = o[1] + t * d[1];
          pole_light = kFaceLight[5];
          pole_incidence = std::fabs(d[2]);
        }
      }
      continue;
    }
    const double bmin[3] = {box.min.x, box.min.y, box.min.z};
    const double bmax[3] = {box.max.x, box.max.y, box.max.z};
    double t_near = -kFar, t_far = kFar;
    int near_axis = 0;
    for (int a = 0; a < 3; ++a) {
      double t0 = (bmin[a] - o[a]) * inv[a];
      double t1 = (bmax[a] - o[a]) * inv[a];
      if (t0 > t1) std::swap(t0, t1);
      if (t0 > t_near) {
        t_near = t0;
        near_axis = a;
      }
      t_far = std::min(t_far, t1);
    }
    if (t_near <= t_far && t_near > 0.0 && t_near < t_best) {
      pole_hit = false;
      t_best = t_near;
      axis = near_axis;
      face = 2 * near_axis + (d[near_axis] > 0.0 ? 0 : 1);
      tex = &box.texture;
      surface = 3 + b;
      face_id = static_cast<std::uint32_t>(16 + 8 * b + face);
    }
  }
  if (pole_hit) {
    return shade(*tex, inv_cell[surface], pole_u, pole_v, t_best * f.pixel_angle, ss * std::max(pole_incidence, 0.05),
                 face_id) *
           pole_light;
  }
  if (tex == &scene.room.texture && axis == 2) {
    tex = d[2] < 0.0 ? &scene.floor : &scene.ceiling;
    surface = d[2] < 0.0 ? 1 : 2;
  }
  const Vec3 p{o[0] + t_best * d[0], o[1] + t_best * d[1], o[2] + t_best * d[2]};
  double u = 0.0, v = 0.0;
  face_uv(axis, p, u, v);
  const double incidence = std::max(std::fabs(d[axis]), 0.05);
  return shade(*tex, inv_cell[surface], u, v, t_best * f.pixel_angle, ss * incidence, face_id) * kFaceLight[face];
}

}  // namespace detail

void Camera::set_ray_path(RayPath path) {
  ray_path_ = path;
}

bool Camera::ray_path_available(RayPath path) {
  switch (path) {
    case RayPath::best:
    case RayPath::scalar: return true;
    case RayPath::avx2: return detail::simd_available(1);
    case RayPath::avx512: return detail::simd_available(2);
  }
  return false;
}

namespace detail {

TraceFrame make_frame(const Scene& scene, Vec3 origin, Vec3 ex, Vec3 ey, Vec3 ez, double pixel_angle, int ss,
                      TraceScratch& scratch) {
  TraceFrame f;
  f.scene = &scene;
  f.ex = ex;
  f.ey = ey;
  f.ez = ez;
  f.ss = ss;
  f.pixel_angle = pixel_angle;
  f.o[0] = origin.x;
  f.o[1] = origin.y;
  f.o[2] = origin.z;
  f.rmin[0] = scene.room.min.x;
  f.rmin[1] = scene.room.min.y;
  f.rmin[2] = scene.room.min.z;
  f.rmax[0] = scene.room.max.x;
  f.rmax[1] = scene.room.max.y;
  f.rmax[2] = scene.room.max.z;
  // 1 / cell of every surface, once per frame rather than once per ray.
  const std::size_t surfaces = 3 + scene.obstacles.size();
  std::vector<double>& inv_cell = scratch.inv_cell;
  inv_cell.resize(surfaces);
  inv_cell[0] = 1.0 / scene.room.texture.cell;
  inv_cell[1] = 1.0 / scene.floor.cell;
  inv_cell[2] = 1.0 / scene.ceiling.cell;
  for (std::size_t b = 0; b < scene.obstacles.size(); ++b) inv_cell[3 + b] = 1.0 / scene.obstacles[b].texture.cell;
  f.inv_cell = inv_cell.data();
  // The vector path's constants: the same values trace_ray computes per ray, computed once.
  scratch.shades.resize(surfaces);
  scratch.geoms.resize(scene.obstacles.size());
  for (std::size_t s = 0; s < surfaces; ++s) {
    const Texture& t = s == 0   ? scene.room.texture
                       : s == 1 ? scene.floor
                       : s == 2 ? scene.ceiling
                                : scene.obstacles[s - 3].texture;
    SurfaceShade& sh = scratch.shades[s];
    sh.kind = static_cast<int>(t.kind);
    sh.inv_cell = inv_cell[s];
    sh.low = t.low;
    sh.high = t.high;
    sh.mean = 0.5 * (t.low + t.high);
    sh.span = t.high - t.low;
    sh.seed_mul = t.seed * 0x27D4EB2Fu;
    sh.face_base = s < 3 ? 0u : static_cast<std::uint32_t>(16 + 8 * (s - 3));
  }
  for (std::size_t b = 0; b < scene.obstacles.size(); ++b) {
    const Box& box = scene.obstacles[b];
    ObstacleGeom& g = scratch.geoms[b];
    g.pole = box.shape == Box::Shape::pole;
    const double bmin[3] = {box.min.x, box.min.y, box.min.z};
    const double bmax[3] = {box.max.x, box.max.y, box.max.z};
    for (int a = 0; a < 3; ++a) {
      g.lo[a] = bmin[a] - f.o[a];
      g.hi[a] = bmax[a] - f.o[a];
    }
    const double cx = 0.5 * (box.min.x + box.max.x), cy = 0.5 * (box.min.y + box.max.y);
    const double radius = box.pole_radius();
    g.fx = f.o[0] - cx;
    g.fy = f.o[1] - cy;
    g.qc = g.fx * g.fx + g.fy * g.fy - radius * radius;
    g.r2 = radius * radius;
    g.zmin = box.min.z;
    g.zmax = box.max.z;
    g.zmax_o = box.max.z - f.o[2];
  }
  f.surfaces = scratch.shades.data();
  f.obstacles = scratch.geoms.data();
  f.obstacle_count = scratch.geoms.size();
  return f;
}

}  // namespace detail

void Camera::accumulate(const Scene& scene, const Pose& pose, float* accum) const {
  const Vec3 origin = pose.position + rotate(pose.attitude, config_.mount);
  // Rotation matrix columns: body x, y, z in the world.
  const detail::TraceFrame f = detail::make_frame(
      scene, origin, rotate(pose.attitude, Vec3{1.0, 0.0, 0.0}), rotate(pose.attitude, Vec3{0.0, 1.0, 0.0}),
      rotate(pose.attitude, Vec3{0.0, 0.0, 1.0}), pixel_angle_, config_.supersample, scratch_);
  const int per_pixel = f.ss * f.ss;
  const double light = scene.light / per_pixel;  // the scene's illumination and the supersample average
  const std::size_t pixels = static_cast<std::size_t>(config_.width) * config_.height;
  const std::size_t rays = rays_.size();
  bool traced = false;
  if (ray_path_ != RayPath::scalar) {
    scratch_.light.resize(rays);
    const int path = ray_path_ == RayPath::avx2 ? 1 : (ray_path_ == RayPath::avx512 ? 2 : 0);
    traced = detail::trace_rays_simd(f, ray_x_.data(), ray_y_.data(), ray_z_.data(), rays, scratch_.light.data(), path);
  }
  if (traced) {
    const double* value = scratch_.light.data();
    for (std::size_t k = 0; k < pixels; ++k) {
      double sum = 0.0;
      for (int s = 0; s < per_pixel; ++s) sum += *value++;
      accum[k] += static_cast<float>(sum * light);
    }
    return;
  }
  const Vec3* ray = rays_.data();
  for (std::size_t k = 0; k < pixels; ++k) {
    double sum = 0.0;
    for (int s = 0; s < per_pixel; ++s, ++ray) sum += detail::trace_ray(f, *ray);
    accum[k] += static_cast<float>(sum * light);
  }
}

void Camera::render(const Scene& scene, const Pose* poses, int count, random::Rng& rng,
                    std::vector<std::uint8_t>& out) {
  std::fill(accum_.begin(), accum_.end(), 0.0f);
  for (int i = 0; i < count; ++i) accumulate(scene, poses[i], accum_.data());
  const float scale = 1.0f / static_cast<float>(std::max(count, 1));
  if (count > 1) {
    for (float& v : accum_) v *= scale;
  }
  finish(accum_.data(), rng, out);
}

namespace {

// Bilinear sample of a W x H float image at (x, y) pixel coordinates (centres at integers), clamped to the edge.
inline float sample(const float* img, int w, int h, double x, double y) {
  // w, h >= 5 (the scenario's limits), so x0 + 1 and y0 + 1 stay inside.
  x = x < 0.0 ? 0.0 : (x > w - 1 ? w - 1 : x);
  y = y < 0.0 ? 0.0 : (y > h - 1 ? h - 1 : y);
  const int x0 = std::min(static_cast<int>(x), w - 2);
  const int y0 = std::min(static_cast<int>(y), h - 2);
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = img + static_cast<std::ptrdiff_t>(y0) * w + x0;
  const float* r1 = r0 + w;
  const float top = r0[0] + fx * (r0[1] - r0[0]);
  const float bottom = r1[0] + fx * (r1[1] - r1[0]);
  return top + fy * (bottom - top);
}

}  // namespace

namespace detail {

void smear_row(const SmearArgs& a, int yi, double& lag, double& z) {
  // Rolling shutter: row yi ends its exposure `lag` seconds before the frame's end (the last row).
  lag = a.h > 1 ? a.readout * (1.0 - static_cast<double>(yi) / (a.h - 1)) : 0.0;
  z = -(yi - a.cy) * a.inv_f;  // the ray (1, y, z) in camera axes
}

float smear_pixel(const SmearArgs& a, int xi, int yi, double lag, double z) {
  const double wx = a.wx, wy = a.wy, wz = a.wz, exposure = a.exposure;
  const double y = -(xi - a.cx) * a.inv_f;
  // A static point P moves by -theta x P in camera axes; its image by (du, dv) pixels over the span.
  const double dX = -(wy * z - wz * y), dY = -(wz - wx * z), dZ = -(wx * y - wy);
  const double rx = -a.focal * (dY - y * dX) * a.fraction_per_s;  // px/s
  const double ry = -a.focal * (dZ - z * dX) * a.fraction_per_s;
  // At age a before the end, pixel (x, y) saw what the end image shows at (x, y) + r a.
  const double blur_px = (std::fabs(rx) + std::fabs(ry)) * exposure;
  const int n = exposure > 0.0 ? std::min(kTaps, 1 + static_cast<int>(2.0 * blur_px)) : 1;
  float sum = 0.0f;
  for (int j = 0; j < n; ++j) {
    const double age = lag + a.tap_age[n][j];
    sum += sample(a.image, a.w, a.h, xi + rx * age, yi + ry * age);
  }
  return sum / static_cast<float>(n);
}

}  // namespace detail

void Camera::render_smeared(const Scene& scene, const Pose& start, const Pose& end, random::Rng& rng,
                            std::vector<std::uint8_t>& out) {
  const int w = config_.width, h = config_.height;
  const std::size_t pixels = static_cast<std::size_t>(w) * h;
  std::fill(accum_.begin(), accum_.end(), 0.0f);
  smeared_.resize(pixels);
  accumulate(scene, end, accum_.data());
  const double span = config_.smear_span_s();
  const double exposure = config_.motion_blur ? config_.exposure_s : 0.0;
  // The camera's rotation from start to end (body frame of the start), as a rotation vector, then in camera axes
  // (forward, left, up). Rotation moves the image independently of depth; the translation of a small vehicle
  // over a 10-30 ms exposure moves it by under a pixel beyond half a metre and is left out, as is an obstacle's
  // own motion.
  const Quat& qs = start.attitude;
  const Quat rel = math::normalized(Quat{qs.w, -qs.x, -qs.y, -qs.z} * end.attitude);
  const double vn = std::sqrt(rel.x * rel.x + rel.y * rel.y + rel.z * rel.z);
  const double angle = 2.0 * std::atan2(vn, std::fabs(rel.w));
  const double k_axis = vn > 1e-15 ? (rel.w < 0.0 ? -angle : angle) / vn : 2.0;
  const Vec3 theta{k_axis * rel.x, k_axis * rel.y, k_axis * rel.z};
  const double tilt = config_.tilt_deg * kPi / 180.0;
  const double ct = std::cos(tilt), st = std::sin(tilt);
  const double wx = ct * theta.x + st * theta.z, wy = theta.y, wz = -st * theta.x + ct * theta.z;
  // Image motion over the span at the edge of the view is at most about f |theta| (1 + tan^2(hfov / 2)).
  const double half = 0.5 * config_.hfov_deg * kPi / 180.0;
  const double edge = std::tan(half) * std::tan(half) * (1.0 + static_cast<double>(h * h) / (w * w));
  const double max_px = focal_ * std::sqrt(wx * wx + wy * wy + wz * wz) * (1.0 + edge);
  if (max_px * (exposure + config_.readout_s) / std::max(span, 1e-12) < 0.05) {
    finish(accum_.data(), rng, out);  // the image hardly moved: a snapshot
    return;
  }
  detail::SmearArgs a;
  a.image = accum_.data();
  a.out = smeared_.data();
  a.w = w;
  a.h = h;
  a.cx = 0.5 * w - 0.5;
  a.cy = 0.5 * h - 0.5;
  a.inv_f = 1.0 / focal_;
  a.focal = focal_;
  a.fraction_per_s = 1.0 / span;
  a.exposure = exposure;
  a.readout = config_.readout_s;
  a.wx = wx;
  a.wy = wy;
  a.wz = wz;
  // The tap ages within the exposure for each tap count n, exposure * (j + 0.5) / n: once per frame instead of
  // a division per tap.
  for (int n = 1; n <= detail::kTaps; ++n) {
    for (int j = 0; j < n; ++j) a.tap_age[n][j] = exposure * (j + 0.5) / n;
  }
  const int path = ray_path_ == RayPath::avx2 ? 1 : (ray_path_ == RayPath::avx512 ? 2 : 0);
  if (ray_path_ == RayPath::scalar || !detail::smear_simd(a, path)) {
    for (int yi = 0; yi < h; ++yi) {
      double lag = 0.0, z = 0.0;
      detail::smear_row(a, yi, lag, z);
      for (int xi = 0; xi < w; ++xi)
        smeared_[static_cast<std::size_t>(yi) * w + xi] = detail::smear_pixel(a, xi, yi, lag, z);
    }
  }
  finish(smeared_.data(), rng, out);
}

void Camera::finish(const float* grey, random::Rng& rng, std::vector<std::uint8_t>& out) {
  const std::size_t pixels = static_cast<std::size_t>(config_.width) * config_.height;
  out.resize(pixels);
  if (config_.vignetting > 0.0 && vignette_.size() != pixels) {
    vignette_.resize(pixels);
    const double cx = 0.5 * (config_.width - 1), cy = 0.5 * (config_.height - 1);
    const double corner2 = cx * cx + cy * cy;
    for (int y = 0; y < config_.height; ++y) {
      for (int x = 0; x < config_.width; ++x) {
        const double r2 = ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / corner2;
        vignette_[static_cast<std::size_t>(y) * config_.width + x] = static_cast<float>(1.0 - config_.vignetting * r2);
      }
    }
  }
  const bool vignette = config_.vignetting > 0.0;
  const bool cmos = config_.noise_model == CameraConfig::Noise::cmos;
  // Noise: a sum of four 16-bit uniforms (Irwin-Hall), scaled to unit variance: close to Gaussian and
  // portable. The 64-bit words come from a SplitMix64 sequence seeded once per frame from `rng`: the
  // generator's Box-Muller per pixel would cost as much as the ray casting.
  const float sigma = static_cast<float>(config_.noise_sigma);
  const float unit = std::sqrt(3.0f) / 65536.0f;
  // cmos, in grey levels at gain 1: shot variance = v * 255 / full_well, read sigma = read_e * 255 / full_well.
  const float shot_per_grey = static_cast<float>(255.0 / config_.full_well_e);
  const float read_grey = static_cast<float>(config_.read_noise_e * 255.0 / config_.full_well_e);
  const float read2 = read_grey * read_grey;
  const float gain = static_cast<float>(gain_);
  std::uint64_t state = rng.next();
  // An integer sum (exact, as the double sum of these integers was): a chain of 1-cycle adds instead of a
  // floating-point dependency chain through every pixel.
  std::uint64_t total = 0;
  const bool noisy = cmos || sigma > 0.0f;
  std::size_t first = 0;
  if (ray_path_ != RayPath::scalar) {
    // Whole vectors of pixels, the same bytes; the loop below does the rest.
    detail::FinishArgs a;
    a.grey = grey;
    a.vignette = vignette ? vignette_.data() : nullptr;
    a.out = out.data();
    a.total = &total;
    a.pixels = pixels;
    a.noisy = noisy;
    a.cmos = cmos;
    a.sigma = sigma;
    a.unit = unit;
    a.shot_per_grey = shot_per_grey;
    a.read2 = read2;
    a.gain = gain;
    a.state = state;
    const int path = ray_path_ == RayPath::avx2 ? 1 : (ray_path_ == RayPath::avx512 ? 2 : 0);
    first = detail::finish_simd(a, path);
    if (noisy) state += 0x9e3779b97f4a7c15ULL * first;  // the SplitMix64 steps those pixels took
  }
  for (std::size_t k = first; k < pixels; ++k) {
    float v = grey[k];
    if (vignette) v *= vignette_[k];
    float z = 0.0f;
    if (noisy) {
      const std::uint64_t r = random::splitmix64(state);
      const float s =
          static_cast<float>((r & 0xFFFF) + ((r >> 16) & 0xFFFF) + ((r >> 32) & 0xFFFF) + (r >> 48)) - 2.0f * 65535.0f;
      z = unit * s;
    }
    if (cmos) {
      // Analog gain amplifies the signal and its shot and read noise alike.
      v = gain * (v + std::sqrt(std::max(v, 0.0f) * shot_per_grey + read2) * z);
    } else {
      if (gain != 1.0f) v *= gain;
      v += sigma * z;
    }
    // Clamped first, so adding 0.5 and truncating rounds half up (lround's cost showed in profiles).
    v = std::clamp(v, 0.0f, 255.0f);
    const auto q = static_cast<std::uint8_t>(static_cast<int>(v + 0.5f));
    out[k] = q;
    total += q;
  }
  if (config_.auto_exposure && pixels > 0) {
    const double mean = std::max(static_cast<double>(total) / static_cast<double>(pixels), 1.0);
    gain_ = std::clamp(gain_ * std::pow(config_.ae_target / mean, config_.ae_speed), 1.0, config_.ae_max_gain);
  }
}

}  // namespace lgmd::sim
