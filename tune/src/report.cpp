#include "lgmd/tune/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "lgmd/eval/report.hpp"
#include "lgmd/tune/cmaes.hpp"

namespace lgmd::tune {

namespace {

using nlohmann::json;

json opt(const std::optional<double>& v) {
  return v ? json(*v) : json(nullptr);
}

std::string fmt(double v, int digits = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// "0.75 (3/4)", or "-" when there is no clip of that class.
std::string rate(const std::optional<double>& r, int num, int den) {
  if (!r) {
    return "-";
  }
  return fmt(*r) + " (" + std::to_string(num) + "/" + std::to_string(den) + ")";
}

std::string hit(const Metrics& m) {
  return rate(m.summary.hit_rate, m.summary.hits, m.summary.collision_clips);
}
std::string far(const Metrics& m) {
  return rate(m.summary.false_alarm_rate, m.summary.false_alarms, m.summary.non_collision_clips);
}
std::string lead(const Metrics& m) {
  if (m.summary.median_lead_s) {
    return fmt(*m.summary.median_lead_s) + " s";
  }
  if (m.summary.median_lead_frames) {
    return fmt(*m.summary.median_lead_frames, 1) + " frames";
  }
  return "-";
}

std::string value_text(const Params& p, std::size_t id) {
  const ParamInfo& info = param_table()[id];
  const double v = get_param(p, id);
  if (info.kind == ParamKind::choice) {
    return info.choices[static_cast<std::size_t>(v)];
  }
  if (info.kind == ParamKind::integer) {
    return std::to_string(static_cast<long long>(v));
  }
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string short_params(const TuneConfig& config, const Params& p) {
  std::string out;
  for (const Dimension& d : config.space.dims) {
    out += (out.empty() ? "" : ", ") + std::string(d.name()) + "=" + value_text(p, d.param);
  }
  return out;
}

// One clip's held-out result: its outcome, first onset and lead.
json clip_outcome_json(const eval::ClipResult& c) {
  return {{"outcome", eval::outcome(c)},
          {"first_onset", c.first_collision >= 0 ? json(c.first_collision) : json(nullptr)},
          {"lead_s", c.lead_s ? json(*c.lead_s) : json(nullptr)}};
}

std::string onset_text(const eval::ClipResult& c) {
  if (c.first_collision < 0) {
    return eval::outcome(c);
  }
  std::string when;
  if (c.lead_s) {
    when = *c.lead_s >= 0 ? ", " + fmt(*c.lead_s, 2) + " s before contact" : ", " + fmt(-*c.lead_s, 2) + " s after it";
  }
  return eval::outcome(c) + " (frame " + std::to_string(c.first_collision) + when + ")";
}

std::string names(const TuneResult& r, const std::vector<std::size_t>& idx) {
  std::string out;
  for (const std::size_t i : idx) {
    out += (out.empty() ? "" : ", ") + r.clips[i].name;
  }
  return out;
}

json lead_values(const std::vector<ClipOutcome>& outcomes) {
  json out = json::array();
  for (const ClipOutcome& o : outcomes) {
    if (o.result.hit && o.result.lead_frames) {
      out.push_back(o.result.lead_s ? *o.result.lead_s : *o.result.lead_frames);
    }
  }
  return out;
}

int cmaes_lambda(const TuneConfig& config) {
  return cmaes_constants(static_cast<int>(std::max<std::size_t>(config.space.dims.size(), 1)), config.search.lambda)
      .lambda;
}

std::string value_text_number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace

json metrics_json(const Metrics& m) {
  const eval::Summary& s = m.summary;
  return json{{"clips", s.clips},
              {"collision_clips", s.collision_clips},
              {"hits", s.hits},
              {"late", s.late},
              {"non_collision_clips", s.non_collision_clips},
              {"false_alarms", s.false_alarms},
              {"hit_rate", opt(s.hit_rate)},
              {"false_alarm_rate", opt(s.false_alarm_rate)},
              {"median_lead_frames", opt(s.median_lead_frames)},
              {"median_lead_s", opt(s.median_lead_s)},
              {"margin", m.margin}};
}

json tune_json(const TuneResult& r, const TuneConfig& config, const ReportHeader& header) {
  json j;
  j["manifest"] = header.manifest;
  j["resize"] = header.resize.empty() ? json(nullptr) : json(header.resize);
  j["command"] = header.command;
  j["seconds"] = header.seconds;
  j["objective"] = config.objective.text;
  j["space"] = space_to_toml(config.space);
  j["optimiser"] = {{"name", "CMA-ES"},
                    {"budget", config.search.budget},
                    {"seed", config.search.seed},
                    {"sigma0", config.search.sigma0},
                    {"lambda", cmaes_lambda(config)}};
  j["scheme"] = r.scheme;
  j["warnings"] = r.warnings;
  j["skipped"] = r.skipped;
  j["baseline"] = eval::params_json(config.baseline);
  j["best"] = eval::params_json(r.best);
  json folds = json::array();
  for (const FoldResult& f : r.folds) {
    json test = json::array();
    for (const std::size_t i : f.split.test) {
      test.push_back(r.clips[i].name);
    }
    json outcomes = json::array();
    for (std::size_t k = 0; k < f.test_best_outcomes.size(); ++k) {
      outcomes.push_back({{"clip", f.test_best_outcomes[k].result.clip.name},
                          {"tuned", clip_outcome_json(f.test_best_outcomes[k].result)},
                          {"baseline", clip_outcome_json(f.test_baseline_outcomes[k].result)}});
    }
    folds.push_back({{"test_clips", test},
                     {"test_outcomes", outcomes},
                     {"best", eval::params_json(f.search.history[f.search.best].params)},
                     {"restarts", f.search.restarts},
                     {"train_tuned", metrics_json(f.train_best)},
                     {"train_baseline", metrics_json(f.train_baseline)},
                     {"test_tuned", metrics_json(f.test_best)},
                     {"test_baseline", metrics_json(f.test_baseline)}});
  }
  j["folds"] = folds;
  j["pooled_test"] = {{"tuned", metrics_json(r.pooled_test_best)}, {"baseline", metrics_json(r.pooled_test_baseline)}};
  j["final"] = {{"train_clips", r.final_train.size()},
                {"train_tuned", metrics_json(r.final_train_best)},
                {"train_baseline", metrics_json(r.final_train_baseline)},
                {"restarts", r.final_search.restarts}};
  json candidates = json::array();
  for (const Candidate& c : r.final_search.history) {
    candidates.push_back({{"params", eval::params_json(c.params)},
                          {"generation", c.generation},
                          {"restart", c.restart},
                          {"refused", c.refused},
                          {"metrics", metrics_json(c.metrics)},
                          {"score", c.score}});
  }
  j["candidates"] = candidates;
  json sens = json::array();
  for (const SensitivityCurve& c : r.sensitivity) {
    json points = json::array();
    for (std::size_t k = 0; k < c.values.size(); ++k) {
      points.push_back({{"value", c.values[k]}, {"metrics", metrics_json(c.metrics[k])}});
    }
    sens.push_back({{"param", std::string(config.space.dims[c.dim].name())}, {"points", points}});
  }
  j["sensitivity"] = sens;
  return j;
}

std::string tune_markdown(const TuneResult& r, const TuneConfig& config, const ReportHeader& header) {
  std::ostringstream md;
  int pos = 0;
  for (const eval::Clip& c : r.clips) {
    pos += c.collision ? 1 : 0;
  }
  md << "# lgmd tune: " << header.manifest << "\n\n";
  md << "- Command: `" << header.command << "`\n";
  md << "- Clips: " << r.clips.size() << " (" << pos << " with a collision, " << r.clips.size() - pos << " without)"
     << (header.resize.empty() ? "" : ", resized to " + header.resize) << "\n";
  md << "- Split: " << r.scheme << (r.scheme == "none" ? "" : ", by clip (no clip on both sides), stratified by label")
     << "\n";
  md << "- Objective: `" << config.objective.text << "` (lexicographic), then the spike margin as a tie-breaker\n";
  md << "- Optimiser: CMA-ES (Hansen's tutorial defaults, population " << cmaes_lambda(config) << "), budget "
     << config.search.budget << " parameter sets per search, seed " << config.search.seed << "\n";
  md << "- Searched: " << config.space.dims.size() << " parameters; time " << fmt(header.seconds, 1) << " s\n\n";
  for (const std::string& w : r.warnings) {
    md << "> **WARNING:** " << w << "\n>\n";
  }
  for (const std::string& s : r.skipped) {
    md << "> **Skipped clip:** " << s << "\n>\n";
  }
  if (!r.warnings.empty() || !r.skipped.empty()) {
    md << "\n";
  }
  if (!r.folds.empty()) {
    md << "## Held-out test metrics (pooled over the test sets) beside training metrics\n\n";
    md << "| parameters | train hit rate | train false-alarm rate | test hit rate | test false-alarm rate | "
          "test median lead |\n|---|---|---|---|---|---|\n";
    // Training metrics averaged over folds are not counts; show the final training set's instead.
    md << "| baseline | " << hit(r.final_train_baseline) << " | " << far(r.final_train_baseline) << " | "
       << hit(r.pooled_test_baseline) << " | " << far(r.pooled_test_baseline) << " | " << lead(r.pooled_test_baseline)
       << " |\n";
    md << "| tuned | " << hit(r.final_train_best) << " | " << far(r.final_train_best) << " | "
       << hit(r.pooled_test_best) << " | " << far(r.pooled_test_best) << " | " << lead(r.pooled_test_best) << " |\n\n";
    md << "Training columns: the shipped search on its " << r.final_train.size()
       << " training clips. Test columns: each fold's tuned parameters on that fold's unseen clips, pooled.\n\n";
    md << "## Per fold\n\n| fold | test clips | tuned: train hit / FA | tuned: test hit / FA | baseline: test hit / "
          "FA | tuned parameters |\n|---|---|---|---|---|---|\n";
    for (std::size_t f = 0; f < r.folds.size(); ++f) {
      const FoldResult& fr = r.folds[f];
      md << "| " << f + 1 << " | " << names(r, fr.split.test) << " | " << hit(fr.train_best) << " / "
         << far(fr.train_best) << " | " << hit(fr.test_best) << " / " << far(fr.test_best) << " | "
         << hit(fr.test_baseline) << " / " << far(fr.test_baseline) << " | "
         << short_params(config, fr.search.history[fr.search.best].params) << " |\n";
    }
    md << "\n## Every clip on its test fold\n\n| clip | kind | fold | tuned | baseline |\n|---|---|---|---|---|\n";
    for (std::size_t f = 0; f < r.folds.size(); ++f) {
      const FoldResult& fr = r.folds[f];
      for (std::size_t k = 0; k < fr.test_best_outcomes.size(); ++k) {
        const eval::ClipResult& tuned = fr.test_best_outcomes[k].result;
        md << "| " << tuned.clip.name << " | " << tuned.clip.kind << " | " << f + 1 << " | " << onset_text(tuned)
           << " | " << onset_text(fr.test_baseline_outcomes[k].result) << " |\n";
      }
    }
    md << "\n";
  } else {
    md << "## Training metrics (no test split)\n\n| parameters | hit rate | false-alarm rate | median lead |\n"
          "|---|---|---|---|\n";
    md << "| baseline | " << hit(r.final_train_baseline) << " | " << far(r.final_train_baseline) << " | "
       << lead(r.final_train_baseline) << " |\n";
    md << "| tuned | " << hit(r.final_train_best) << " | " << far(r.final_train_best) << " | "
       << lead(r.final_train_best) << " |\n\n";
  }
  md << "## Shipped parameters (best.toml)\n\n";
  md << (r.scheme.rfind("held-out", 0) == 0 ? "Searched on the training set only, so the test columns above "
                                              "measure exactly these parameters.\n\n"
                                            : "Searched on all usable clips; the test columns above estimate how "
                                              "well this procedure generalises.\n\n");
  md << "| parameter | baseline | tuned | searched over |\n|---|---|---|---|\n";
  for (std::size_t id = 0; id < param_table().size(); ++id) {
    std::string range = "fixed";
    for (const Dimension& d : config.space.dims) {
      if (d.param == id) {
        if (param_table()[id].kind == ParamKind::choice) {
          range.clear();
          for (const int c : d.choices) {
            range += (range.empty() ? "" : ", ") + std::string(param_table()[id].choices[c]);
          }
        } else {
          range = "[" + value_text_number(d.lo) + ", " + value_text_number(d.hi) + "]" + (d.log_scale ? " log" : "");
        }
      }
    }
    md << "| " << param_table()[id].name << " | " << value_text(config.baseline, id) << " | " << value_text(r.best, id)
       << " | " << range << " |\n";
  }
  md << "\n## Figures\n\n";
  md << "![hit rate against false-alarm rate of every candidate](candidates.png)\n\n";
  md << "![lead times of the test hits](lead_times.png)\n\n";
  md << "![sensitivity of each parameter around the tuned set](sensitivity.png)\n";
  return md.str();
}

json candidates_plot_spec(const TuneResult& r, const std::vector<std::string>& outputs) {
  json points = json::array();
  for (const Candidate& c : r.final_search.history) {
    if (!c.refused) {
      points.push_back({opt(c.metrics.summary.false_alarm_rate), opt(c.metrics.summary.hit_rate)});
    }
  }
  const Candidate& best = r.final_search.history[r.final_search.best];
  return json{{"title", "Candidates of the final search (training clips)"},
              {"points", points},
              {"baseline",
               {opt(r.final_train_baseline.summary.false_alarm_rate), opt(r.final_train_baseline.summary.hit_rate)}},
              {"best", {opt(best.metrics.summary.false_alarm_rate), opt(best.metrics.summary.hit_rate)}},
              {"outputs", outputs}};
}

json lead_plot_spec(const TuneResult& r, const std::vector<std::string>& outputs) {
  const bool held_out = !r.folds.empty();
  const std::vector<ClipOutcome> none;
  return json{{"title", held_out ? "Lead times of the hits on held-out clips" : "Lead times of the hits (training)"},
              {"unit", "s"},
              {"tuned", lead_values(held_out ? r.pooled_test_best_outcomes : none)},
              {"baseline", lead_values(held_out ? r.pooled_test_baseline_outcomes : none)},
              {"outputs", outputs}};
}

json sensitivity_plot_spec(const TuneResult& r, const TuneConfig& config, const std::vector<std::string>& outputs) {
  json panels = json::array();
  for (const SensitivityCurve& c : r.sensitivity) {
    const Dimension& d = config.space.dims[c.dim];
    json values = json::array(), hits = json::array(), fars = json::array(), labels = json::array();
    for (std::size_t k = 0; k < c.values.size(); ++k) {
      values.push_back(c.values[k]);
      hits.push_back(opt(c.metrics[k].summary.hit_rate));
      fars.push_back(opt(c.metrics[k].summary.false_alarm_rate));
      labels.push_back(param_table()[d.param].kind == ParamKind::choice
                           ? json(param_table()[d.param].choices[static_cast<std::size_t>(c.values[k])])
                           : json(nullptr));
    }
    panels.push_back({{"param", std::string(d.name())},
                      {"values", values},
                      {"labels", labels},
                      {"log", d.log_scale},
                      {"best", get_param(r.best, d.param)},
                      {"hit_rate", hits},
                      {"false_alarm_rate", fars}});
  }
  return json{{"title", "One parameter at a time around the tuned set (training clips)"},
              {"panels", panels},
              {"outputs", outputs}};
}

}  // namespace lgmd::tune
