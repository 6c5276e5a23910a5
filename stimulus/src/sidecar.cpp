#include "lgmd/stimulus/sidecar.hpp"

#include <filesystem>

namespace lgmd::stimulus {

nlohmann::json sidecar_json(const Stimulus& stimulus) {
  const StimulusOptions& o = stimulus.options();
  nlohmann::json options = {
      {"shape", shape_name(o.shape)},
      {"half_size_m", o.half_size},
      {"speed_m_s", o.speed},
      {"distance_m", o.distance},
      {"offset_x_m", o.offset_x},
      {"tail", o.tail},
      {"foreground", o.foreground},
      {"background", o.background},
      {"background_kind", background_name(o.background_kind)},
      {"texture_px", o.texture_px},
      {"texture_contrast", o.texture_contrast},
      {"wave", wave_name(o.wave)},
      {"period_px", o.period_px},
      {"drift_px_per_frame", o.drift_px},
      {"contrast", o.contrast},
      {"direction_deg", o.direction_deg},
      {"mean", o.mean},
      {"yaw_rate_deg_s", o.yaw_rate_deg},
      {"flicker_step", o.flicker_step},
      {"flicker_period", o.flicker_period},
      {"noise_sigma", o.noise_sigma},
      {"supersample", o.supersample},
      {"blur_samples", o.blur_samples},
      {"shutter", o.shutter},
  };
  nlohmann::json distance = nlohmann::json::array();
  nlohmann::json angle = nlohmann::json::array();
  for (int f = 0; f < stimulus.frames(); ++f) {
    const FrameTruth truth = stimulus.truth(f);
    if (truth.has_object) {
      distance.push_back(truth.distance_m);
      angle.push_back(truth.angular_size_deg);
    } else {
      distance.push_back(nullptr);
      angle.push_back(nullptr);
    }
  }
  return nlohmann::json{
      {"format", "lgmd-stimulus"},
      {"version", kSidecarVersion},
      {"kind", kind_name(o.kind)},
      {"width", o.camera.size.width},
      {"height", o.camera.size.height},
      {"fps", o.camera.fps},
      {"fov_deg", o.camera.fov_deg},
      {"frames", stimulus.frames()},
      {"contact_frame", stimulus.contact_frame()},
      {"collision", stimulus.contact_frame() >= 0},
      {"seed", o.seed},
      {"options", options},
      {"distance_m", distance},
      {"angular_size_deg", angle},
  };
}

std::string sidecar_path(const std::string& clip_path) {
  return std::filesystem::path(clip_path).replace_extension(".json").string();
}

}  // namespace lgmd::stimulus
