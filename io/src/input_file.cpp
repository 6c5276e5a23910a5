#include "input_file.hpp"

#include <sys/mman.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

#include "sources.hpp"

namespace lgmd::io::detail {

InputFile::InputFile(const std::string& path) : name_(path == "-" ? "stdin" : path) {
  if (path == "-") {
    file_ = stdin;  // POSIX has no text mode, so stdin is already binary
  } else {
    file_ = std::fopen(path.c_str(), "rb");
    if (file_ == nullptr) throw input_error(name_, std::string("cannot open (") + std::strerror(errno) + ")");
    owns_ = true;
  }
  struct stat st {};
  if (::fstat(::fileno(file_), &st) == 0) {
    if (S_ISDIR(st.st_mode)) {
      if (owns_) std::fclose(file_);
      throw input_error(name_, "is a directory");
    }
    if (S_ISREG(st.st_mode)) {
      const long at = std::ftell(file_);
      const auto start = static_cast<std::uint64_t>(at > 0 ? at : 0);
      const auto size = static_cast<std::uint64_t>(st.st_size);
      file_size_ = size > start ? size - start : 0;
      // Map files read from their start (not a stdin redirected to a file partly read); mmap of 0 bytes fails.
      if (owns_ && start == 0 && size > 0 && size <= SIZE_MAX) {
        void* at_map = ::mmap(nullptr, static_cast<std::size_t>(size), PROT_READ, MAP_PRIVATE, ::fileno(file_), 0);
        if (at_map != MAP_FAILED) {
          (void)::madvise(at_map, static_cast<std::size_t>(size), MADV_SEQUENTIAL);
          map_ = static_cast<const std::uint8_t*>(at_map);
          map_size_ = static_cast<std::size_t>(size);
        }
      }
    }
  }
}

InputFile::~InputFile() {
  if (map_ != nullptr) ::munmap(const_cast<std::uint8_t*>(map_), map_size_);  // NOLINT: munmap takes void*
  if (owns_) std::fclose(file_);
}

const std::uint8_t* InputFile::view(std::size_t count, std::size_t& got) {
  const std::uint8_t* at = map_ + consumed_;
  got = std::min<std::size_t>(count, map_size_ - static_cast<std::size_t>(consumed_));
  consumed_ += got;
  populate_ahead();
  return at;
}

void InputFile::populate_ahead() {
#ifndef MADV_POPULATE_READ
#define MADV_POPULATE_READ 22  // Linux 5.14; older kernels refuse it with EINVAL, which is harmless
#endif
  // Page-table entries for the next 8 MiB in one call: much cheaper than a fault per 64 KiB while reading.
  constexpr std::size_t kAhead = std::size_t{8} << 20;
  if (populated_ >= map_size_ || consumed_ + kAhead / 2 < populated_) return;
  const std::size_t from = std::max<std::size_t>(populated_, static_cast<std::size_t>(consumed_)) & ~std::size_t{4095};
  const std::size_t to = std::min(map_size_, from + kAhead);
  (void)::madvise(const_cast<std::uint8_t*>(map_) + from, to - from, MADV_POPULATE_READ);  // NOLINT: void*
  populated_ = to;
}

std::size_t InputFile::read(void* out, std::size_t count) {
  if (map_ != nullptr) {
    std::size_t got = 0;
    const std::uint8_t* from = view(count, got);
    std::memcpy(out, from, got);
    return got;
  }
  const std::size_t got = std::fread(out, 1, count, file_);
  consumed_ += got;
  if (got < count && std::ferror(file_)) throw input_error(name_, std::string("read error: ") + std::strerror(errno));
  return got;
}

std::size_t InputFile::read_into(std::vector<std::uint8_t>& out, std::size_t at, std::size_t count) {
  // Pieces of 64 KB, then as large as what already arrived: a short file costs little memory, a long frame few
  // reads, and the buffer never exceeds twice the bytes actually read.
  constexpr std::size_t kFirstStep = std::size_t{1} << 16;
  std::size_t got = 0;
  while (got < count) {
    const std::size_t want = std::min(count - got, std::max(kFirstStep, got));
    if (out.size() < at + got + want) out.resize(at + got + want);
    const std::size_t n = read(out.data() + at + got, want);
    got += n;
    if (n < want) break;
  }
  return got;
}

std::size_t InputFile::skip(std::size_t count) {
  if (map_ != nullptr) {
    std::size_t got = 0;
    (void)view(count, got);
    return got;
  }
  std::array<std::uint8_t, 16384> scratch{};
  std::size_t got = 0;
  while (got < count) {
    const std::size_t want = std::min(count - got, scratch.size());
    const std::size_t n = read(scratch.data(), want);
    got += n;
    if (n < want) break;
  }
  return got;
}

int InputFile::get() {
  if (map_ != nullptr) {
    if (consumed_ >= map_size_) return -1;
    return map_[consumed_++];
  }
  const int c = std::getc(file_);
  if (c == EOF) {
    if (std::ferror(file_)) throw input_error(name_, std::string("read error: ") + std::strerror(errno));
    return -1;
  }
  ++consumed_;
  return c;
}

std::optional<std::uint64_t> InputFile::remaining() const {
  if (!file_size_) return std::nullopt;
  return *file_size_ > consumed_ ? *file_size_ - consumed_ : 0;
}

}  // namespace lgmd::io::detail
