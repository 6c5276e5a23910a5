// Helpers of the end-to-end link tests: running the lgmd binary as a child process, pseudo-terminal
// pairs (a serial line whose far end the test holds), and the looming clip they run on.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <spawn.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace lgmd::test {

inline const std::string kLgmd = std::string(LGMD_BINARY_DIR) + "/bin/lgmd";

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A dark square looming on a light background (size growing 12 % a frame after frame 40), 90 frames
// at `fps`: spikes at frames 61-65 and a collision at 65 with Table 1.
inline std::string make_clip(const std::string& dir, int fps = 30) {
  const std::string path = dir + "/loom.y4m";
  std::ofstream out(path, std::ios::binary);
  const int w = 99;
  const int h = 72;
  out << "YUV4MPEG2 W" << w << " H" << h << " F" << fps << ":1 Ip A1:1 Cmono\n";
  for (int f = 0; f < 90; ++f) {
    out << "FRAME\n";
    const int half = static_cast<int>(3.0 * std::pow(1.12, std::max(0, f - 40)));
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const bool inside = std::abs(x - w / 2) <= half && std::abs(y - h / 2) <= half;
        out.put(static_cast<char>(inside ? 20 : 200));
      }
    }
  }
  return path;
}

// Runs `program` with `args`; stdin, stdout and stderr from/to the given files ("" = inherit).
inline pid_t spawn_program(const std::string& program, const std::vector<std::string>& args, const std::string& in,
                           const std::string& out, const std::string& err) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!in.empty()) {
    posix_spawn_file_actions_addopen(&actions, 0, in.c_str(), O_RDONLY, 0);
  }
  if (!out.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  if (!err.empty()) {
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) {
    argv.push_back(const_cast<char*>(a.c_str()));
  }
  argv.push_back(nullptr);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

inline pid_t spawn(const std::vector<std::string>& args, const std::string& in, const std::string& out,
                   const std::string& err) {
  return spawn_program(kLgmd, args, in, out, err);
}

// Exit status of `status` from waitpid, or 128 + signal.
inline int exit_code(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

inline int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return exit_code(status);
}

inline int run(const std::vector<std::string>& args, const std::string& in, const std::string& out,
               const std::string& err) {
  return wait_for(spawn(args, in, out, err));
}

// A pseudo-terminal in raw mode: a child opens `name`, the test holds the other end (`master`).
struct PtyPair {
  int master = -1;
  int slave = -1;
  std::string name;
  PtyPair() {
    char path[256] = {};
    termios raw{};
    ::cfmakeraw(&raw);
    if (::openpty(&master, &slave, path, &raw, nullptr) == 0) {
      name = path;
      // Children must not inherit the masters: a child holding one would keep the line up.
      ::fcntl(master, F_SETFD, FD_CLOEXEC);
      ::fcntl(slave, F_SETFD, FD_CLOEXEC);
    }
  }
  ~PtyPair() {
    if (master >= 0) {
      ::close(master);
    }
    ::close(slave);
  }
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;
};

}  // namespace lgmd::test
