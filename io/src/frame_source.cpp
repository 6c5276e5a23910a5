// open_source(): picks the reader for an input name; parse_size().
#include "lgmd/io/frame_source.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>

#include "lgmd/io/y4m.hpp"
#include "sources.hpp"

namespace lgmd::io {
namespace {

std::string lower_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool starts_with_y4m_magic(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return false;
  char magic[9] = {};
  const bool yes = std::fread(magic, 1, sizeof magic, file) == sizeof magic && std::memcmp(magic, "YUV4MPEG2", 9) == 0;
  std::fclose(file);
  return yes;
}

std::unique_ptr<FrameSource> open_unresized(const std::string& input, const OpenOptions& options) {
  using namespace detail;
  if (input.empty()) throw InputError("empty input name");
  if (options.yuyv) {
    if (!options.yuyv_size) throw input_error(input, "raw YUYV input needs a frame size (--size WxH)");
    return open_yuyv(input, *options.yuyv_size, options.yuyv_fps);
  }
  if (input == "-") return open_y4m(input);

  struct stat st {};
  const bool exists = ::stat(input.c_str(), &st) == 0;
  const int stat_errno = errno;
  if (!exists && input.find('%') != std::string::npos) return open_image_pattern(input);
  if (!exists) throw input_error(input, std::string("cannot open (") + std::strerror(stat_errno) + ")");
  if (S_ISDIR(st.st_mode)) return open_image_folder(input);
  if (S_ISCHR(st.st_mode) && input.rfind("/dev/video", 0) == 0) return open_video(input, true);
  if (::access(input.c_str(), R_OK) != 0) {
    throw input_error(input, std::string("cannot open (") + std::strerror(errno) + ")");
  }
  const std::string ext = lower_extension(input);
  if (ext == "y4m" || starts_with_y4m_magic(input)) return open_y4m(input);
  if (ext == "pgm" || ext == "png" || ext == "ppm") return open_image_file(input);
  if (ext == "yuv" || ext == "yuyv" || ext == "raw") {
    throw input_error(input, "raw frames need --yuyv --size WxH (only packed YUYV is supported)");
  }
  return open_video(input, S_ISCHR(st.st_mode));
}

}  // namespace

std::unique_ptr<FrameSource> open_source(const std::string& input, const OpenOptions& options) {
  auto source = open_unresized(input, options);
  if (options.resize && !(*options.resize == source->info().size)) {
    return detail::wrap_resize(std::move(source), *options.resize);
  }
  return source;
}

Size parse_size(const std::string& text) {
  const auto bad = [&](const char* why) { return InputError("bad size " + detail::quoted(text) + ": " + why); };
  const auto x = text.find('x');
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) throw bad("expected WxH, e.g. 99x72");
  const auto side = [&](std::size_t from, std::size_t to) {
    int value = 0;
    for (std::size_t i = from; i < to; ++i) {
      if (text[i] < '0' || text[i] > '9') throw bad("expected WxH, e.g. 99x72");
    }
    const auto [end, ec] = std::from_chars(text.data() + from, text.data() + to, value);
    if (ec != std::errc{} || end != text.data() + to || value < 1 || value > detail::kMaxSide) {
      throw bad("each side must be 1..8192");
    }
    return value;
  };
  return Size{side(0, x), side(x + 1, text.size())};
}

}  // namespace lgmd::io
