#include "input_options.hpp"

namespace lgmd::cli {

void add_input_options(CLI::App& command, InputOptions& options) {
  command.add_option("--resize", options.resize, "Area-average every frame to WxH (the paper's is 99x72)")
      ->type_name("WxH");
  command.add_flag("--yuyv", options.yuyv, "INPUT is raw YUYV (YUV 4:2:2) frames, as from an OV7670 camera");
  command.add_option("--size", options.yuyv_size, "Frame size of raw --yuyv input")->type_name("WxH");
  command.add_option("--fps", options.yuyv_fps, "Frame rate of raw --yuyv input")->capture_default_str();
}

io::OpenOptions open_options(const InputOptions& options) {
  io::OpenOptions open;
  open.yuyv = options.yuyv;
  open.yuyv_fps = options.yuyv_fps;
  if (!options.yuyv_size.empty()) {
    if (!options.yuyv) {
      throw io::InputError("--size applies to raw --yuyv input only (use --resize to scale)");
    }
    open.yuyv_size = io::parse_size(options.yuyv_size);
  }
  if (options.yuyv && !open.yuyv_size) {
    throw io::InputError("--yuyv needs --size WxH (raw frames carry no header)");
  }
  if (!options.resize.empty()) {
    open.resize = io::parse_size(options.resize);
  }
  return open;
}

}  // namespace lgmd::cli
