#include "lgmd/core/error.hpp"

namespace lgmd {

namespace {
std::size_t append(char* out, std::size_t capacity, std::size_t at, const char* text) {
  while (*text != '\0' && at + 1 < capacity) {
    out[at++] = *text++;
  }
  return at;
}
}  // namespace

std::size_t format_error(const Error& error, char* out, std::size_t capacity) {
  if (capacity == 0) {
    return 0;
  }
  std::size_t at = append(out, capacity, 0, error.subject);
  if (error.subject[0] != '\0') {
    at = append(out, capacity, at, ": ");
  }
  at = append(out, capacity, at, error.problem);
  out[at] = '\0';
  return at;
}

}  // namespace lgmd
