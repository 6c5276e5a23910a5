// Shared by the plotting CLI tests: is matplotlib there, and is a file a PNG / an SVG.
#pragma once

#include <cstdlib>
#include <string>

#include "cli_runner.hpp"

namespace lgmd::test {

/// True when a Python with matplotlib is available the way the CLI looks for one.
inline bool have_matplotlib() {
  return run_shell("python3 -c 'import matplotlib' || /usr/bin/python3 -c 'import matplotlib'").status == 0;
}

inline bool is_png(const std::string& path) {
  return read_file(path).rfind("\x89PNG\r\n\x1a\n", 0) == 0;
}

inline bool is_svg(const std::string& path) {
  return read_file(path).find("<svg") != std::string::npos;
}

}  // namespace lgmd::test
