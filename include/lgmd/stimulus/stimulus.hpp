// Synthetic camera clips with known ground truth: looming, receding and translating objects, gratings,
// self-rotation over a panorama, sensor noise only, and whole-field flicker (issue 3).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lgmd/stimulus/camera.hpp"

namespace lgmd::stimulus {

/// What the clip shows.
enum class Kind : std::uint8_t { approach, recede, translate, grating, rotation, static_noise, flicker };

/// "approach", "recede", "translate", "grating", "rotation", "static", "flicker".
std::string_view kind_name(Kind kind);
/// The kind named `name`, or nullopt.
std::optional<Kind> parse_kind(std::string_view name);

enum class Shape : std::uint8_t { square, disc };
enum class Wave : std::uint8_t { square, sine };
enum class Background : std::uint8_t { uniform, textured };

std::string_view shape_name(Shape shape);
std::string_view wave_name(Wave wave);
std::string_view background_name(Background background);

/// Every option of every kind; each kind reads the ones it needs (documented per field).
/// Distances in metres, speeds in m/s, luminance in 0-255 grey levels.
struct StimulusOptions {
  Kind kind = Kind::approach;
  Camera camera{};
  /// Frames to render; 0 = the kind's natural length (approach: to contact; translate: until the object
  /// has crossed the view; others: 60).
  int frames = 0;
  /// approach: frames rendered after the contact frame (the object fills the view).
  int tail = 0;
  std::uint64_t seed = 1;

  // Objects (approach, recede, translate).
  Shape shape = Shape::square;
  double half_size = 0.25;  ///< l: half the side of the square, the disc's radius
  double speed = 1.0;       ///< v: approach/recede speed along the axis, translate speed across it
  /// Start distance (approach, recede) or the constant distance (translate); 0 = the kind's default
  /// (approach 3 m, recede 0.3 m, translate 2 m).
  double distance = 0.0;
  double offset_x = 0.0;  ///< approach/recede: lateral offset of the path from the optical axis

  // Luminance. The object is `foreground`, the scene around it `background`; for dark-on-light use a
  // foreground below the background.
  double foreground = 30.0;
  double background = 200.0;
  Background background_kind = Background::uniform;
  double texture_px = 6.0;         ///< textured background/panorama: block size in pixels at the centre
  double texture_contrast = 50.0;  ///< textured: block luminance uniform in background +- this

  // grating: luminance = mean * (1 + contrast * wave(phase)).
  Wave wave = Wave::square;
  double period_px = 20.0;     ///< spatial period, pixels
  double drift_px = 2.0;       ///< drift speed, pixels per frame
  double contrast = 0.8;       ///< Michelson contrast, 0-1
  double direction_deg = 0.0;  ///< drift direction: 0 = to the right, 90 = down
  double mean = 128.0;         ///< mean luminance of grating

  // rotation: the camera yaws across a textured cylindrical panorama (background +- texture_contrast).
  double yaw_rate_deg = 90.0;  ///< degrees per second, positive = turning right

  // flicker: the whole field (background, textured or not) steps by `flicker_step` grey levels for half of
  // every `flicker_period` frames.
  double flicker_step = 100.0;
  int flicker_period = 10;

  // Sensor model.
  double noise_sigma = 2.0;  ///< Gaussian sensor noise, grey levels (0 = none)
  int supersample = 4;       ///< anti-aliasing: N x N samples per pixel
  int blur_samples = 1;      ///< motion blur: samples over the exposure (1 = none)
  double shutter = 1.0;      ///< exposure as a fraction of the frame interval (with blur_samples > 1)
};

/// Ground truth of one frame. Kinds without an object have has_object false.
struct FrameTruth {
  int frame = 0;
  double time_s = 0.0;  ///< frame / fps (centre of the exposure)
  bool has_object = false;
  double distance_m = 0.0;        ///< object's depth along the optical axis, 0 at and past contact
  double lateral_m = 0.0;         ///< object's centre to the right of the axis
  double angular_size_deg = 0.0;  ///< 2 * atan(l / distance), 180 at contact
};

/// A fully specified stimulus. Renders any frame on its own (noise is seeded per frame), so frames can be
/// rendered in any order and the result depends only on the options.
class Stimulus {
 public:
  /// Checks the options; throws std::invalid_argument with a one-line reason if they are unusable.
  explicit Stimulus(const StimulusOptions& options);

  [[nodiscard]] const StimulusOptions& options() const { return options_; }
  [[nodiscard]] int frames() const { return frames_; }
  /// The first frame at or after the object reaches the camera (approach), else -1.
  [[nodiscard]] int contact_frame() const { return contact_frame_; }
  [[nodiscard]] FrameTruth truth(int frame) const;

  /// Renders frame `frame` (0 <= frame < frames()) into `out` (resized to width * height, row-major).
  void render(int frame, std::vector<std::uint8_t>& out) const;

  /// The noise-free luminance of the scene at image point (u, v) (pixels from the image centre, right and
  /// down) at time t seconds. Public for the geometry tests.
  [[nodiscard]] double scene(double u, double v, double t) const;

 private:
  [[nodiscard]] double background_at(double u, double v) const;
  [[nodiscard]] double object_depth(double t) const;
  [[nodiscard]] double object_lateral(double t) const;

  StimulusOptions options_;
  double focal_ = 0.0;
  double distance_ = 0.0;  // resolved start/constant distance
  double start_x_ = 0.0;   // translate: start of the lateral path
  int frames_ = 0;
  int contact_frame_ = -1;
};

}  // namespace lgmd::stimulus
