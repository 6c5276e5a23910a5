// Small hand-made frame sequences for the core tests.
#pragma once

#include <cstdint>
#include <vector>

#include "lgmd/core/detector.hpp"

namespace lgmd::test {

/// A packed gray frame filled with `value`.
struct Frame {
  Size size;
  std::vector<std::uint8_t> pixels;
  Frame(Size s, std::uint8_t value) : size(s), pixels(static_cast<std::size_t>(s.width * s.height), value) {}
  std::uint8_t& at(int x, int y) { return pixels[static_cast<std::size_t>(y * size.width + x)]; }
  [[nodiscard]] FrameView view() const { return FrameView::gray(pixels.data(), size); }
};

/// A detector that owns its workspace, for tests.
struct OwnedDetector {
  std::vector<float> workspace;
  Detector detector;
  explicit OwnedDetector(Size size, const Params& params = {}) : workspace(Detector::workspace_floats(size)) {
    Expected<Detector> made = Detector::create(size, params, workspace);
    if (made) {
      detector = *made;
    }
  }
  Record step(const Frame& frame) { return *detector.step(frame.view()); }
};

}  // namespace lgmd::test
