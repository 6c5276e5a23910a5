// A command's way to end with a given exit status (after its output has been written).
#pragma once

#include <stdexcept>
#include <string>

namespace lgmd::cli {

/// Thrown by a command to exit with `code`; a non-empty message is printed as "lgmd: error: ...".
class ExitStatus : public std::runtime_error {
 public:
  ExitStatus(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  [[nodiscard]] int code() const { return code_; }

 private:
  int code_;
};

}  // namespace lgmd::cli
