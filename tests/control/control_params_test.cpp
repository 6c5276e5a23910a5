// The control parameter registry: every field registered once, range checks, loop-rate rules.
#include "lgmd/control/control_params.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace lgmd::control {
namespace {

TEST(ControlParams, EveryFieldIsRegisteredOnceWithAValidDefault) {
  std::set<std::string> names;
  const ControlParams defaults;
  std::set<const float*> members;
  for (const ControlParamInfo& info : control_param_table()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_TRUE(members.insert(&(defaults.*(info.member))).second) << info.name;
    const float v = defaults.*(info.member);
    EXPECT_GE(v, info.min) << info.name;
    EXPECT_LE(v, info.max) << info.name;
    EXPECT_NE(std::string(info.description), "");
  }
  // Every member of the struct is a float and is in the table.
  EXPECT_EQ(control_param_table().size() * sizeof(float), sizeof(ControlParams));
  EXPECT_TRUE(validate(defaults).ok());
}

TEST(ControlParams, SetChecksNameAndRange) {
  ControlParams p;
  EXPECT_TRUE(set_control_param(p, "cruise_speed_m_s", 0.5f).ok());
  EXPECT_FLOAT_EQ(p.cruise_speed_m_s, 0.5f);
  EXPECT_FALSE(set_control_param(p, "no_such", 1.0f).ok());
  const Expected<bool> bad = set_control_param(p, "cruise_speed_m_s", -1.0f);
  ASSERT_FALSE(bad.ok());
  EXPECT_STREQ(bad.error().subject, "cruise_speed_m_s");
  EXPECT_FLOAT_EQ(p.cruise_speed_m_s, 0.5f);
  EXPECT_FALSE(set_control_param(p, "avoid_side", 0.5f).ok());
  EXPECT_FALSE(set_control_param(p, "rate_kp", 1.0f / 0.0f).ok());
}

TEST(ControlParams, RateLoopMustBeAtLeastFourTimesTheAngleLoop) {
  ControlParams p;
  p.angle_loop_hz = 250.0f;  // only 2x
  EXPECT_FALSE(validate(p).ok());
  p.angle_loop_hz = 125.0f;  // 4x
  p.position_loop_hz = 125.0f;
  EXPECT_TRUE(validate(p).ok());
  p.angle_loop_hz = 120.0f;  // 500/120 not integral
  EXPECT_FALSE(validate(p).ok());
}

}  // namespace
}  // namespace lgmd::control
