// The record outputs of `lgmd detect`: the detector link to a serial port, MAVLink to UDP.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "lgmd/core/record.hpp"
#include "lgmd/link/mavlink.hpp"
#include "lgmd/link/protocol.hpp"
#include "lgmd/link/serial_port.hpp"
#include "lgmd/link/udp.hpp"

namespace lgmd::link {

/// Writes each record as a detector-result frame to a tty (raw 8N1) or a file, with a status
/// heartbeat at the start, once a second and at finish(). Throws LinkError.
class SerialSink {
 public:
  SerialSink(const std::string& path, int baud, std::uint32_t param_hash);
  void write(const Record& record);
  /// Sends the final status (stopped) and waits until the bytes have left the port.
  void finish();

 private:
  void send_status(DetectorState state);
  ByteStream stream_;
  Encoder encoder_;
  std::uint32_t param_hash_;
  std::uint32_t frames_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_status_;
};

/// Sends each record as MAVLink v2 telemetry (mavlink::Telemetry), one datagram per record,
/// with time_boot_ms counted from construction. Throws LinkError.
class MavlinkUdpSink {
 public:
  explicit MavlinkUdpSink(const std::string& spec, const mavlink::TelemetryOptions& options = {});
  void write(const Record& record);

 private:
  UdpSender sender_;
  mavlink::Telemetry telemetry_;
  mavlink::PacketBatch batch_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace lgmd::link
