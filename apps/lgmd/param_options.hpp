// The --params FILE and --set NAME=VALUE options shared by every command that runs the detector.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "lgmd/core/params.hpp"

namespace lgmd::cli {

struct ParamOptions {
  std::string file;               ///< --params FILE (TOML)
  std::vector<std::string> sets;  ///< --set NAME=VALUE, applied after the file, in order
};

/// Adds --params and --set to `command`.
void add_param_options(CLI::App& command, ParamOptions& options);

/// Table 1, then the file, then each --set. Throws io::ParamsError with a one-line reason.
Params resolve_params(const ParamOptions& options);

}  // namespace lgmd::cli
