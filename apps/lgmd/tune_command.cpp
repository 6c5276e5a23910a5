// `lgmd tune MANIFEST`: fits detector parameters to labelled clips with CMA-ES and reports, on held-out
// clips, how well they generalise; writes a params file ready for --params.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_status.hpp"
#include "lgmd/eval/manifest.hpp"
#include "lgmd/eval/parallel.hpp"
#include "lgmd/eval/plotting.hpp"
#include "lgmd/eval/report.hpp"
#include "lgmd/io/frame_source.hpp"
#include "lgmd/io/params_file.hpp"
#include "lgmd/sim/scenario.hpp"
#include "lgmd/tune/clip_cache.hpp"
#include "lgmd/tune/cross_validation.hpp"
#include "lgmd/tune/flights.hpp"
#include "lgmd/tune/report.hpp"
#include "param_options.hpp"
#include "stopwatch.hpp"

namespace lgmd::cli {

namespace {

namespace fs = std::filesystem;

struct TuneOptions {
  std::string manifest;
  std::string space;
  std::string objective{tune::kDefaultObjective};
  int budget = 200;
  std::uint64_t seed = 1;
  unsigned jobs = 0;
  int folds = 3;
  bool loo = false;
  double holdout = 0.0;
  std::string resize;
  ParamOptions params;
  std::string output = "tune";
  int sensitivity_points = 9;
  bool no_plots = false;
  bool quiet = false;
  std::string flights;  ///< --flights SCENARIO
  int runs = 8;
};

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) {
    throw ExitStatus(1, path + ": cannot write");
  }
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The options as one command line, for the report (so a run can be repeated exactly).
std::string command_line(const TuneOptions& o) {
  std::string c = "lgmd tune " + o.manifest;
  if (!o.space.empty()) c += " --space " + o.space;
  c += " --objective '" + o.objective + "' --budget " + std::to_string(o.budget) + " --seed " + std::to_string(o.seed);
  if (o.holdout > 0.0) {
    c += " --holdout " + number_text(o.holdout);
  } else if (o.loo) {
    c += " --loo";
  } else {
    c += " --folds " + std::to_string(o.folds);
  }
  if (!o.resize.empty()) c += " --resize " + o.resize;
  if (!o.params.file.empty()) c += " --params " + o.params.file;
  for (const std::string& s : o.params.sets) c += " --set " + s;
  return c + " -o " + o.output;
}

void draw(const std::string& mode, const nlohmann::json& spec, const eval::ScratchDir& scratch, bool quiet) {
  const std::string path = scratch.file(mode + ".json");
  std::ofstream(path) << spec.dump(1) << '\n';
  try {
    eval::run_plot_script(mode, path);
  } catch (const eval::PlotError& e) {
    if (!quiet) {
      std::fprintf(stderr, "lgmd tune: figure skipped: %s\n", e.what());
    }
  }
}

std::string rate_text(double r, int runs) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f (%d/%d)", r, static_cast<int>(std::lround(r * runs)), runs);
  return buf;
}

std::string metres(double m) {
  if (m < 0) {
    return "-";
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", m);
  return buf;
}

// --flights: the search over lgmd trials' randomised runs of a scenario and its obstacle-free twin.
void run_flights(const TuneOptions& o) {
  if (o.runs < 1) {
    throw ExitStatus(2, "--runs must be at least 1");
  }
  tune::FlightTuneConfig config;
  config.scenario = sim::load_scenario(o.flights);
  config.twin = tune::obstacle_free_twin(config.scenario);
  if (config.scenario.scene.obstacles.empty()) {
    throw ExitStatus(2, o.flights + ": the scenario has no obstacle, so success says nothing about detection");
  }
  config.baseline =
      o.params.file.empty() && o.params.sets.empty() ? config.scenario.detector : resolve_params(o.params);
  config.space =
      o.space.empty() ? tune::default_space(config.baseline) : tune::load_space_file(o.space, config.baseline);
  config.objective = tune::parse_objective(o.objective == tune::kDefaultObjective ? tune::kDefaultFlightObjective
                                                                                  : std::string_view(o.objective));
  config.runs = o.runs;
  config.search.budget = o.budget;
  config.search.seed = o.seed;
  config.test_seed = o.seed + 7919;
  config.jobs = o.jobs;
  const Stopwatch clock;
  if (!o.quiet) {
    config.progress = [&clock](const std::string& line) {
      std::fprintf(stderr, "lgmd tune: [%6.1f s] %s\n", clock.seconds(), line.c_str());
    };
  }
  const tune::FlightTuneResult r = tune::run_flight_tune(config);
  fs::create_directories(o.output);
  const fs::path dir(o.output);
  std::string command = "lgmd tune --flights " + o.flights + " --runs " + std::to_string(o.runs) + " --objective '" +
                        config.objective.text + "' --budget " + std::to_string(o.budget) + " --seed " +
                        std::to_string(o.seed) + " -o " + o.output;
  write_text((dir / "best.toml").string(),
             "# lgmd tune: " + command + "\n# see tune.md for the test runs\n" + io::params_to_toml(r.best));
  nlohmann::json j;
  j["command"] = command;
  j["scenario"] = config.scenario.name;
  j["runs"] = o.runs;
  j["objective"] = config.objective.text;
  j["space"] = tune::space_to_toml(config.space);
  auto flight_json = [](const tune::Metrics& m) {
    return nlohmann::json{{"success_rate", m.success_rate},
                          {"false_avoid_rate", m.false_avoid_rate},
                          {"median_detection_m", m.median_detection_m},
                          {"median_min_clearance_m", m.margin}};
  };
  j["train"] = {{"tuned", flight_json(r.train_best)}, {"baseline", flight_json(r.train_baseline)}};
  j["test"] = {{"tuned", flight_json(r.test_best)}, {"baseline", flight_json(r.test_baseline)}};
  j["best"] = eval::params_json(r.best);
  j["baseline"] = eval::params_json(config.baseline);
  nlohmann::json candidates = nlohmann::json::array();
  for (const tune::Candidate& c : r.search.history) {
    candidates.push_back(
        {{"params", eval::params_json(c.params)}, {"refused", c.refused}, {"metrics", flight_json(c.metrics)},
         {"score", c.score}});
  }
  j["candidates"] = candidates;
  write_text((dir / "tune.json").string(), j.dump(1) + "\n");
  std::string md =
      "# lgmd tune --flights " + o.flights + "\n\n- Command: `" + command + "`\n- Each parameter set flies " +
      std::to_string(o.runs) + " randomised runs (lgmd trials' draws) of `" + config.scenario.name +
      "` and of its obstacle-free twin; test runs use other draws (seed " + std::to_string(config.test_seed) +
      ")\n- Objective: `" + config.objective.text + "`, then the median least clearance\n\n";
  if (o.runs < 20) {
    md += "> **WARNING:** " + std::to_string(o.runs) + " runs per scenario: one run moves a rate by 1/" +
          std::to_string(o.runs) + "; use --runs 20 or more before trusting the rates\n\n";
  }
  md +=
      "| parameters | train success | train false avoids | test success | test false avoids | test median detection |\n"
      "|---|---|---|---|---|---|\n";
  md += "| baseline | " + rate_text(r.train_baseline.success_rate, o.runs) + " | " +
        rate_text(r.train_baseline.false_avoid_rate, o.runs) + " | " + rate_text(r.test_baseline.success_rate, o.runs) +
        " | " + rate_text(r.test_baseline.false_avoid_rate, o.runs) + " | " +
        metres(r.test_baseline.median_detection_m) + " |\n";
  md += "| tuned | " + rate_text(r.train_best.success_rate, o.runs) + " | " +
        rate_text(r.train_best.false_avoid_rate, o.runs) + " | " + rate_text(r.test_best.success_rate, o.runs) + " | " +
        rate_text(r.test_best.false_avoid_rate, o.runs) + " | " + metres(r.test_best.median_detection_m) + " |\n\n";
  md += "Tuned parameters: see best.toml.\n";
  write_text((dir / "tune.md").string(), md);
  std::fputs(md.c_str(), stdout);
  if (!o.quiet) {
    std::fprintf(stderr, "lgmd tune: %zu parameter sets flown in %.1f s; wrote %s/best.toml, tune.md, tune.json\n",
                 r.search.history.size(), clock.seconds(), o.output.c_str());
  }
}

void run(const TuneOptions& o) {
  if (o.budget < 1) {
    throw ExitStatus(2, "--budget must be at least 1");
  }
  if (o.holdout != 0.0 && !(o.holdout > 0.0 && o.holdout < 1.0)) {
    throw ExitStatus(2, "--holdout must be a fraction between 0 and 1");
  }
  if (o.folds < 0) {
    throw ExitStatus(2, "--folds must not be negative");
  }
  if (!o.flights.empty()) {
    if (!o.manifest.empty()) {
      throw ExitStatus(2, "give either MANIFEST or --flights SCENARIO, not both");
    }
    run_flights(o);
    return;
  }
  if (o.manifest.empty()) {
    throw ExitStatus(2, "MANIFEST or --flights SCENARIO is required");
  }
  tune::TuneConfig config;
  config.baseline = resolve_params(o.params);
  config.space =
      o.space.empty() ? tune::default_space(config.baseline) : tune::load_space_file(o.space, config.baseline);
  config.objective = tune::parse_objective(o.objective);
  config.search.budget = o.budget;
  config.search.seed = o.seed;
  config.jobs = o.jobs;
  config.holdout = o.holdout;
  config.sensitivity_points = o.sensitivity_points;
  const Stopwatch clock;
  if (!o.quiet) {
    config.progress = [&clock](const std::string& line) {
      std::fprintf(stderr, "lgmd tune: [%6.1f s] %s\n", clock.seconds(), line.c_str());
    };
  }
  const std::vector<eval::Clip> clips = eval::load_clips(o.manifest);
  io::OpenOptions open;
  if (!o.resize.empty()) {
    open.resize = io::parse_size(o.resize);
  }
  const std::vector<tune::CachedClip> cached = tune::cache_clips(clips, open, o.jobs);
  std::size_t readable = 0;
  for (const tune::CachedClip& c : cached) {
    readable += c.error.empty() ? 1 : 0;
  }
  if (readable == 0) {
    throw ExitStatus(1, "no clip of " + o.manifest + " could be read (first: " + cached.front().error + ")");
  }
  config.folds = o.loo ? static_cast<int>(readable) : o.folds;
  if (config.progress) {
    std::size_t bytes = 0;
    for (const tune::CachedClip& c : cached) {
      bytes += c.pixels.size();
    }
    config.progress("decoded " + std::to_string(readable) + " clips once (" + std::to_string(bytes >> 20) +
                    " MiB in memory)");
  }
  const tune::TuneResult result = tune::run_tune(cached, config);

  fs::create_directories(o.output);
  const fs::path dir(o.output);
  const tune::ReportHeader header{o.manifest, o.resize, command_line(o), clock.seconds()};
  write_text((dir / "best.toml").string(), "# lgmd tune: " + header.command + "\n# " + result.scheme +
                                               " split; see tune.md for held-out metrics\n" +
                                               io::params_to_toml(result.best));
  write_text((dir / "tune.json").string(), tune::tune_json(result, config, header).dump(1) + "\n");
  const std::string md = tune::tune_markdown(result, config, header);
  write_text((dir / "tune.md").string(), md);
  if (!o.no_plots) {
    const eval::ScratchDir scratch;
    draw("tune-candidates", tune::candidates_plot_spec(result, {(dir / "candidates.png").string()}), scratch, o.quiet);
    draw("tune-lead", tune::lead_plot_spec(result, {(dir / "lead_times.png").string()}), scratch, o.quiet);
    draw("tune-sensitivity", tune::sensitivity_plot_spec(result, config, {(dir / "sensitivity.png").string()}), scratch,
         o.quiet);
  }
  std::fputs(md.c_str(), stdout);
  std::fflush(stdout);
  for (const std::string& w : result.warnings) {
    std::fprintf(stderr, "lgmd tune: WARNING: %s\n", w.c_str());
  }
  for (const std::string& s : result.skipped) {
    std::fprintf(stderr, "lgmd tune: skipped %s\n", s.c_str());
  }
  if (!o.quiet) {
    std::fprintf(stderr, "lgmd tune: %zu clips, %s, %.1f s on %u threads; wrote %s/best.toml, tune.md, tune.json\n",
                 readable, result.scheme.c_str(), clock.seconds(), o.jobs == 0 ? eval::default_jobs() : o.jobs,
                 o.output.c_str());
  }
}

}  // namespace

void add_tune_command(CLI::App& app) {
  auto o = std::make_shared<TuneOptions>();
  auto* cmd = app.add_subcommand("tune", "Fit detector parameters to labelled clips (CMA-ES) with held-out metrics");
  cmd->add_option("MANIFEST", o->manifest,
                  "CSV manifest (path,kind,collision,contact_frame) or a folder of `lgmd stimulus` clips");
  cmd->add_option("--flights", o->flights,
                  "Tune over simulated flights of this scenario (built-in or .toml) instead of clips")
      ->type_name("SCENARIO");
  cmd->add_option("--runs", o->runs, "--flights: randomised runs per parameter set, of the scenario and of its twin")
      ->capture_default_str();
  cmd->add_option("--space", o->space, "TOML file of the searched parameters and their bounds (default: see below)")
      ->type_name("FILE");
  cmd->add_option("--objective", o->objective, "Lexicographic terms: far<=X, hit, lead, far, balanced")
      ->capture_default_str();
  cmd->add_option("--budget", o->budget, "Parameter sets evaluated per search")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the splits and the optimiser")->capture_default_str();
  cmd->add_option("-j,--jobs", o->jobs, "Threads (0 = one per hardware thread); results do not depend on it")
      ->capture_default_str();
  auto* folds = cmd->add_option("--folds", o->folds, "Stratified k-fold by clip (0 = no split)")->capture_default_str();
  auto* loo = cmd->add_flag("--loo", o->loo, "Leave-one-out (k = number of clips)");
  auto* holdout = cmd->add_option("--holdout", o->holdout, "One stratified held-out split of this fraction instead");
  folds->excludes(loo)->excludes(holdout);
  loo->excludes(holdout);
  cmd->add_option("--resize", o->resize, "Area-average every frame to WxH first (the paper's camera: 99x72)")
      ->type_name("WxH");
  add_param_options(*cmd, o->params);
  cmd->add_option("--sensitivity-points", o->sensitivity_points, "Values per parameter in the sensitivity sweeps")
      ->capture_default_str();
  cmd->add_option("-o,--output", o->output, "Folder for best.toml, tune.md, tune.json and the figures")
      ->type_name("DIR")
      ->capture_default_str();
  cmd->add_flag("--no-plots", o->no_plots, "Skip the figures");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines on stderr");
  cmd->footer(
      "Each clip is decoded once and kept in memory; every candidate runs on the cached frames. The search\n"
      "starts at the baseline (Table 1, or --params/--set) and never returns a set worse than it on its\n"
      "training clips. Clips are split by clip, stratified by label: each fold is searched on its training\n"
      "clips and scored on its unseen test clips; best.toml is then searched on all clips (k-fold) or is the\n"
      "training set's result (--holdout). Default space of model paper: T_de [20, 2000] log, C1 [0, 300],\n"
      "C2 [10, 300] log, T_s [5, 95], n_sp [1, 10], T_FFI [5, 255] log, W_I [0, 2], s_rule literal/rectified;\n"
      "the other models' spaces are in include/lgmd/tune/space.hpp and docs/models/. A space file:\n"
      "  T_de = { min = 20, max = 2000, scale = \"log\" }\n  T_s = [10, 60]\n  s_rule = [\"literal\", \"rectified\"]\n"
      "  T_FFI = 60   # fixed\n"
      "Examples:\n"
      "  lgmd tune data/manifest.csv --resize 99x72 --folds 3 -o tune-shared\n"
      "  lgmd detect clip.mp4 --resize 99x72 --params tune-shared/best.toml\n"
      "  lgmd tune --flights arena --runs 20 --budget 60 -j 2 -o tune-arena   (objective fav<=0.05,success)\n");
  cmd->callback([o] { run(*o); });
}

}  // namespace lgmd::cli
