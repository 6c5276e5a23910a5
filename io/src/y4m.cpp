// Y4M (YUV4MPEG2) reader and mono writer. The reader trusts no header value: every number is range-checked
// before use, and frame buffers grow only as bytes actually arrive (see InputFile::read_into).
#include "lgmd/io/y4m.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <string_view>

#include "input_file.hpp"
#include "sources.hpp"

namespace lgmd::io {
namespace {

using detail::frame_error;
using detail::input_error;
using detail::quoted;

constexpr std::size_t kMaxHeaderLine = 4096;  // ffmpeg writes < 100 bytes; X comments may add some
constexpr std::size_t kMaxFrameLine = 1024;
constexpr std::size_t kShownBytes = 16;  // of a non-Y4M file, in the message
constexpr std::string_view kMagic = "YUV4MPEG2";
constexpr std::string_view kFrame = "FRAME";

/// Parses a whole token of decimal digits (no sign) into [lo, hi]; false otherwise.
bool parse_int(std::string_view digits, int lo, int hi, int& value) {
  if (digits.empty() || digits.size() > 9) return false;
  for (const char c : digits) {
    if (c < '0' || c > '9') return false;
  }
  std::from_chars(digits.data(), digits.data() + digits.size(), value);
  return value >= lo && value <= hi;
}

bool parse_chroma(std::string_view tag, Y4mChroma& chroma) {
  if (tag == "mono") {
    chroma = Y4mChroma::mono;
  } else if (tag == "420jpeg" || tag == "420paldv" || tag == "420mpeg2" || tag == "420") {
    chroma = Y4mChroma::c420;
  } else if (tag == "422") {
    chroma = Y4mChroma::c422;
  } else if (tag == "444") {
    chroma = Y4mChroma::c444;
  } else {
    return false;
  }
  return true;
}

Y4mHeader parse_header(std::string_view line, const std::string& name) {
  // line: everything after the magic, without the newline.
  Y4mHeader header;
  bool have_w = false;
  bool have_h = false;
  std::size_t at = 0;
  while (at < line.size()) {
    if (line[at] == ' ') {
      ++at;
      continue;
    }
    std::size_t end = line.find(' ', at);
    if (end == std::string_view::npos) end = line.size();
    const std::string_view token = line.substr(at, end - at);
    const std::string_view value = token.substr(1);
    at = end;
    switch (token[0]) {
      case 'W':
        if (!parse_int(value, 1, detail::kMaxSide, header.size.width)) {
          throw input_error(name, "bad width " + quoted(token) + " (must be 1..8192)");
        }
        have_w = true;
        break;
      case 'H':
        if (!parse_int(value, 1, detail::kMaxSide, header.size.height)) {
          throw input_error(name, "bad height " + quoted(token) + " (must be 1..8192)");
        }
        have_h = true;
        break;
      case 'F': {
        const auto colon = value.find(':');
        int num = 0;
        int den = 0;
        constexpr int kMaxRate = 999999999;
        if (colon == std::string_view::npos || !parse_int(value.substr(0, colon), 0, kMaxRate, num) ||
            !parse_int(value.substr(colon + 1), 0, kMaxRate, den) || (num == 0) != (den == 0)) {
          throw input_error(name, "bad frame rate " + quoted(token) + " (expected F<num>:<den>, e.g. F30:1)");
        }
        header.fps_num = num;
        header.fps_den = den;
        break;
      }
      case 'C':
        if (!parse_chroma(value, header.chroma)) {
          throw input_error(name, "unsupported colour space " + quoted(token) +
                                      " (supported: mono, 420jpeg, 420paldv, 420mpeg2, 420, 422, 444)");
        }
        break;
      default:  // I (interlacing), A (aspect), X (comments) and tags of later versions do not affect luminance
        break;
    }
  }
  if (!have_w) throw input_error(name, "Y4M header has no width (W)");
  if (!have_h) throw input_error(name, "Y4M header has no height (H)");
  if (header.frame_bytes() > detail::kMaxFrameBytes) {
    throw input_error(name, "frame of " + detail::size_text(header.size) + " is larger than 256 MB");
  }
  return header;
}

class Y4mSource final : public FrameSource {
 public:
  explicit Y4mSource(const std::string& path) : file_(path) {
    info_.name = file_.name();
    header_ = parse_header(read_stream_header(), info_.name);
    info_.size = header_.size;
    info_.fps = header_.fps_den > 0 ? static_cast<double>(header_.fps_num) / header_.fps_den : 0.0;
    // A file of plain "FRAME\n" lines has an exact length; otherwise leave the count unknown.
    const std::uint64_t per_frame = header_.frame_bytes() + kFrame.size() + 1;
    if (const auto left = file_.remaining(); left && *left % per_frame == 0) {
      info_.frames = static_cast<std::int64_t>(*left / per_frame);
    }
  }

  [[nodiscard]] const SourceInfo& info() const override { return info_; }
  [[nodiscard]] std::int64_t next_frame() const override { return next_; }

  bool read(GrayImage& out) override {
    const bool more = next_frame([&](std::size_t luma) { return file_.read_into(out.pixels, 0, luma); });
    if (more) {
      out.size = header_.size;
      out.pixels.resize(luma_bytes());  // never grows here: read_into already made room
    }
    return more;
  }

  [[nodiscard]] bool views_outlive_reads() const override { return file_.mapped(); }

  bool read_view(FrameView& out) override {
    if (!file_.mapped()) return FrameSource::read_view(out);
    const std::uint8_t* pixels = nullptr;
    const bool more = next_frame([&](std::size_t luma) {
      std::size_t got = 0;
      pixels = file_.view(luma, got);
      return got;
    });
    if (more) out = FrameView::gray(pixels, header_.size);
    return more;
  }

 private:
  [[nodiscard]] std::size_t luma_bytes() const {
    return static_cast<std::size_t>(header_.size.width) * static_cast<std::size_t>(header_.size.height);
  }

  // One frame: its FRAME line, then `take_luma(bytes)` consumes the luma plane and returns how many bytes there
  // were, then the chroma planes are skipped. False at a clean end; throws on a truncated frame.
  template <typename TakeLuma>
  bool next_frame(TakeLuma&& take_luma) {
    if (!read_frame_line()) return false;
    const std::size_t total = header_.frame_bytes();
    const std::size_t luma = luma_bytes();
    std::size_t got = take_luma(luma);
    if (got == luma) got += file_.skip(total - luma);
    if (got < total) {
      throw frame_error(info_.name, next_,
                        "truncated frame (" + std::to_string(got) + " of " + std::to_string(total) + " bytes)");
    }
    ++next_;
    return true;
  }

  std::string read_stream_header() {
    std::string line;
    bool not_y4m = false;
    for (;;) {
      const int c = file_.get();
      if (c < 0) {
        if (line.empty()) throw input_error(info_.name, "empty input (no Y4M header)");
        if (line.size() < kMagic.size() || line.compare(0, kMagic.size(), kMagic) != 0) not_y4m = true;
        if (!not_y4m) throw input_error(info_.name, "truncated Y4M header (no end of line)");
        break;
      }
      if (c == '\n') break;
      line += static_cast<char>(c);
      // Check the magic as soon as it can be wrong, so a big non-Y4M file is rejected quickly; keep a few more
      // bytes only to show them in the message.
      if (line.size() <= kMagic.size() && line.back() != kMagic[line.size() - 1]) not_y4m = true;
      if (line.size() == kMagic.size() + 1 && line.back() != ' ') not_y4m = true;
      if (not_y4m && line.size() >= kShownBytes) break;
      if (line.size() > kMaxHeaderLine) {
        throw input_error(info_.name, "Y4M header longer than " + std::to_string(kMaxHeaderLine) + " bytes");
      }
    }
    if (not_y4m || line.size() < kMagic.size()) {
      throw input_error(info_.name, "not a Y4M file (no YUV4MPEG2 header; starts with " + quoted(line) + ")");
    }
    return line.substr(kMagic.size());
  }

  /// Reads "FRAME[ params]\n". False at a clean end of file (no byte of a next frame).
  bool read_frame_line() {
    std::size_t length = 0;
    for (;;) {
      const int c = file_.get();
      if (c < 0) {
        if (length == 0) return false;
        throw frame_error(info_.name, next_, "truncated FRAME header");
      }
      if (length < kFrame.size()) {
        seen_[length] = static_cast<char>(c);
        if (c != kFrame[length]) {
          throw frame_error(info_.name, next_,
                            "expected \"FRAME\", got " + quoted(std::string_view(seen_.data(), length + 1)));
        }
      } else if (length == kFrame.size() && c != ' ' && c != '\n') {
        seen_[length] = static_cast<char>(c);
        throw frame_error(info_.name, next_,
                          "expected \"FRAME\", got " + quoted(std::string_view(seen_.data(), length + 1)));
      }
      if (c == '\n') return true;
      if (++length > kMaxFrameLine) {
        throw frame_error(info_.name, next_, "FRAME header longer than " + std::to_string(kMaxFrameLine) + " bytes");
      }
    }
  }

  detail::InputFile file_;
  Y4mHeader header_;
  SourceInfo info_;
  std::int64_t next_ = 0;
  std::array<char, 8> seen_{};
};

}  // namespace

std::size_t Y4mHeader::frame_bytes() const {
  const auto w = static_cast<std::size_t>(size.width);
  const auto h = static_cast<std::size_t>(size.height);
  const std::size_t cw = (w + 1) / 2;  // chroma planes round up for odd sizes
  const std::size_t ch = (h + 1) / 2;
  switch (chroma) {
    case Y4mChroma::mono: return w * h;
    case Y4mChroma::c420: return w * h + 2 * cw * ch;
    case Y4mChroma::c422: return w * h + 2 * cw * h;
    case Y4mChroma::c444: return 3 * w * h;
  }
  return w * h;
}

std::unique_ptr<FrameSource> open_y4m(const std::string& path) {
  return std::make_unique<Y4mSource>(path);
}

Y4mWriter::Y4mWriter(const std::string& path, Size size, int fps_num, int fps_den)
    : path_(path == "-" ? "stdout" : path), size_(size) {
  if (size.width < 1 || size.height < 1 || size.width > detail::kMaxSide || size.height > detail::kMaxSide) {
    throw input_error(path_, "cannot write Y4M of size " + detail::size_text(size) + " (each side must be 1..8192)");
  }
  if (fps_num < 1 || fps_den < 1) {
    throw input_error(path_, "bad Y4M frame rate " + std::to_string(fps_num) + ":" + std::to_string(fps_den));
  }
  if (path == "-") {
    file_ = stdout;
  } else {
    file_ = std::fopen(path.c_str(), "wb");
    if (file_ == nullptr) throw input_error(path_, std::string("cannot create (") + std::strerror(errno) + ")");
    owns_ = true;
  }
  if (std::fprintf(file_, "YUV4MPEG2 W%d H%d F%d:%d Ip A1:1 Cmono\n", size.width, size.height, fps_num, fps_den) < 0) {
    fail();
  }
}

Y4mWriter::~Y4mWriter() {
  try {
    close();
  } catch (const InputError&) {  // a destructor must not throw; call close() to see the error
  }
}

void Y4mWriter::write(const FrameView& frame) {
  if (file_ == nullptr) throw input_error(path_, "write after close");
  if (!(frame.size == size_)) {
    throw frame_error(
        path_, frames_,
        "size " + detail::size_text(frame.size) + " does not match the stream's " + detail::size_text(size_));
  }
  if (std::fputs("FRAME\n", file_) < 0) fail();
  const auto width = static_cast<std::size_t>(size_.width);
  for (int y = 0; y < size_.height; ++y) {
    const std::uint8_t* row = frame.data + static_cast<std::ptrdiff_t>(y) * frame.row_pitch;
    if (frame.pixel_stride != 1) {
      row_.resize(width);
      for (int x = 0; x < size_.width; ++x) row_[static_cast<std::size_t>(x)] = frame.at(x, y);
      row = row_.data();
    }
    if (std::fwrite(row, 1, width, file_) != width) fail();
  }
  ++frames_;
}

void Y4mWriter::close() {
  if (file_ == nullptr) return;
  std::FILE* file = file_;
  file_ = nullptr;
  const bool flushed = std::fflush(file) == 0;
  const int flush_errno = errno;
  const bool closed = !owns_ || std::fclose(file) == 0;
  if (!flushed || !closed) {
    throw input_error(path_, std::string("write error (") + std::strerror(flushed ? errno : flush_errno) + ")");
  }
}

void Y4mWriter::fail() {
  throw input_error(path_, std::string("write error (") + std::strerror(errno) + ")");
}

}  // namespace lgmd::io
