// Internal: an input byte stream from a file or stdin ("-"), read in exact-sized pieces.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace lgmd::io::detail {

class InputFile {
 public:
  /// Opens `path` for binary reading ("-" is stdin). Throws InputError naming the file.
  explicit InputFile(const std::string& path);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  /// Reads up to `count` bytes; returns how many were read (fewer only at end of file).
  /// Throws InputError on a read error.
  std::size_t read(void* out, std::size_t count);
  /// Reads up to `count` bytes into `out` from offset `at`, growing `out` only as data arrives,
  /// so a header that promises a huge frame cannot make us allocate more than the file holds.
  /// Returns the bytes read. `out` ends up with at least at + returned bytes.
  std::size_t read_into(std::vector<std::uint8_t>& out, std::size_t at, std::size_t count);
  /// Reads and discards up to `count` bytes; returns how many were there.
  std::size_t skip(std::size_t count);
  /// Next byte, or -1 at end of file. Throws InputError on a read error.
  int get();

  /// Bytes left to read when the input is a regular file, else nullopt (pipes, devices).
  [[nodiscard]] std::optional<std::uint64_t> remaining() const;
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::FILE* file_ = nullptr;
  bool owns_ = false;
  std::optional<std::uint64_t> file_size_;
  std::uint64_t consumed_ = 0;
};

}  // namespace lgmd::io::detail
