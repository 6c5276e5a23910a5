// Parameter registry and validation: bad values are refused with a reason, never accepted.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "lgmd/core/detector.hpp"

namespace lgmd {
namespace {

std::string message(const Error& e) {
  char buf[128];
  format_error(e, buf, sizeof buf);
  return buf;
}

Expected<Detector> make(Size size, const Params& p) {
  static std::vector<float> ws(Detector::workspace_floats({100, 100}));
  return Detector::create(size, p, ws);
}

TEST(Params, Table1Defaults) {
  const Params p;
  EXPECT_EQ(p.W_I, 1.0);
  EXPECT_EQ(p.C_w, 4.0);
  EXPECT_EQ(p.T_FFI, 90.0);
  EXPECT_EQ(p.T_de, 500.0);
  EXPECT_EQ(p.T_s, 35.0);
  EXPECT_EQ(p.n_ref, 7128.0);
  EXPECT_EQ(p.n_sp, 5);
  EXPECT_EQ(p.C1, 150.0);
  EXPECT_EQ(p.C2, 80.0);
  EXPECT_EQ(p.s_rule, SRule::literal);
  EXPECT_TRUE(validate(p).ok());
}

TEST(Params, RegistryNamesAreModelNames) {
  std::vector<std::string> names;
  for (const ParamInfo& info : param_table()) {
    names.emplace_back(info.name);
  }
  // Table 1, then s_rule, then the later parameters: the ids are the link protocol's, so this order is fixed.
  EXPECT_EQ(
      names,
      (std::vector<std::string>{
          "W_I",        "C_w",        "T_FFI",         "T_de",          "T_s",           "n_ref",         "n_sp",
          "C1",         "C2",         "s_rule",        "model",         "decision",      "n_window",      "spike_decay",
          "onoff_dc",   "onoff_w_on", "onoff_w_off",   "onoff_tau",     "onoff_w_onoff", "onoff_c_sig",   "sfa_tau",
          "sfa_T",      "adapt_T",    "adapt_tau_ffi", "adapt_tau_e",   "dlgmd_sigma_e", "dlgmd_sigma_i", "dlgmd_a",
          "dlgmd_rho1", "dlgmd_rho2", "dlgmd_T_g",     "dlgmd_T_g_max", "dlgmd_k",       "horn_tau",      "lplc_sigma",
          "lplc_base",  "lplc_k"}));
  EXPECT_EQ(find_param("nope"), nullptr);
}

TEST(Params, GetAndSetRoundTrip) {
  Params p;
  for (std::size_t id = 0; id < param_table().size(); ++id) {
    const double v = get_param(p, id);
    ASSERT_TRUE(set_param(p, id, v).ok()) << param_table()[id].name;
    EXPECT_EQ(get_param(p, id), v);
  }
  EXPECT_TRUE(set_param_choice(p, 9, "rectified").ok());
  EXPECT_EQ(p.s_rule, SRule::rectified);
  EXPECT_FALSE(set_param_choice(p, 9, "sideways").ok());
}

struct BadCase {
  const char* name;
  double value;
  const char* expected;
};

TEST(Params, BadValuesAreRejectedWithAReason) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const BadCase cases[] = {
      {"W_I", nan, "W_I: must be a finite number"},  {"T_s", inf, "T_s: must be a finite number"},
      {"C1", -inf, "C1: must be a finite number"},   {"T_FFI", -1, "T_FFI: must not be negative"},
      {"T_de", -0.5, "T_de: must not be negative"},  {"T_s", -3, "T_s: must not be negative"},
      {"T_s", 101, "T_s: is above its maximum"},     {"n_sp", 0, "n_sp: is below its minimum"},
      {"n_sp", 2.5, "n_sp: must be an integer"},     {"C2", 0, "C2: must be greater than 0"},
      {"C_w", 0, "C_w: must be greater than 0"},     {"n_ref", -7128, "n_ref: must be greater than 0"},
      {"s_rule", 2, "s_rule: is above its maximum"},
  };
  for (const BadCase& c : cases) {
    Params p;
    const ParamInfo* info = find_param(c.name);
    ASSERT_NE(info, nullptr);
    const auto id = static_cast<std::size_t>(info - param_table().data());
    const Params before = p;
    const Expected<bool> r = set_param(p, id, c.value);
    ASSERT_FALSE(r.ok()) << c.name << "=" << c.value;
    EXPECT_EQ(message(r.error()), c.expected);
    EXPECT_EQ(p, before) << "a refused value must leave the parameters unchanged";
  }
}

TEST(Params, CreateRejectsBadParamsAndSizes) {
  Params p;
  p.C2 = 0;
  EXPECT_EQ(message(make({10, 10}, p).error()), "C2: must be greater than 0");
  p = Params{};
  p.n_sp = 0;
  EXPECT_FALSE(make({10, 10}, p).ok());
  p = Params{};
  p.T_FFI = std::nan("");
  EXPECT_FALSE(make({10, 10}, p).ok());
  EXPECT_EQ(message(make({4, 10}, Params{}).error()), "frame size: must be at least 5 x 5");
  EXPECT_FALSE(make({10, 4}, Params{}).ok());
  EXPECT_FALSE(make({0, 0}, Params{}).ok());
  EXPECT_FALSE(make({-5, 10}, Params{}).ok());
  EXPECT_FALSE(make({9000, 5}, Params{}).ok());
  EXPECT_TRUE(make({5, 5}, Params{}).ok());
  std::vector<float> tiny(3);
  EXPECT_FALSE(Detector::create({10, 10}, Params{}, tiny).ok());
}

TEST(Params, SetParamsLiveRejectsInvalid) {
  std::vector<float> ws(Detector::workspace_floats({6, 6}));
  Detector d = *Detector::create({6, 6}, Params{}, ws);
  Params p;
  p.T_s = 20;
  EXPECT_TRUE(d.set_params(p).ok());
  EXPECT_EQ(d.params().T_s, 20);
  p.T_s = -1;
  EXPECT_FALSE(d.set_params(p).ok());
  EXPECT_EQ(d.params().T_s, 20);
}

TEST(Params, HashTellsParameterSetsApart) {
  Params a;
  Params b;
  EXPECT_EQ(param_hash(a), param_hash(b));
  b.T_s = 36;
  EXPECT_NE(param_hash(a), param_hash(b));
}

}  // namespace
}  // namespace lgmd

namespace lgmd {
namespace {

TEST(Params, ModelDefaultsChangeOnlyWhatTheModelUses) {
  for (int m = 0; m < kModelCount; ++m) {
    const auto model = static_cast<Model>(m);
    const Params p = default_params(model);
    EXPECT_EQ(p.model, model);
    EXPECT_TRUE(validate(p).ok()) << model_name(model);
    for (std::size_t id = 0; id < param_table().size(); ++id) {
      if (!used_by(param_table()[id], model)) {
        EXPECT_EQ(get_param(p, id), get_param(Params{}, id)) << model_name(model) << " " << param_table()[id].name;
      }
    }
  }
  EXPECT_EQ(default_params(Model::paper), Params{});
  EXPECT_EQ(default_params(Model::onoff).T_de, 30.0);
}

TEST(Params, AParameterOfAnotherModelIsRefusedByName) {
  Params p = default_params(Model::onoff);
  p.W_I = 2.0;  // the paper's inhibition coefficient
  Expected<bool> ok = validate(p);
  ASSERT_FALSE(ok.ok());
  EXPECT_STREQ(ok.error().subject, "W_I");
  Params q;
  q.sfa_tau = 10.0;  // an onoff parameter with model = paper
  ok = validate(q);
  ASSERT_FALSE(ok.ok());
  EXPECT_STREQ(ok.error().subject, "sfa_tau");
}

TEST(Params, ModelAndDecisionAreChoices) {
  Params p;
  const std::size_t model = static_cast<std::size_t>(find_param("model") - param_table().data());
  EXPECT_TRUE(set_param_choice(p, model, "dlgmd").ok());
  EXPECT_EQ(p.model, Model::dlgmd);
  const Expected<bool> bad = set_param_choice(p, model, "lgmd2");
  ASSERT_FALSE(bad.ok());
  EXPECT_STREQ(bad.error().problem, "must be paper, onoff, adaptive, dlgmd, horn or lplc2");
  const std::size_t decision = static_cast<std::size_t>(find_param("decision") - param_table().data());
  EXPECT_STREQ(set_param_choice(p, decision, "sometimes").error().problem, "must be consecutive, window or leaky");
}

TEST(Params, HashOfTable1ParametersIsUnchangedByTheLaterOnes) {
  // The heartbeat hash of Table 1 (pinned in docs/link-protocol.md's worked example) stays what it was.
  Params p;
  const std::uint32_t table1 = param_hash(p);
  p.decision = DecisionRule::window;
  EXPECT_NE(param_hash(p), table1);
  p.decision = DecisionRule::consecutive;
  EXPECT_EQ(param_hash(p), table1);
  EXPECT_NE(param_hash(default_params(Model::onoff)), param_hash(default_params(Model::adaptive)));
}

}  // namespace
}  // namespace lgmd
