// Runs the core detector over a frame source: the loop shared by detect, evaluate and the tests.
#pragma once

#include <functional>

#include "lgmd/core/detector.hpp"
#include "lgmd/io/frame_source.hpp"

namespace lgmd::io {

/// Which implementation of the network runs: the float reference, or the fixed-point path that
/// the firmware runs (lgmd::IntegerDetector; its records print identically on host and target).
enum class DetectorPath { float_reference, integer };

/// Steps a fresh detector through every frame of `source`, calling `on_record` for each record
/// as it is made. Throws InputError for bad input (the records before the bad frame have been
/// delivered) or for parameters the detector refuses. Returns the number of frames.
std::int64_t run_detector(FrameSource& source, const Params& params,
                          const std::function<void(const Record&)>& on_record,
                          DetectorPath path = DetectorPath::float_reference);

}  // namespace lgmd::io
