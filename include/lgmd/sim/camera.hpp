// The body-mounted camera: a pinhole ray caster over the scene's textured boxes, with noise and blur.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lgmd/random/rng.hpp"
#include "lgmd/sim/scene.hpp"
#include "lgmd/sim/vec.hpp"

namespace lgmd::sim {

namespace detail {
// The vector ray caster's per-frame constants (sim/src/camera_trace.hpp), kept by the Camera for reuse.
/// A surface's texture as the vector shader needs it: walls, floor, ceiling, then the obstacles.
struct SurfaceShade {
  int kind = 0;                                                          ///< Texture::Kind
  double inv_cell = 0.0, low = 0.0, high = 0.0, mean = 0.0, span = 0.0;  // span = high - low
  std::uint32_t seed_mul = 0;                                            ///< texture seed * 0x27D4EB2F (tiles)
  std::uint32_t face_base = 0;  ///< added to the face for the tiles' hash: 0 (room) or 16 + 8 b
};

/// An obstacle's geometry relative to the frame's ray origin.
struct ObstacleGeom {
  bool pole = false;
  double lo[3] = {}, hi[3] = {};  ///< box: min - origin, max - origin
  double fx = 0.0, fy = 0.0, qc = 0.0, r2 = 0.0, zmin = 0.0, zmax_o = 0.0, zmax = 0.0;  ///< pole
};

/// The ray caster's buffers, reused from frame to frame (no allocation per frame).
struct TraceScratch {
  std::vector<double> inv_cell;  ///< 1 / cell per surface (walls, floor, ceiling, obstacles)
  std::vector<SurfaceShade> shades;
  std::vector<ObstacleGeom> geoms;
  std::vector<double> light;  ///< the vector path's light per ray
};
}  // namespace detail

/// The paper's camera: 99 x 72 luminance at 30 fps, 70 degrees horizontal field of view.
struct CameraConfig {
  int width = 99;
  int height = 72;
  double hfov_deg = 70.0;
  double fps = 30.0;
  Vec3 mount{0.10, 0.0, 0.02};  ///< camera position in the body frame, m
  double tilt_deg = 0.0;        ///< downward tilt of the optical axis from body x, degrees
  double noise_sigma = 2.0;     ///< per-pixel sensor noise, grey levels
  int blur_samples = 1;         ///< > 1: blur by rendering that many sub-frames over the exposure (exact, slow)
  double exposure_s = 0.01;     ///< shutter-open time of each row
  int supersample = 1;          ///< rays per pixel side (2 = 4 rays per pixel)
  // Sensor and optics realism (scenario [camera] keys; docs/flight/camera.md).
  /// Exposure-time motion blur with one render: each pixel is averaged along the image motion that the
  /// camera's rotation between the exposure's start and end gives there (translation and an obstacle's own
  /// motion are left out: under a pixel in 10 ms at these speeds). Used when blur_samples == 1.
  bool motion_blur = true;
  double readout_s = 0.0;   ///< rolling shutter: row 0 is read this long before the last row (0: global shutter)
  double vignetting = 0.0;  ///< fraction of the light lost in the image corners, falling off as r^2 (0: none)
  enum class Noise : std::uint8_t { gaussian, cmos };
  Noise noise_model = Noise::gaussian;  ///< gaussian: noise_sigma grey levels; cmos: shot + read noise
  double full_well_e = 4000.0;          ///< cmos: electrons at grey 255 and gain 1 (a small-pixel sensor)
  double read_noise_e = 8.0;            ///< cmos: read noise, electrons rms
  bool auto_exposure = false;           ///< AE/AGC: a gain that brings the frame mean towards ae_target
  double ae_target = 110.0;             ///< grey level
  double ae_max_gain = 8.0;             ///< the gain stays in [1, ae_max_gain]
  double ae_speed = 0.3;                ///< fraction of the (log) error corrected per frame
  /// True when render_smeared is the way to render (motion blur or rolling shutter with one render).
  [[nodiscard]] bool smears() const {
    return blur_samples == 1 && ((motion_blur && exposure_s > 0.0) || readout_s > 0.0);
  }
  /// The time from the first row's exposure start to the frame's end, s (the poses render_smeared needs).
  [[nodiscard]] double smear_span_s() const { return (motion_blur ? exposure_s : 0.0) + readout_s; }
};

/// "gaussian" or "cmos"; false if unknown.
bool parse_noise_model(const std::string& name, CameraConfig::Noise& out);

/// Where the vehicle is when a (sub-)frame is taken.
struct Pose {
  Vec3 position{};
  Quat attitude{};
};

/// Renders 8-bit frames. The optical axis is body +x (tilted down by tilt_deg), image x to the
/// right (body -y), image y down. Focal length f = (W / 2) / tan(hfov / 2) pixels.
class Camera {
 public:
  explicit Camera(const CameraConfig& config = CameraConfig{});

  [[nodiscard]] const CameraConfig& config() const { return config_; }
  [[nodiscard]] double focal_px() const { return focal_; }

  /// Averages the sub-frames at `poses` (one pose: no blur), adds noise from `rng`, rounds to 8 bits.
  /// `out` is resized to width * height (it keeps its capacity, so reuse does not allocate).
  void render(const Scene& scene, const Pose* poses, int count, random::Rng& rng, std::vector<std::uint8_t>& out);

  /// One render at `end` (the frame's end), each pixel then averaged along its image motion between `start`
  /// (smear_span_s() earlier) and `end`: over exposure_s (motion blur), delayed by its row's readout (rolling
  /// shutter). Then vignetting, noise, gain and 8 bits as render().
  void render_smeared(const Scene& scene, const Pose& start, const Pose& end, random::Rng& rng,
                      std::vector<std::uint8_t>& out);

  /// The noise-free grey level (float) of every pixel for one pose, into `accum` (added, not replaced).
  void accumulate(const Scene& scene, const Pose& pose, float* accum) const;

  /// Which code the ray caster (accumulate) and the noise and rounding pass use. Every path gives the same
  /// bits: `best` is the widest vector path the CPU has (AVX-512, AVX2) or the scalar one; a path the CPU
  /// lacks falls back to scalar (for tests).
  enum class RayPath : std::uint8_t { best, scalar, avx2, avx512 };
  void set_ray_path(RayPath path);
  /// Whether `path` runs as itself on this CPU (scalar and best always do).
  [[nodiscard]] static bool ray_path_available(RayPath path);

  /// The gain of the auto exposure (1 without it).
  [[nodiscard]] double gain() const { return gain_; }

 private:
  CameraConfig config_;
  double focal_ = 0.0;
  double pixel_angle_ = 0.0;  ///< radians per pixel at the centre, for texture filtering
  std::vector<Vec3> rays_;    ///< unit directions in the body frame, supersample^2 per pixel
  std::vector<float> accum_;
  std::vector<float> smeared_;
  std::vector<float> vignette_;                ///< per-pixel light factor (empty: none)
  std::vector<double> ray_x_, ray_y_, ray_z_;  ///< rays_ one array per component (the vector path's loads)
  mutable detail::TraceScratch scratch_;
  RayPath ray_path_ = RayPath::best;
  double gain_ = 1.0;

  /// Vignetting, noise, gain, rounding of `grey` (gain-1 grey levels) into `out`; then the AE update.
  void finish(const float* grey, random::Rng& rng, std::vector<std::uint8_t>& out);
};

}  // namespace lgmd::sim
