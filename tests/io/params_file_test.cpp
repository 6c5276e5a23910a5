// TOML parameter files and --set assignments: every name, type and range error is reported.
#include "lgmd/io/params_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace lgmd::io {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParamsError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ParamsFile, PrintedDefaultsParseBackToTable1) {
  EXPECT_EQ(parse_params_toml(params_to_toml(Params{}), "defaults"), Params{});
  Params p;
  p.T_s = 27.5;
  p.n_sp = 3;
  p.s_rule = SRule::rectified;
  EXPECT_EQ(parse_params_toml(params_to_toml(p), "p"), p);
  const std::string text = params_to_toml(Params{});
  EXPECT_NE(text.find("T_s = 35.0"), std::string::npos);
  EXPECT_NE(text.find("n_sp = 5\n"), std::string::npos);
  EXPECT_NE(text.find("s_rule = \"literal\""), std::string::npos);
  EXPECT_NE(text.find("# spiking threshold"), std::string::npos);
}

TEST(ParamsFile, FileOverridesOnlyWhatItNames) {
  const Params p = parse_params_toml("T_s = 30\n[detector]\nC1 = 60.5\n", "f.toml");
  Params expected;
  expected.T_s = 30;
  expected.C1 = 60.5;
  EXPECT_EQ(p, expected);
}

TEST(ParamsFile, ErrorsNameFileLineAndReason) {
  EXPECT_EQ(error_of([] { parse_params_toml("T_s = 30\nT_x = 1\n", "f.toml"); }),
            "f.toml:2: unknown parameter 'T_x' (known: W_I, C_w, T_FFI, T_de, T_s, n_ref, n_sp, C1, C2, s_rule, model, "
            "decision, n_window, spike_decay; each model's own: docs/models/)");
  EXPECT_EQ(error_of([] { parse_params_toml("T_s = -1\n", "f.toml"); }), "f.toml:1: T_s: must not be negative");
  EXPECT_EQ(error_of([] { parse_params_toml("C2 = 0\n", "f.toml"); }), "f.toml:1: C2: must be greater than 0");
  EXPECT_EQ(error_of([] { parse_params_toml("n_sp = 2.5\n", "f.toml"); }), "f.toml:1: n_sp: must be an integer");
  EXPECT_EQ(error_of([] { parse_params_toml("T_s = nan\n", "f.toml"); }), "f.toml:1: T_s: must be a finite number");
  EXPECT_EQ(error_of([] { parse_params_toml("T_s = \"high\"\n", "f.toml"); }), "f.toml:1: T_s: must be a number");
  EXPECT_EQ(error_of([] { parse_params_toml("s_rule = 1\n", "f.toml"); }),
            "f.toml:1: s_rule: must be a string (literal or rectified)");
  EXPECT_EQ(error_of([] { parse_params_toml("s_rule = \"both\"\n", "f.toml"); }),
            "f.toml:1: s_rule: must be literal or rectified");
  EXPECT_NE(error_of([] { parse_params_toml("T_s = = 3\n", "f.toml"); }).find("f.toml:1:"), std::string::npos);
  EXPECT_EQ(error_of([] { load_params_file("/nonexistent/p.toml"); }),
            "/nonexistent/p.toml: cannot open parameter file");
}

TEST(ParamsFile, AModelStartsFromItsDefaultsWhereverItsKeyStands) {
  const Params after = parse_params_toml("T_s = 40\nmodel = \"onoff\"\nsfa_tau = 12\n", "f.toml");
  Params expected = default_params(Model::onoff);
  expected.T_s = 40;
  expected.sfa_tau = 12;
  EXPECT_EQ(after, expected);
  EXPECT_EQ(parse_params_toml("[detector]\nmodel = \"horn\"\nhorn_tau = 20\n", "f.toml").horn_tau, 20.0);
  // --set applies in order: choosing a model resets to its defaults.
  Params p;
  apply_param_assignment(p, "T_s=20");
  apply_param_assignment(p, "model=dlgmd");
  EXPECT_EQ(p, default_params(Model::dlgmd));
  apply_param_assignment(p, "dlgmd_a=2");
  EXPECT_EQ(p.dlgmd_a, 2.0);
}

TEST(ParamsFile, ModelErrorsNameTheParameterAndTheModel) {
  EXPECT_EQ(error_of([] { parse_params_toml("model = \"onoff\"\nW_I = 2\n", "f.toml"); }).substr(0, 49),
            "f.toml:2: W_I: not a parameter of model onoff (it");
  EXPECT_EQ(error_of([] { parse_params_toml("sfa_tau = 2\n", "f.toml"); }).substr(0, 53),
            "f.toml:1: sfa_tau: not a parameter of model paper (it");
  EXPECT_EQ(error_of([] { parse_params_toml("model = \"lgmd2\"\n", "f.toml"); }),
            "f.toml:1: model: must be paper, onoff, adaptive, dlgmd, horn or lplc2");
  EXPECT_EQ(error_of([] { parse_params_toml("model = 1\n", "f.toml"); }),
            "f.toml:1: model: must be a string (paper, onoff, adaptive, dlgmd, horn or lplc2)");
  EXPECT_EQ(error_of([] { parse_params_toml("model = \"horn\"\nhorn_tau = -1\n", "f.toml"); }),
            "f.toml:2: horn_tau: must be greater than 0");
  Params p;
  EXPECT_EQ(error_of([&] { apply_param_assignment(p, "onoff_dc=0.2"); }).substr(0, 51),
            "--set: onoff_dc: not a parameter of model paper (it");
}

TEST(ParamsFile, EveryModelsPrintedParametersParseBack) {
  for (int m = 0; m < kModelCount; ++m) {
    Params p = default_params(static_cast<Model>(m));
    p.T_s = 42.5;
    p.decision = DecisionRule::window;
    const std::string text = params_to_toml(p);
    EXPECT_EQ(parse_params_toml(text, "printed"), p) << text;
  }
  // The paper's file lists only Table 1 and s_rule while the later parameters keep their defaults.
  EXPECT_EQ(params_to_toml(Params{}).find("decision"), std::string::npos);
  EXPECT_NE(params_to_toml(default_params(Model::horn)).find("horn_tau = 30"), std::string::npos);
  EXPECT_EQ(params_to_toml(default_params(Model::horn)).find("W_I"), std::string::npos);
}

TEST(ParamsFile, IdsAndValueTextWithoutRangeChecks) {
  EXPECT_EQ(param_id("T_s"), 4U);
  EXPECT_EQ(error_of([] { param_id("T_x", "here: "); }).substr(0, 47),
            "here: unknown parameter 'T_x' (known: W_I, C_w,");
  EXPECT_EQ(parse_param_value(4, "40.5"), 40.5);
  EXPECT_EQ(parse_param_value(4, "-1"), -1.0);  // out of range: for the detector to refuse
  EXPECT_TRUE(std::isnan(parse_param_value(4, "nan")));
  EXPECT_EQ(parse_param_value(9, "rectified"), 1.0);
  EXPECT_EQ(parse_param_value(9, "0"), 0.0);
  EXPECT_EQ(error_of([] { parse_param_value(4, "4 0"); }), "T_s: '4 0' is not a number");
  EXPECT_EQ(error_of([] { parse_param_value(9, "straight", "x "); }),
            "x s_rule: 'straight' is not one of literal, rectified");
}

TEST(ParamsFile, Assignments) {
  Params p;
  apply_param_assignment(p, "T_s=30");
  apply_param_assignment(p, "s_rule=rectified");
  apply_param_assignment(p, "n_sp=2");
  EXPECT_EQ(p.T_s, 30);
  EXPECT_EQ(p.s_rule, SRule::rectified);
  EXPECT_EQ(p.n_sp, 2);
  EXPECT_EQ(error_of([&] { apply_param_assignment(p, "T_s"); }), "--set: expected NAME=VALUE, got 'T_s'");
  EXPECT_EQ(error_of([&] { apply_param_assignment(p, "T_s=abc"); }), "--set T_s: 'abc' is not a number");
  EXPECT_EQ(error_of([&] { apply_param_assignment(p, "T_s=3x"); }), "--set T_s: '3x' is not a number");
  EXPECT_EQ(error_of([&] { apply_param_assignment(p, "T_s=nan"); }), "--set: T_s: must be a finite number");
  EXPECT_EQ(error_of([&] { apply_param_assignment(p, "T_s=inf"); }), "--set: T_s: must be a finite number");
  EXPECT_EQ(error_of([&] { apply_param_assignment(p, "n_sp=0"); }), "--set: n_sp: is below its minimum");
  EXPECT_EQ(error_of([&] { apply_param_assignment(p, "bogus=1"); }).substr(0, 33), "--set: unknown parameter 'bogus' ");
  EXPECT_EQ(p.T_s, 30) << "failed assignments leave the parameters unchanged";
}

}  // namespace
}  // namespace lgmd::io
