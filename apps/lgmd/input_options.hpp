// The input options shared by every command that reads frames: --resize, --yuyv, --size, --fps.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "lgmd/io/frame_source.hpp"

namespace lgmd::cli {

struct InputOptions {
  std::string resize;      ///< --resize WxH
  bool yuyv = false;       ///< --yuyv
  std::string yuyv_size;   ///< --size WxH (with --yuyv)
  double yuyv_fps = 30.0;  ///< --fps (with --yuyv)
};

/// Adds the input options to `command`.
void add_input_options(CLI::App& command, InputOptions& options);

/// Turns the options into io::OpenOptions; throws io::InputError on a bad size.
io::OpenOptions open_options(const InputOptions& options);

}  // namespace lgmd::cli
