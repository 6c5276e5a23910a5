// Host board: the QEMU board's behaviour with stdio, built on the host to compare the firmware's
// output with (same loop, same Y4M reader, same CSV text). Usage: lgmd-firmware-host CLIP.y4m
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "board.hpp"
#include "record_output.hpp"
#include "y4m_stream.hpp"

namespace lgmd::fw {

namespace {

std::FILE* g_input = nullptr;
std::uint8_t g_luma[99 * 72];
Size g_size{};

std::size_t read_input(void* /*context*/, std::uint8_t* buf, std::size_t len) {
  return std::fread(buf, 1, len, g_input);
}

bool write_stdout(const char* text, std::size_t len) {
  return std::fwrite(text, 1, len, stdout) == len;
}

Y4mStream g_stream(read_input, nullptr);
CsvOutput g_csv(write_stdout);

}  // namespace

Expected<Size> board_start(int argc, char** argv) {
  if (argc != 2) {
    board_finish(kUsage, "usage: lgmd-firmware-host CLIP.y4m");
  }
  g_input = std::fopen(argv[1], "rb");
  if (g_input == nullptr) {
    return Error{"input", "cannot open the file named on the command line"};
  }
  Expected<Size> size = g_stream.open();
  if (!size) {
    return size;
  }
  if (static_cast<std::size_t>(size->width) * static_cast<std::size_t>(size->height) > sizeof g_luma) {
    return Error{"frame size", "is too large for the firmware's 99x72 buffers"};
  }
  g_size = *size;
  g_csv.header();
  return size;
}

Expected<bool> board_next_frame(FrameView& frame) {
  Expected<bool> got = g_stream.next(g_luma, sizeof g_luma);
  if (got && *got) {
    frame = FrameView::gray(g_luma, g_size);
  }
  return got;
}

void board_publish(const Record& record) {
  g_csv.record(record);
}

void board_finish(int status, const char* message) {
  const bool written = g_csv.flush() && std::fflush(stdout) == 0;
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
