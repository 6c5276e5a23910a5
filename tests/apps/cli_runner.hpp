// Runs the built lgmd binary (or any shell command) and captures its exit status, stdout and stderr.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "support/temp_dir.hpp"

namespace lgmd::test {

struct CommandResult {
  int status = -1;  ///< exit status, or 128 + signal
  std::string out;
  std::string err;
};

/// Path of the lgmd CLI in this build.
inline std::string lgmd_binary() { return std::string(LGMD_BINARY_DIR) + "/bin/lgmd"; }

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `command` with /bin/sh (stdin from /dev/null unless the command redirects it).
inline CommandResult run_shell(const std::string& command) {
  const TempDir tmp;
  const std::string err_path = tmp.file("stderr");
  const std::string full = "(" + command + ") </dev/null 2>'" + err_path + "'";
  CommandResult result;
  std::FILE* pipe = popen(full.c_str(), "r");
  if (pipe == nullptr) {
    return result;
  }
  std::array<char, 65536> buf{};
  std::size_t got = 0;
  while ((got = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) {
    result.out.append(buf.data(), got);
  }
  const int raw = pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  result.err = read_file(err_path);
  return result;
}

/// Runs lgmd with `args` (already shell-quoted where needed).
inline CommandResult run_lgmd(const std::string& args) { return run_shell("'" + lgmd_binary() + "' " + args); }

/// Number of '\n'-terminated lines in `text`.
inline std::size_t count_lines(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) {
    n += c == '\n' ? 1 : 0;
  }
  return n;
}

}  // namespace lgmd::test
