// QEMU board (netduinoplus2): the clip named by -append is read by semihosting, records go to the
// host's stdout, errors to its stderr, and the exit status to QEMU's own (SYS_EXIT_EXTENDED).
#include <cstdint>
#include <cstring>

#include "board.hpp"
#include "clip_board.hpp"
#include "semihosting.h"

namespace lgmd::fw {

namespace {

int g_input = -1;
int g_stdout = -1;

std::size_t read_input(void* /*context*/, std::uint8_t* buf, std::size_t len) {
  return sh_read(g_input, buf, len);
}

bool write_stdout(const char* text, std::size_t len) {
  return sh_write(g_stdout, text, len) == 0;
}

ClipBoard g_clip(read_input, write_stdout);

bool g_stats = false;  // "--stats" after the clip: report the stack high-water mark on stderr

// The first argument after the kernel's name ("" if none), NUL-terminated; sets g_stats.
const char* clip_argument(char* line) {
  char* at = line;
  while (*at == ' ') ++at;
  while (*at != ' ' && *at != '\0') ++at;  // the kernel (ELF) name
  while (*at == ' ') ++at;
  char* end = at;
  while (*end != ' ' && *end != '\0' && *end != '\n') ++end;
  if (*end != '\0') {
    *end = '\0';
    g_stats = std::strstr(end + 1, "--stats") != nullptr;
  }
  return at;
}

void put_number(int handle, std::uint32_t value) {
  char text[12];
  int n = 0;
  do {
    text[n++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  while (n > 0) sh_write(handle, &text[--n], 1);
}

}  // namespace

Expected<Size> board_start(int /*argc*/, char** /*argv*/) {
  g_stdout = sh_open_console(0);
  static char line[512];
  if (sh_command_line(line, sizeof line) != 0) {
    board_finish(kUsage, "usage: qemu-system-arm ... -kernel lgmd-firmware.elf -append CLIP.y4m");
  }
  const char* path = clip_argument(line);
  if (*path == '\0') {
    board_finish(kUsage, "usage: qemu-system-arm ... -kernel lgmd-firmware.elf -append CLIP.y4m");
  }
  g_input = sh_open_read(path);
  if (g_input < 0) {
    return Error{"input", "cannot open the file named by -append"};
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
  const bool written = g_clip.flush();
  if (g_stats) {
    const int err = sh_open_console(1);
    sh_write(err, "lgmd-firmware: stack bytes used: ", 33);
    put_number(err, stack_bytes_used());
    sh_write(err, "\n", 1);
  }
  if (message != nullptr || !written) {
    const int err = sh_open_console(1);
    const char* text = message != nullptr ? message : "output: cannot write records";
    sh_write(err, "lgmd-firmware: error: ", 22);
    sh_write(err, text, std::strlen(text));
    sh_write(err, "\n", 1);
    if (status == kOk) {
      status = kBadInput;
    }
  }
  sh_exit(status);
}

}  // namespace lgmd::fw

extern "C" void board_fault() {
  lgmd::fw::board_finish(lgmd::fw::kFault, "fault: unexpected exception");
}
