// The ground-truth sidecar carries the kind, per-frame truth, contact frame and every option.
#include "lgmd/stimulus/sidecar.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lgmd::stimulus {
namespace {

TEST(Sidecar, ApproachCarriesPerFrameTruthAndContact) {
  StimulusOptions o;
  o.kind = Kind::approach;
  o.distance = 2.0;
  o.speed = 2.0;
  o.seed = 9;
  const Stimulus stimulus(o);
  const nlohmann::json j = sidecar_json(stimulus);
  EXPECT_EQ(j["format"], "lgmd-stimulus");
  EXPECT_EQ(j["kind"], "approach");
  EXPECT_EQ(j["width"], 99);
  EXPECT_EQ(j["height"], 72);
  EXPECT_EQ(j["fps"], 30.0);
  EXPECT_EQ(j["fov_deg"], 70.0);
  EXPECT_EQ(j["contact_frame"], 30);
  EXPECT_EQ(j["collision"], true);
  EXPECT_EQ(j["seed"], 9);
  EXPECT_EQ(j["frames"], 31);
  ASSERT_EQ(j["distance_m"].size(), 31u);
  ASSERT_EQ(j["angular_size_deg"].size(), 31u);
  EXPECT_NEAR(j["distance_m"][15].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(j["angular_size_deg"][15].get<double>(), 2.0 * std::atan(0.25) * 180.0 / 3.141592653589793, 1e-9);
  EXPECT_EQ(j["options"]["shape"], "square");
  EXPECT_EQ(j["options"]["half_size_m"], 0.25);
}

TEST(Sidecar, KindsWithoutAnObjectHaveNullTruthAndNoContact) {
  StimulusOptions o;
  o.kind = Kind::grating;
  o.frames = 5;
  const nlohmann::json j = sidecar_json(Stimulus(o));
  EXPECT_EQ(j["contact_frame"], -1);
  EXPECT_EQ(j["collision"], false);
  ASSERT_EQ(j["distance_m"].size(), 5u);
  EXPECT_TRUE(j["distance_m"][0].is_null());
  EXPECT_EQ(j["options"]["wave"], "square");
}

TEST(Sidecar, PathReplacesTheExtension) {
  EXPECT_EQ(sidecar_path("out/a.y4m"), "out/a.json");
  EXPECT_EQ(sidecar_path("clip"), "clip.json");
}

}  // namespace
}  // namespace lgmd::stimulus
