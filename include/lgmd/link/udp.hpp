// Sending datagrams to a "udp:HOST:PORT" address (MAVLink telemetry to a ground station).
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace lgmd::link {

/// A parsed "udp:HOST:PORT".
struct UdpAddress {
  std::string host;
  std::uint16_t port = 0;
};

/// Parses "udp:HOST:PORT" (HOST a name or IPv4 address, PORT 1-65535); throws LinkError.
UdpAddress parse_udp_address(const std::string& spec);

/// A connected IPv4 UDP socket.
class UdpSender {
 public:
  /// Resolves the host and connects; throws LinkError ("udp:nohost:14550: cannot resolve nohost").
  explicit UdpSender(const std::string& spec);
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;
  ~UdpSender();
  /// Sends one datagram. A refused datagram (nobody listening yet) is not an error: a ground
  /// station may start later. Other failures throw LinkError.
  void send(std::span<const std::uint8_t> datagram);

 private:
  int fd_ = -1;
  std::string spec_;
};

}  // namespace lgmd::link
