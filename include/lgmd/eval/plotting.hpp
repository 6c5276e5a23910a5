// Figures through matplotlib: the CLI writes a JSON spec and runs plots/lgmd_plot.py on it.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace lgmd::eval {

/// Plotting is unavailable or failed. what() is one line and says how to fix a missing dependency.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where lgmd_plot.py is: $LGMD_PLOT_SCRIPT, next to the running binary, <binary>/../share/lgmd/, or the
/// source tree the binary was built from (compile definition). Throws PlotError naming the places tried.
std::string find_plot_script();

/// A Python 3 interpreter that imports matplotlib and numpy: $LGMD_PYTHON, python3 on PATH, /usr/bin/python3.
/// Throws PlotError "... apt-get install python3-matplotlib python3-numpy" when there is none.
std::string find_python();

/// Runs `python lgmd_plot.py MODE SPEC` and waits; throws PlotError if it cannot start or fails.
void run_plot_script(const std::string& mode, const std::string& spec_path);

/// One panel of a records figure.
struct RecordsPanel {
  std::string csv;    ///< records CSV (the `lgmd detect` format)
  std::string label;  ///< panel title
  int contact = -1;   ///< contact frame to mark, -1 for none
};

/// A figure of 100*kappa and FFI against time, with T_s and T_FFI, spikes, first collision and contact.
struct RecordsPlot {
  std::string title;
  double fps = 30.0;
  double T_s = 35.0;
  double T_FFI = 90.0;
  int columns = 1;
  int dpi = 120;
  std::vector<RecordsPanel> panels;
  std::vector<std::string> outputs;  ///< .png and/or .svg paths
};

/// Writes the spec to `spec_path` and draws the figure.
void plot_records(const RecordsPlot& plot, const std::string& spec_path);

/// Input and P, S, G maps of chosen frames; `maps` holds, per frame, 4 float32 maps (L, P, S, G) of
/// height x width, little-endian, row-major.
struct LayersPlot {
  std::string title;
  int width = 0;
  int height = 0;
  std::vector<int> frames;
  std::string maps;
  int dpi = 120;
  std::vector<std::string> outputs;
};

/// A fresh folder under the system's temporary directory for plot specs and data, removed on destruction.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  /// The path of `name` inside the folder.
  [[nodiscard]] std::string file(const std::string& name) const;

 private:
  std::string path_;
};

/// Writes the spec to `spec_path` and draws the figure.
void plot_layers(const LayersPlot& plot, const std::string& spec_path);

}  // namespace lgmd::eval
