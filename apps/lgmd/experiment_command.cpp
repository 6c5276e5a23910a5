// `lgmd experiment fixed`: the paper's fixed-detector tests (section IV-A, Figs. 5-7) on generated stimuli:
// drifting gratings, a lateral versus an approaching object, and self-rotation over a textured panorama.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_status.hpp"
#include "lgmd/core/detector.hpp"
#include "lgmd/eval/parallel.hpp"
#include "lgmd/eval/plotting.hpp"
#include "lgmd/eval/report.hpp"
#include "lgmd/io/y4m.hpp"
#include "lgmd/stimulus/sidecar.hpp"
#include "lgmd/stimulus/stimulus.hpp"
#include "param_options.hpp"
#include "records_file.hpp"
#include "stopwatch.hpp"

namespace lgmd::cli {

namespace {

namespace fs = std::filesystem;
using stimulus::Kind;
using stimulus::StimulusOptions;

struct ExperimentOptions {
  std::string which;
  std::string output = "experiment-fixed";
  ParamOptions params;
  unsigned jobs = 0;
  bool save_clips = false;
  bool no_plots = false;
};

// One test: a stimulus and what the paper reports for its kind of stimulus.
struct Case {
  std::string id;
  int figure;  // the paper's figure number
  std::string label;
  bool expect_collision;
  std::string paper;  // what the paper describes, in a few words
  StimulusOptions stimulus;
};

struct Outcome {
  std::vector<Record> records;
  std::vector<stimulus::FrameTruth> truth;
  int contact = -1;
  int first_collision = -1;
  double max_kappa = 0.0;
  double max_ffi = 0.0;
  int spikes = 0;
  int ffi_alarms = 0;
  int suppressed = 0;  // frames with 100*kappa >= T_s that FFI kept from spiking
};

StimulusOptions base(Kind kind) {
  StimulusOptions o;
  o.kind = kind;
  o.noise_sigma = 2.0;
  o.seed = 2018;
  return o;
}

StimulusOptions grating(stimulus::Wave wave, double period, double drift) {
  StimulusOptions o = base(Kind::grating);
  o.wave = wave;
  o.period_px = period;
  o.drift_px = drift;
  o.contrast = 0.8;
  o.frames = 90;
  return o;
}

StimulusOptions approach(bool textured, bool light) {
  StimulusOptions o = base(Kind::approach);
  o.half_size = 0.25;
  o.distance = 3.0;
  o.speed = 1.5;  // contact at frame 60
  o.tail = 2;
  o.foreground = light ? 200.0 : 30.0;
  o.background = light ? 30.0 : 200.0;
  if (textured) {
    o.background_kind = stimulus::Background::textured;
    o.background = 130.0;
    o.texture_contrast = 50.0;
  }
  return o;
}

StimulusOptions lateral(double distance) {
  StimulusOptions o = base(Kind::translate);
  o.half_size = 0.25;
  o.distance = distance;
  o.speed = 1.5;
  return o;
}

StimulusOptions rotation(double rate) {
  StimulusOptions o = base(Kind::rotation);
  o.yaw_rate_deg = rate;
  o.background = 130.0;
  o.texture_contrast = 50.0;
  o.frames = 90;
  return o;
}

std::vector<Case> fixed_cases() {
  using stimulus::Wave;
  const std::string grating_paper = "LGMD excited, FFI above T_FFI inhibits the spikes: no collision";
  const std::string rotation_paper = "self-motion must not raise a collision";
  return {
      {"grating_square_p20_d1", 5, "square grating, period 20 px, 1 px/frame", false, grating_paper,
       grating(Wave::square, 20, 1)},
      {"grating_square_p20_d4", 5, "square grating, period 20 px, 4 px/frame", false, grating_paper,
       grating(Wave::square, 20, 4)},
      {"grating_square_p24_d8", 5, "square grating, period 24 px, 8 px/frame", false, grating_paper,
       grating(Wave::square, 24, 8)},
      {"grating_sine_p20_d6", 5, "sine grating, period 20 px, 6 px/frame", false, grating_paper,
       grating(Wave::sine, 20, 6)},
      {"approach_dark", 6, "dark square approaching (l = 0.25 m, 3 m at 1.5 m/s)", true,
       "approaching object: spikes build up, collision before contact", approach(false, false)},
      {"approach_light", 6, "light square approaching on dark (l = 0.25 m, 1.5 m/s)", true,
       "approaching object: spikes build up, collision before contact", approach(false, true)},
      {"approach_textured", 6, "dark square approaching over a textured background", true,
       "approaching object: spikes build up, collision before contact", approach(true, false)},
      {"lateral_1.5m", 6, "dark square passing laterally at 1.5 m, 1.5 m/s", false,
       "lateral motion: low output, no collision", lateral(1.5)},
      {"lateral_0.8m", 6, "dark square passing laterally at 0.8 m, 1.5 m/s", false,
       "lateral motion: low output, no collision", lateral(0.8)},
      {"rotation_30", 7, "camera yaw 30 deg/s over a textured panorama", false, rotation_paper, rotation(30)},
      {"rotation_90", 7, "camera yaw 90 deg/s over a textured panorama", false, rotation_paper, rotation(90)},
      {"rotation_360", 7, "camera yaw 360 deg/s over a textured panorama", false, rotation_paper, rotation(360)},
  };
}

Outcome run_case(const Case& c, const Params& params, const std::string& clip_path) {
  const stimulus::Stimulus clip(c.stimulus);
  const Size size = c.stimulus.camera.size;
  std::vector<float> workspace(Detector::workspace_floats(size));
  Expected<Detector> made = Detector::create(size, params, workspace);
  if (!made) {
    char reason[160];
    format_error(made.error(), reason, sizeof reason);
    throw ExitStatus(1, reason);
  }
  std::unique_ptr<io::Y4mWriter> writer;
  if (!clip_path.empty()) {
    writer = std::make_unique<io::Y4mWriter>(clip_path, size);
  }
  Outcome out;
  out.contact = clip.contact_frame();
  std::vector<std::uint8_t> frame;
  for (int f = 0; f < clip.frames(); ++f) {
    clip.render(f, frame);
    const FrameView view = FrameView::gray(frame.data(), size);
    if (writer) {
      writer->write(view);
    }
    const Record r = *made->step(view);
    out.records.push_back(r);
    out.truth.push_back(clip.truth(f));
    if (r.collision && out.first_collision < 0) {
      out.first_collision = f;
    }
    out.max_kappa = std::max(out.max_kappa, r.kappa);
    out.max_ffi = std::max(out.max_ffi, r.ffi);
    out.spikes += r.spike ? 1 : 0;
    out.ffi_alarms += r.ffi_alarm ? 1 : 0;
    out.suppressed += (100.0 * r.kappa >= params.T_s && r.ffi_alarm) ? 1 : 0;
  }
  if (writer) {
    writer->close();
  }
  return out;
}

// `value` with `digits` decimals.
std::string fmt(int digits, double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

bool as_paper(const Case& c, const Outcome& o) {
  if (c.expect_collision) {
    return o.first_collision >= 0 && (o.contact < 0 || o.first_collision <= o.contact);
  }
  return o.first_collision < 0;
}

// One sentence on what the model did on this case, from the numbers.
std::string observation(const Case& c, const Outcome& o, const Params& p) {
  std::string s = "max 100*kappa " + fmt(1, 100.0 * o.max_kappa) + ", max FFI " + fmt(1, o.max_ffi) + "; " +
                  std::to_string(o.spikes) + " spike frames";
  if (o.ffi_alarms > 0) {
    s += ", " + std::to_string(o.ffi_alarms) + " FFI-alarm frames (" + std::to_string(o.suppressed) +
         " with 100*kappa >= T_s inhibited)";
  }
  if (o.first_collision >= 0) {
    s += "; first collision at frame " + std::to_string(o.first_collision);
    const stimulus::FrameTruth& t = o.truth[static_cast<std::size_t>(o.first_collision)];
    if (t.has_object && c.stimulus.kind == Kind::approach) {
      s += " (d = " + fmt(2, t.distance_m) + " m, " + fmt(0, t.angular_size_deg) + " deg, " +
           std::to_string(o.contact - o.first_collision) +
           " frames = " + fmt(2, (o.contact - o.first_collision) / c.stimulus.camera.fps) + " s before contact)";
    }
  } else {
    s += "; no collision";
    if (o.max_ffi >= p.T_FFI && c.stimulus.kind == Kind::grating) {
      s += " (FFI above T_FFI)";
    }
  }
  return s;
}

void run(const ExperimentOptions& o) {
  if (o.which != "fixed") {
    throw ExitStatus(2, "unknown experiment '" + o.which + "' (available: fixed)");
  }
  const Params params = resolve_params(o.params);
  const std::vector<Case> cases = fixed_cases();
  const fs::path dir(o.output);
  fs::create_directories(dir / "records");
  if (o.save_clips) {
    fs::create_directories(dir / "clips");
  }
  const Stopwatch clock;
  std::vector<Outcome> outcomes(cases.size());
  eval::parallel_for(cases.size(), o.jobs, [&](std::size_t k) {
    const std::string clip = o.save_clips ? (dir / "clips" / (cases[k].id + ".y4m")).string() : std::string();
    outcomes[k] = run_case(cases[k], params, clip);
  });
  for (std::size_t k = 0; k < cases.size(); ++k) {
    write_records_csv((dir / "records" / (cases[k].id + ".csv")).string(), outcomes[k].records);
    std::ofstream((dir / "records" / (cases[k].id + ".json")).string())
        << stimulus::sidecar_json(stimulus::Stimulus(cases[k].stimulus)).dump(1) << '\n';
  }

  struct Figure {
    int number;
    std::string file;
    std::string title;
  };
  const std::vector<Figure> figures = {
      {5, "fig5_gratings", "Fig. 5 (fixed detector): drifting gratings, Table 1 parameters"},
      {6, "fig6_lateral_vs_approach", "Fig. 6 (fixed detector): approaching versus laterally moving object"},
      {7, "fig7_rotation", "Fig. 7 (fixed detector): self-rotation over a textured panorama"},
  };
  std::vector<std::string> written;
  if (!o.no_plots) {
    const eval::ScratchDir scratch;
    for (const Figure& figure : figures) {
      eval::RecordsPlot plot;
      plot.title = figure.title;
      plot.T_s = params.T_s;
      plot.T_FFI = params.T_FFI;
      plot.columns = 2;
      plot.dpi = 100;
      for (std::size_t k = 0; k < cases.size(); ++k) {
        if (cases[k].figure == figure.number) {
          plot.panels.push_back(
              {(dir / "records" / (cases[k].id + ".csv")).string(), cases[k].label, outcomes[k].contact});
        }
      }
      for (const char* ext : {".png", ".svg"}) {
        plot.outputs.push_back((dir / (figure.file + ext)).string());
        written.push_back(figure.file + ext);
      }
      eval::plot_records(plot, scratch.file(figure.file + ".json"));
    }
  }

  // The summary: per case what the paper describes, what we measured, and whether they agree.
  nlohmann::json json_cases = nlohmann::json::array();
  std::string md = "# Fixed-detector experiments (paper section IV-A, Figs. 5-7)\n\n";
  md +=
      "Generated by `lgmd experiment fixed`: stimuli from `lgmd stimulus` (99x72, 30 fps, 70 deg horizontal field "
      "of view, pinhole, 4x4 supersampled edges, Gaussian sensor noise sigma 2, seed 2018) run through the float "
      "detector with parameters " +
      eval::params_json(params).dump() + ". Records are in `records/`, one CSV per case with its stimulus sidecar.\n";
  int agree = 0;
  for (const Figure& figure : figures) {
    md += "\n## " + figure.title + "\n\n";
    if (!o.no_plots) {
      md += "![" + figure.file + "](" + figure.file + ".png)\n\n";
    }
    md += "| case | paper | observed | as the paper? |\n|---|---|---|---|\n";
    for (std::size_t k = 0; k < cases.size(); ++k) {
      const Case& c = cases[k];
      if (c.figure != figure.number) {
        continue;
      }
      const Outcome& out = outcomes[k];
      const bool same = as_paper(c, out);
      agree += same ? 1 : 0;
      md += "| " + c.label + " | " + c.paper + " | " + observation(c, out, params) + " | " + (same ? "yes" : "**no**") +
            " |\n";
      json_cases.push_back({{"id", c.id},
                            {"figure", c.figure},
                            {"label", c.label},
                            {"expect_collision", c.expect_collision},
                            {"frames", out.records.size()},
                            {"contact_frame", out.contact},
                            {"first_collision", out.first_collision},
                            {"max_kappa", out.max_kappa},
                            {"max_ffi", out.max_ffi},
                            {"spike_frames", out.spikes},
                            {"ffi_alarm_frames", out.ffi_alarms},
                            {"suppressed_frames", out.suppressed},
                            {"as_paper", same}});
    }
  }
  md += "\n## Verdict\n\n" + std::to_string(agree) + " of " + std::to_string(cases.size()) +
        " cases behave as the paper describes (collision before contact for approaching objects; none for gratings, "
        "lateral motion and self-rotation). Rows marked **no** are where this implementation of the specified model "
        "(spec/model.md) does not reproduce the paper's description with these stimuli.\n";
  std::ofstream(dir / "summary.md") << md;
  std::ofstream(dir / "summary.json") << nlohmann::json{{"params", eval::params_json(params)},
                                                        {"cases", json_cases},
                                                        {"as_paper", agree},
                                                        {"cases_total", cases.size()}}
                                             .dump(1)
                                      << '\n';
  std::fputs(md.c_str(), stdout);
  std::fflush(stdout);  // the table before the summary line on stderr
  std::fprintf(stderr, "lgmd experiment: %zu cases in %.1f s; wrote %s/summary.md, summary.json, records/",
               cases.size(), clock.seconds(), o.output.c_str());
  for (const std::string& file : written) {
    std::fprintf(stderr, ", %s", file.c_str());
  }
  std::fprintf(stderr, "\n");
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  auto o = std::make_shared<ExperimentOptions>();
  auto* cmd = app.add_subcommand("experiment", "Rerun the paper's experiments on generated stimuli, with figures");
  cmd->add_option("EXPERIMENT", o->which, "fixed: the fixed-detector tests of section IV-A (Figs. 5-7)")
      ->required()
      ->check(CLI::IsMember({"fixed"}));
  cmd->add_option("-o,--output", o->output, "Folder for records, figures (PNG, SVG) and summary.md")
      ->type_name("DIR")
      ->capture_default_str();
  add_param_options(*cmd, o->params);
  cmd->add_option("-j,--jobs", o->jobs, "Cases run in parallel (0 = one per hardware thread)")->capture_default_str();
  cmd->add_flag("--save-clips", o->save_clips, "Also write the stimuli as DIR/clips/*.y4m");
  cmd->add_flag("--no-plots", o->no_plots, "Records and summary only (no matplotlib needed)");
  cmd->footer(
      "Figures need python3-matplotlib (apt-get install python3-matplotlib python3-numpy).\n"
      "Examples:\n"
      "  lgmd experiment fixed -o docs/experiments\n"
      "  lgmd experiment fixed --set s_rule=rectified -o exp-rectified\n");
  cmd->callback([o] { run(*o); });
}

}  // namespace lgmd::cli
