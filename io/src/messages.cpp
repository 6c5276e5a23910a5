// The message helpers of sources.hpp. Compiled into both lgmd_io and the OpenCV plugin (no state).
#include <cstdio>

#include "sources.hpp"

namespace lgmd::io::detail {

InputError input_error(const std::string& name, std::string_view message) {
  std::string text = name;
  text += ": ";
  text += message;
  return InputError(text);
}

InputError frame_error(const std::string& name, std::int64_t frame, std::string_view message) {
  return input_error(name, "frame " + std::to_string(frame) + ": " + std::string(message));
}

std::string size_text(Size size) {
  return std::to_string(size.width) + "x" + std::to_string(size.height);
}

std::string quoted(std::string_view bytes) {
  constexpr std::size_t kMax = 40;
  std::string text = "\"";
  for (std::size_t i = 0; i < bytes.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
      text += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      text += hex;
    }
  }
  if (bytes.size() > kMax) text += "...";
  text += '"';
  return text;
}

}  // namespace lgmd::io::detail
