// Helpers for the io tests: a temporary folder (support/temp_dir.hpp), byte files, reading a whole source.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "lgmd/io/frame_source.hpp"
#include "support/temp_dir.hpp"

namespace lgmd::io::test {

using Bytes = std::vector<std::uint8_t>;

using lgmd::test::TempDir;

inline void write_file(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

inline Bytes read_file(const std::string& path) {
  Bytes bytes;
  if (std::FILE* file = std::fopen(path.c_str(), "rb")) {
    std::uint8_t chunk[4096];
    std::size_t n = 0;
    while ((n = std::fread(chunk, 1, sizeof chunk, file)) > 0) bytes.insert(bytes.end(), chunk, chunk + n);
    std::fclose(file);
  }
  return bytes;
}

inline void append(Bytes& out, const std::string& text) {
  out.insert(out.end(), text.begin(), text.end());
}

/// Pixel value for (x, y) of frame k in the test patterns: distinct across positions and frames.
inline std::uint8_t pattern_pixel(int x, int y, int k) {
  return static_cast<std::uint8_t>((x * 7 + y * 13 + k * 29) & 0xff);
}

/// Reads every frame of `source` (copies of their pixels).
inline std::vector<Bytes> read_all(FrameSource& source) {
  std::vector<Bytes> frames;
  GrayImage image;
  while (source.read(image)) {
    EXPECT_EQ(image.size, source.info().size);
    frames.push_back(image.pixels);
  }
  return frames;
}

/// The what() of the InputError that `f` throws, or "" (and a test failure) if it throws none.
template <typename F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

}  // namespace lgmd::io::test
