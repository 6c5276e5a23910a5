// How the detector's result reaches the flight controller: a latency queue behind a small interface.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "lgmd/core/record.hpp"

namespace lgmd::sim {

/// A one-way channel from the detector board to the flight controller.
class CommandChannel {
 public:
  virtual ~CommandChannel() = default;
  /// The detector finished a frame at `now`; the result arrives `latency` later.
  virtual void send(double now, const lgmd::Record& record) = 0;
  /// The next result that has arrived by `now`, if any (oldest first).
  virtual bool receive(double now, lgmd::Record& out) = 0;
  /// Results that could not be delivered (decode errors): 0 on a clean link.
  [[nodiscard]] virtual std::uint32_t errors() const { return 0; }
  /// "frames" when the record travels as a link frame (encode -> bytes -> decode), else "direct".
  [[nodiscard]] virtual const char* kind() const = 0;
};

/// The detector link frame over a serial line with a fixed latency: lgmd::link's encoder writes
/// the bytes, they wait in a queue, lgmd::link's decoder reads them back. Falls back to passing
/// the record itself when the link library is not built (kind() says which).
std::unique_ptr<CommandChannel> make_command_channel(double latency_s);

}  // namespace lgmd::sim
