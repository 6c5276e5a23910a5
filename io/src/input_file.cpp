#include "input_file.hpp"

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
    }
  }
}

InputFile::~InputFile() {
  if (owns_) std::fclose(file_);
}

std::size_t InputFile::read(void* out, std::size_t count) {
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
