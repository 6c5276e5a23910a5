// Host board: the QEMU board's behaviour with stdio, built on the host to compare the firmware's
// output with (same loop, same Y4M reader, same CSV text). Usage: lgmd-firmware-host CLIP.y4m
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "board.hpp"
#include "clip_board.hpp"

namespace lgmd::fw {

namespace {

std::FILE* g_input = nullptr;

std::size_t read_input(void* /*context*/, std::uint8_t* buf, std::size_t len) {
  return std::fread(buf, 1, len, g_input);
}

bool write_stdout(const char* text, std::size_t len) {
  return std::fwrite(text, 1, len, stdout) == len;
}

ClipBoard g_clip(read_input, write_stdout);

}  // namespace

Expected<Size> board_start(int argc, char** argv) {
  if (argc != 2) {
    board_finish(kUsage, "usage: lgmd-firmware-host CLIP.y4m");
  }
  g_input = std::fopen(argv[1], "rb");
  if (g_input == nullptr) {
    return Error{"input", "cannot open the file named on the command line"};
  }
  return g_clip.open();
}

Expected<bool> board_next_frame(FrameView& frame) {
  return g_clip.next_frame(frame);
}

void board_publish(const Record& record) {
  g_clip.publish(record);
}

void board_finish(int status, const char* message) {
  const bool written = g_clip.flush() && std::fflush(stdout) == 0;
  if (message != nullptr || !written) {
    std::fprintf(stderr, "lgmd-firmware: error: %s\n", message != nullptr ? message : "output: cannot write records");
    if (status == kOk) {
      status = kBadInput;
    }
  }
  std::exit(status);
}

}  // namespace lgmd::fw

extern "C" void board_fault() {
  lgmd::fw::board_finish(lgmd::fw::kFault, "fault: unexpected exception");
}
