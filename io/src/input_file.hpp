// Internal: an input byte stream from a file or stdin ("-"), read in exact-sized pieces. A regular file is
// memory-mapped (read-only), so that frames can be handed out in place (view()) instead of copied; pipes,
// devices and files that cannot be mapped are read through stdio.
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
  /// Whether the input is memory-mapped, so that view() works.
  [[nodiscard]] bool mapped() const { return map_ != nullptr; }
  /// With mapped(): the next up to `count` bytes in place (valid while this object lives); `got` is how many
  /// there were (fewer only at end of file).
  const std::uint8_t* view(std::size_t count, std::size_t& got);

  /// Bytes left to read when the input is a regular file, else nullopt (pipes, devices).
  [[nodiscard]] std::optional<std::uint64_t> remaining() const;
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::FILE* file_ = nullptr;
  bool owns_ = false;
  std::optional<std::uint64_t> file_size_;
  std::uint64_t consumed_ = 0;
  void populate_ahead();

  const std::uint8_t* map_ = nullptr;  // the whole file when mapped; consumed_ is the position in it
  std::size_t map_size_ = 0;
  std::size_t populated_ = 0;  // mapped bytes before this have their page-table entries
};

}  // namespace lgmd::io::detail
