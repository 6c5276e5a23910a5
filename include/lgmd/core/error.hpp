// Exception-free error reporting for the core: a static subject and problem, no allocation.
#pragma once

#include <cstddef>
#include <utility>

namespace lgmd {

/// Why an operation was refused. Both strings have static storage duration.
/// `subject` names what was wrong (a parameter name, "frame"), `problem` says how.
struct Error {
  const char* subject = "";
  const char* problem = "";
};

/// Writes "subject: problem" into `out` (always NUL-terminated). Returns the length written.
std::size_t format_error(const Error& error, char* out, std::size_t capacity);

/// A value or an Error, for APIs that must not throw (C++20 has no std::expected).
template <typename T>
class Expected {
 public:
  Expected(T value) : value_(std::move(value)), ok_(true) {}  // NOLINT(google-explicit-constructor)
  Expected(Error error) : error_(error), ok_(false) {}        // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  /// Precondition: ok().
  T& value() { return value_; }
  const T& value() const { return value_; }
  T* operator->() { return &value_; }
  const T* operator->() const { return &value_; }
  T& operator*() { return value_; }
  const T& operator*() const { return value_; }
  /// Precondition: !ok().
  [[nodiscard]] const Error& error() const { return error_; }

 private:
  T value_{};
  Error error_{};
  bool ok_;
};

}  // namespace lgmd
