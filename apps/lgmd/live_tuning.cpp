#include "live_tuning.hpp"

#include <cinttypes>
#include <cstdio>

#include "lgmd/link/param_service.hpp"

namespace lgmd::cli {

void LiveTuning::poll(io::LiveDetector& detector) {
  std::uint8_t buffer[256];
  for (std::size_t total = 0; total < kMaxBytesPerPoll;) {
    const std::size_t n = sink_.read_available(buffer);
    if (n == 0) {
      return;
    }
    total += n;
    bytes_ += static_cast<std::uint32_t>(n);
    decoder_.feed({buffer, n}, [&](const link::Frame& frame) { on_frame(frame, detector); });
  }
}

void LiveTuning::on_frame(const link::Frame& frame, io::LiveDetector& detector) {
  Params next = detector.params();
  link::ParamAck ack;
  if (!link::handle(next, frame, ack)) {
    ++other_frames_;  // our own frames echoed back, or another talker's: not requests
    return;
  }
  ++requests_;
  if (ack.result == link::ParamResult::ok && !(next == detector.params())) {
    if (detector.set_params(next)) {
      sink_.set_param_hash(param_hash(next));
    } else {
      // set_param took it but this detector cannot run it (the integer path's W_I limit).
      ack.result = link::ParamResult::rejected;
      ack.value = get_param(detector.params(), ack.id);
    }
  }
  refused_ += ack.result == link::ParamResult::ok ? 0 : 1;
  sink_.send(ack);
}

void LiveTuning::print_summary() const {
  if (bytes_ == 0) {
    return;
  }
  const link::DecoderStats& s = decoder_.stats();
  std::fprintf(stderr,
               "lgmd detect: %s: %" PRIu32 " parameter requests answered (%" PRIu32 " refused), %" PRIu32
               " other frames, %" PRIu32 " garbage bytes, %" PRIu32 " bad CRC, %" PRIu32 " bad length, %" PRIu32
               " bad version, %" PRIu32 " unknown id\n",
               sink_.name().c_str(), requests_, refused_, other_frames_, s.garbage_bytes, s.bad_crc, s.bad_length,
               s.bad_version, s.unknown_id);
}

}  // namespace lgmd::cli
