// A flight scenario: arena, obstacle, route, vehicle, sensors, latencies, seed and detector parameters,
// read from a human-editable TOML file (scenarios/*.toml) or one of the built-in ones.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "lgmd/control/control_params.hpp"
#include "lgmd/core/params.hpp"
#include "lgmd/sim/camera.hpp"
#include "lgmd/sim/quadcopter.hpp"
#include "lgmd/sim/scene.hpp"
#include "lgmd/sim/sensors.hpp"

namespace lgmd::sim {

struct Scenario {
  std::string name = "custom";
  std::uint64_t seed = 1;
  double duration_s = 60.0;     ///< the flight is cut off after this
  double physics_hz = 1000.0;   ///< dynamics step rate (a multiple of the control rate)
  double trajectory_hz = 50.0;  ///< trajectory.csv sample rate
  Scene scene{};
  double start_x = 1.0, start_y = 3.0, start_yaw = 0.0;
  double dest_x = 9.0, dest_y = 3.0;
  control::ControlParams control{};
  QuadParams quad{};
  ImuConfig imu{};
  FlowConfig flow{};
  SonarConfig sonar{};
  CameraConfig camera{};
  lgmd::Params detector{};
  double link_latency_s = 0.005;      ///< serial transfer of the detector frame
  double detector_latency_s = 0.020;  ///< frame readout + LGMD processing on the detector board
};

/// The scenario's error: one line, naming the file and the key.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Names of the built-in scenarios ("arena", "arena-empty").
std::vector<std::string> builtin_scenario_names();
/// The TOML text of a built-in scenario, or empty.
std::string_view builtin_scenario_text(std::string_view name);

/// Parses TOML text. `sets` are KEY=VALUE overrides applied first: KEY is a dotted path
/// ("obstacle.center", "noise.camera") or a bare detector or control parameter name ("T_s",
/// "cruise_speed_m_s"); VALUE is a TOML value ("30", "[5.0, 2.5]", "\"checker\""). Throws ScenarioError.
Scenario parse_scenario(std::string_view text, std::string_view source_name, const std::vector<std::string>& sets = {});

/// A built-in name, or a path to a .toml file.
Scenario load_scenario(const std::string& name_or_path, const std::vector<std::string>& sets = {});

}  // namespace lgmd::sim
