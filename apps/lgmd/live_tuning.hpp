// Live parameter tuning for `lgmd detect --serial` on a tty: between two frames, the ParamSet and
// ParamGet requests a ground station (`lgmd param`) sent on the line are answered with a ParamAck,
// and accepted changes go to the running detector, so the next frame uses them.
#pragma once

#include <cstdint>

#include "lgmd/io/run_detector.hpp"
#include "lgmd/link/decoder.hpp"
#include "lgmd/link/sinks.hpp"

namespace lgmd::cli {

class LiveTuning {
 public:
  /// Answers on `sink`, which must outlive this and be duplex().
  explicit LiveTuning(link::SerialSink& sink) : sink_(sink) {}

  /// Reads what has arrived (never waits; at most kMaxBytesPerPoll bytes, so a flood of noise
  /// cannot stall the detector), answers each request and applies the accepted changes. Garbage,
  /// bad frames and frames that are not requests are counted and dropped. No heap.
  void poll(io::LiveDetector& detector);

  /// One line on stderr, if anything arrived: requests answered and refused, link errors.
  void print_summary() const;

  static constexpr std::size_t kMaxBytesPerPoll = 1024;

 private:
  void on_frame(const link::Frame& frame, io::LiveDetector& detector);

  link::SerialSink& sink_;
  link::Decoder decoder_;
  std::uint32_t bytes_ = 0;
  std::uint32_t requests_ = 0;
  std::uint32_t refused_ = 0;
  std::uint32_t other_frames_ = 0;
};

}  // namespace lgmd::cli
