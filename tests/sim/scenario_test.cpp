// Scenario files: the built-ins, overrides, and one-line errors for bad input.
#include "lgmd/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace lgmd::sim {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_scenario(text, "test.toml", sets);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, BuiltinsAreTheFilesUnderScenarios) {
  for (const std::string& name : builtin_scenario_names()) {
    EXPECT_EQ(std::string(builtin_scenario_text(name)),
              read_file(std::string(LGMD_SOURCE_DIR) + "/scenarios/" + name + ".toml"))
        << name;
  }
}

TEST(Scenario, ArenaHasTheBoxInTheMiddleAndArenaEmptyHasNone) {
  const Scenario arena = load_scenario("arena");
  EXPECT_EQ(arena.name, "arena");
  ASSERT_EQ(arena.scene.obstacles.size(), 1u);
  const Box& b = arena.scene.obstacles[0];
  EXPECT_DOUBLE_EQ(0.5 * (b.min.x + b.max.x), 5.0);
  EXPECT_DOUBLE_EQ(0.5 * (b.min.y + b.max.y), 3.0);
  EXPECT_DOUBLE_EQ(b.min.z, 0.0);
  EXPECT_EQ(arena.camera.width, 99);
  EXPECT_EQ(arena.camera.height, 72);
  EXPECT_DOUBLE_EQ(arena.camera.hfov_deg, 70.0);
  EXPECT_DOUBLE_EQ(arena.camera.fps, 30.0);
  EXPECT_DOUBLE_EQ(arena.detector.T_de, 100.0);
  const Scenario empty = load_scenario("arena-empty");
  EXPECT_TRUE(empty.scene.obstacles.empty());
  EXPECT_EQ(empty.detector, arena.detector);
}

TEST(Scenario, AvoidPolicyAndTheRoomReachTheFlightController) {
  const Scenario arena = load_scenario("arena");
  EXPECT_EQ(arena.control.avoid_policy, static_cast<float>(control::AvoidPolicy::excitation));  // the shipped default
  EXPECT_FLOAT_EQ(arena.control.room_x_max, 10.0f);                                             // from [arena] size
  EXPECT_FLOAT_EQ(arena.control.room_y_max, 6.0f);
  EXPECT_FLOAT_EQ(arena.control.room_y_min, 0.0f);
  const Scenario paper = load_scenario("arena", {"avoid_policy=paper"});
  EXPECT_EQ(paper.control.avoid_policy, static_cast<float>(control::AvoidPolicy::paper));
  EXPECT_EQ(load_scenario("arena-empty").control.avoid_policy, arena.control.avoid_policy);
}

TEST(Scenario, SetOverridesDottedAndBareKeys) {
  const Scenario sc =
      load_scenario("arena", {"T_s=30", "s_rule=rectified", "cruise_speed_m_s=0.5", "obstacle.center=[6.0, 2.5]",
                              "seed=7", "noise.camera=0", "obstacle.texture.kind=\"tiles\""});
  EXPECT_DOUBLE_EQ(sc.detector.T_s, 30.0);
  EXPECT_EQ(sc.detector.s_rule, lgmd::SRule::rectified);
  EXPECT_FLOAT_EQ(sc.control.cruise_speed_m_s, 0.5f);
  EXPECT_DOUBLE_EQ(sc.scene.obstacles[0].min.x, 5.7);
  EXPECT_EQ(sc.seed, 7u);
  EXPECT_DOUBLE_EQ(sc.camera.noise_sigma, 0.0);
  EXPECT_EQ(sc.scene.obstacles[0].texture.kind, Texture::Kind::tiles);
  EXPECT_TRUE(load_scenario("arena", {"obstacle.present=false"}).scene.obstacles.empty());
}

TEST(Scenario, ADetectorModelStartsFromItsDefaults) {
  const Scenario sc = parse_scenario("[detector]\nT_s = 40\nmodel = \"onoff\"\n", "test.toml");
  lgmd::Params expected = lgmd::default_params(lgmd::Model::onoff);
  expected.T_s = 40;
  EXPECT_EQ(sc.detector, expected);
  EXPECT_EQ(error_of("[detector]\nmodel = \"onoff\"\nW_I = 2\n"),
            "test.toml: detector.W_I: is not a parameter of the scenario's model");
  EXPECT_EQ(error_of("[detector]\nmodel = \"lgmd2\"\n"),
            "test.toml: detector.model: must be paper, onoff, adaptive, dlgmd, horn or lplc2");
}

// --set model=NAME on a scenario tuned for the paper's network (T_de, C1, C2 in its [detector]): NAME's defaults,
// with --set keys after it on top; before this the arena's T_de made it an error.
TEST(Scenario, SetModelStartsFromThatModelsDefaults) {
  const Scenario onoff = load_scenario("arena", {"model=onoff", "n_sp=6"});
  EXPECT_EQ(onoff.detector.model, lgmd::Model::onoff);
  const lgmd::Params expected = lgmd::default_params(lgmd::Model::onoff);
  EXPECT_EQ(onoff.detector.T_s, expected.T_s);  // not the arena's 35
  EXPECT_NE(expected.T_s, 35.0);
  EXPECT_EQ(onoff.detector.T_FFI, expected.T_FFI);
  EXPECT_EQ(onoff.detector.n_sp, 6);
  // model=paper is Table 1, not the arena's tuning (T_de 100, C1 100 in the file).
  const Scenario table1 = load_scenario("arena", {"model=paper"});
  EXPECT_EQ(table1.detector.T_de, lgmd::Params{}.T_de);
  EXPECT_EQ(table1.detector.C1, lgmd::Params{}.C1);
  EXPECT_EQ(load_scenario("arena").detector.T_de, 100.0);
}

TEST(Scenario, BadInputGivesOneLineErrorsNamingTheKey) {
  EXPECT_EQ(error_of("nme = 1"), "test.toml: nme: unknown key");
  EXPECT_EQ(error_of("[route]\ncruise_speed = -1"), "test.toml: route.cruise_speed: must be greater than 0");
  EXPECT_EQ(error_of("[detector]\nT_s = 300"), "test.toml: detector.T_s: is above its maximum");
  EXPECT_EQ(error_of("[detector]\nfoo = 1"), "test.toml: detector.foo: unknown detector parameter");
  EXPECT_EQ(error_of("[control]\nangle_loop_hz = 250"),
            "test.toml: control.angle_loop_hz: must be at most rate_loop_hz / 4");
  EXPECT_EQ(error_of("[obstacle]\ncenter = [50.0, 3.0]"),
            "test.toml: obstacle.center: the obstacle must be inside the room");
  EXPECT_EQ(error_of("[arena]\nsize = [1, 2]"), "test.toml: arena.size: must be an array of 3 numbers");
  EXPECT_EQ(error_of("[camera]\nsupersample = 9"), "test.toml: camera.supersample: must be an integer from 1 to 4");
  EXPECT_EQ(error_of("[control]\navoid_policy = \"left\""),
            "test.toml: control.avoid_policy: must be \"paper\" or \"excitation\"");
  EXPECT_EQ(error_of("[control]\navoid_policy = 1"),
            "test.toml: control.avoid_policy: must be \"paper\" or \"excitation\"");
  EXPECT_EQ(error_of("", {"avoid_policy=sideways"}),
            "test.toml: control.avoid_policy: must be \"paper\" or \"excitation\"");
  EXPECT_EQ(error_of("[control]\navoid_balance = 2"), "test.toml: control.avoid_balance: is above its maximum");
  EXPECT_NE(error_of("x = [").find("test.toml:1:"), std::string::npos);
  EXPECT_EQ(error_of("", {"novalue"}), "test.toml: --set novalue: expected KEY=VALUE");
  EXPECT_NE(error_of("", {"T_s=abc"}).find("detector.T_s"), std::string::npos);
  try {
    load_scenario("/no/such/file.toml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("built-in scenarios: "), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("arena-empty"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("arena-yaw"), std::string::npos);
  }
}

TEST(Scenario, ObstaclesPolesMotionLightWindDisturbanceAndTrialRanges) {
  const Scenario sc = parse_scenario(R"(
[arena]
light = 0.5
[obstacle]
center = [3.0, 3.0]
[[obstacles]]
shape = "pole"
center = [6.0, 2.5]
diameter = 0.2
height = 2.2
velocity = [-0.5, 0.25]
move_start_s = 4.0
[[obstacles]]
center = [8.0, 3.5]
size = [0.4, 0.8, 1.0]
present = false
[wind]
steady = [0.0, 0.3]
gust_speed = 2.0
gust_start_s = 5.0
gust_duration_s = 2.0
gust_direction_deg = 90
[disturbance]
yaw_torque_nm = -0.4
start_s = 7.0
duration_s = 0.25
[trials]
light = [0.5, 2.0]
obstacle_dy = 0.7
)",
                                     "t.toml");
  EXPECT_DOUBLE_EQ(sc.scene.light, 0.5);
  ASSERT_EQ(sc.scene.obstacles.size(), 2u);  // the third is not present
  EXPECT_EQ(sc.scene.obstacles[0].shape, Box::Shape::box);
  const Box& pole = sc.scene.obstacles[1];
  EXPECT_EQ(pole.shape, Box::Shape::pole);
  EXPECT_NEAR(pole.pole_radius(), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(pole.centre().x, 6.0);
  EXPECT_DOUBLE_EQ(pole.centre().y, 2.5);
  EXPECT_DOUBLE_EQ(pole.max.z, 2.2);
  EXPECT_DOUBLE_EQ(pole.velocity.x, -0.5);
  EXPECT_DOUBLE_EQ(pole.velocity.y, 0.25);
  EXPECT_DOUBLE_EQ(pole.move_start_s, 4.0);
  // The gust's "1 - cos" profile: none before, the peak half-way, back to the steady part at the end.
  EXPECT_DOUBLE_EQ(sc.wind.at(4.9).y, 0.3);
  EXPECT_NEAR(sc.wind.at(6.0).y, 0.3 + 2.0, 1e-12);
  EXPECT_NEAR(sc.wind.at(5.5).y, 0.3 + 1.0, 1e-12);  // 0.5 * 2 * (1 - cos(pi / 2))
  EXPECT_NEAR(sc.wind.at(6.0).x, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(sc.wind.at(7.0).y, 0.3);
  EXPECT_TRUE(sc.disturbance.active());
  EXPECT_DOUBLE_EQ(sc.disturbance.torque_at(6.99), 0.0);
  EXPECT_DOUBLE_EQ(sc.disturbance.torque_at(7.1), -0.4);
  EXPECT_DOUBLE_EQ(sc.disturbance.torque_at(7.25), 0.0);
  EXPECT_DOUBLE_EQ(sc.trials.light_lo, 0.5);
  EXPECT_DOUBLE_EQ(sc.trials.light_hi, 2.0);
  EXPECT_DOUBLE_EQ(sc.trials.obstacle_dy, 0.7);
  EXPECT_DOUBLE_EQ(sc.trials.obstacle_dx, TrialRanges{}.obstacle_dx);  // untouched ranges keep their defaults
}

TEST(Scenario, CameraRealismKeysAndTheirDefaults) {
  const Scenario d = parse_scenario("", "t.toml");
  EXPECT_TRUE(d.camera.motion_blur);  // on by default
  EXPECT_EQ(d.camera.readout_s, 0.0);
  EXPECT_EQ(d.camera.vignetting, 0.0);
  EXPECT_EQ(d.camera.noise_model, CameraConfig::Noise::gaussian);
  EXPECT_FALSE(d.camera.auto_exposure);
  const Scenario sc = parse_scenario(
      "[camera]\nmotion_blur = false\nreadout_s = 0.015\nvignetting = 0.3\nnoise_model = \"cmos\"\n"
      "full_well_e = 3000\nread_noise_e = 6\nauto_exposure = true\nae_target = 100\nae_max_gain = 4\nae_speed = 0.5\n",
      "t.toml");
  EXPECT_FALSE(sc.camera.motion_blur);
  EXPECT_DOUBLE_EQ(sc.camera.readout_s, 0.015);
  EXPECT_TRUE(sc.camera.smears());  // the rolling shutter still needs the smeared render
  EXPECT_DOUBLE_EQ(sc.camera.smear_span_s(), 0.015);
  EXPECT_DOUBLE_EQ(sc.camera.vignetting, 0.3);
  EXPECT_EQ(sc.camera.noise_model, CameraConfig::Noise::cmos);
  EXPECT_DOUBLE_EQ(sc.camera.full_well_e, 3000.0);
  EXPECT_DOUBLE_EQ(sc.camera.read_noise_e, 6.0);
  EXPECT_TRUE(sc.camera.auto_exposure);
  EXPECT_DOUBLE_EQ(sc.camera.ae_target, 100.0);
  EXPECT_DOUBLE_EQ(sc.camera.ae_max_gain, 4.0);
  EXPECT_DOUBLE_EQ(sc.camera.ae_speed, 0.5);
}

TEST(Scenario, TheHarderBuiltinsHaveWhatTheyPromise) {
  const Scenario cluttered = load_scenario("arena-cluttered");
  ASSERT_EQ(cluttered.scene.obstacles.size(), 3u);
  EXPECT_EQ(cluttered.scene.obstacles[1].shape, Box::Shape::pole);
  const Scenario moving = load_scenario("arena-moving");
  ASSERT_EQ(moving.scene.obstacles.size(), 1u);
  EXPECT_LT(moving.scene.obstacles[0].velocity.x, 0.0);  // towards the start, against the route
  EXPECT_LT(load_scenario("arena-dim").scene.light, 1.0);
  EXPECT_GT(load_scenario("arena-gusty").wind.gust_speed, 0.0);
  const Scenario yaw = load_scenario("arena-yaw");
  EXPECT_TRUE(yaw.scene.obstacles.empty());
  EXPECT_TRUE(yaw.disturbance.active());
  EXPECT_GT(yaw.control.avoid_spin_limit_dps, 0.0f);
}

TEST(Scenario, BadHarderWorldKeysGiveOneLineErrors) {
  EXPECT_EQ(error_of("[[obstacles]]\nshape = \"cone\""), "test.toml: obstacles[0].shape: must be \"box\" or \"pole\"");
  EXPECT_EQ(error_of("[[obstacles]]\nshape = \"pole\"\ndiameter = -1"),
            "test.toml: obstacles[0].diameter: must be greater than 0");
  EXPECT_EQ(error_of("[[obstacles]]\ncenter = [5, 3]\n[[obstacles]]\nsize = [1, 1]"),
            "test.toml: obstacles[1].size: must be an array of 3 numbers");
  EXPECT_EQ(error_of("[[obstacles]]\ncolour = 1"), "test.toml: obstacles[0].colour: unknown key");
  EXPECT_EQ(error_of("obstacles = 3"), "test.toml: obstacles: must be an array of tables ([[obstacles]])");
  EXPECT_EQ(error_of("[obstacle]\nvelocity = [9, 0]"), "test.toml: obstacle.velocity: must be at most 5 m/s");
  EXPECT_EQ(error_of("[arena]\nlight = 0"), "test.toml: arena.light: must be greater than 0");
  EXPECT_EQ(error_of("[arena]\nlight = nan"), "test.toml: arena.light: must be a finite number");
  EXPECT_EQ(error_of("[route]\ncruise_speed = inf"), "test.toml: route.cruise_speed: must be a finite number");
  EXPECT_EQ(error_of("[obstacle]\ncenter = [nan, 3]"),
            "test.toml: obstacle.center: must be an array of 2 finite numbers");
  EXPECT_EQ(error_of("[wind]\ngust_speed = -1"), "test.toml: wind.gust_speed: must not be negative");
  EXPECT_EQ(error_of("[wind]\ngust_speed = 20"),
            "test.toml: wind.gust_speed: steady wind plus gust must be at most 15 m/s");
  EXPECT_EQ(error_of("[disturbance]\nyaw_torque_nm = 9"),
            "test.toml: disturbance.yaw_torque_nm: must be within [-5, 5] N m");
  EXPECT_EQ(error_of("[trials]\nlight = [2, 1]"), "test.toml: trials.light: must be [lo, hi] with 0 < lo <= hi");
  EXPECT_EQ(error_of("[trials]\nnoise = [-1, 1]"), "test.toml: trials.noise: must be [lo, hi] with 0 <= lo <= hi");
  EXPECT_EQ(error_of("[trials]\nspread = 1"), "test.toml: trials.spread: unknown key");
  EXPECT_EQ(error_of("[camera]\nnoise_model = \"film\""),
            "test.toml: camera.noise_model: must be \"gaussian\" or \"cmos\"");
  EXPECT_EQ(error_of("[camera]\nvignetting = 1.5"), "test.toml: camera.vignetting: must be below 1");
  EXPECT_EQ(error_of("[camera]\nreadout_s = 0.03"),
            "test.toml: camera.readout_s: exposure_s + readout_s must be below 1 / fps");
  EXPECT_EQ(error_of("[camera]\nmotion_blur = 1"), "test.toml: camera.motion_blur: must be true or false");
  EXPECT_EQ(error_of("[camera]\nae_max_gain = 0.5"), "test.toml: camera.ae_max_gain: must be at least 1");
  EXPECT_EQ(error_of("[camera]\nfull_well_e = 0"), "test.toml: camera.full_well_e: must be greater than 0");
  EXPECT_EQ(error_of("", {"avoid_spin_limit_dps=-3"}), "test.toml: control.avoid_spin_limit_dps: is below its minimum");
}

}  // namespace
}  // namespace lgmd::sim
