// Internal: the concrete sources behind open_source(), and helpers they share.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "lgmd/io/frame_source.hpp"

namespace lgmd::io::detail {

/// Largest side we accept from any header or option, and the largest frame payload in bytes.
inline constexpr int kMaxSide = 8192;
inline constexpr std::size_t kMaxFrameBytes = std::size_t{256} << 20;

/// "NAME: MESSAGE" as an InputError.
[[nodiscard]] InputError input_error(const std::string& name, std::string_view message);
/// "NAME: frame N: MESSAGE" as an InputError.
[[nodiscard]] InputError frame_error(const std::string& name, std::int64_t frame, std::string_view message);
/// "WxH", for messages.
[[nodiscard]] std::string size_text(Size size);
/// Up to 40 bytes of `bytes` with non-printable ones as \xNN, in quotes, for messages about bad text.
[[nodiscard]] std::string quoted(std::string_view bytes);

/// A folder of .pgm/.png/.ppm images (sorted by name), or a single image file.
std::unique_ptr<FrameSource> open_image_folder(const std::string& path);
std::unique_ptr<FrameSource> open_image_file(const std::string& path);
/// A printf pattern with one integer conversion ("frames/%04d.png"), from index 0 or 1.
std::unique_ptr<FrameSource> open_image_pattern(const std::string& pattern);
/// Raw packed YUYV frames of `size` from a file or "-" (stdin).
std::unique_ptr<FrameSource> open_yuyv(const std::string& path, Size size, double fps);
/// A video file through OpenCV's FFmpeg backend, or a V4L2 device ("/dev/videoN").
std::unique_ptr<FrameSource> open_video(const std::string& path, bool v4l2_device);
/// Wraps `inner` so that every frame is area-averaged to `size`.
std::unique_ptr<FrameSource> wrap_resize(std::unique_ptr<FrameSource> inner, Size size);

}  // namespace lgmd::io::detail
