#include "lgmd/link/udp.hpp"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

#include "lgmd/link/serial_port.hpp"

namespace lgmd::link {

UdpAddress parse_udp_address(const std::string& spec) {
  const std::string prefix = "udp:";
  const std::size_t colon = spec.rfind(':');
  if (spec.rfind(prefix, 0) != 0 || colon == std::string::npos || colon < prefix.size() + 1) {
    throw LinkError("'" + spec + "': expected udp:HOST:PORT, e.g. udp:127.0.0.1:14550");
  }
  UdpAddress address;
  address.host = spec.substr(prefix.size(), colon - prefix.size());
  const char* begin = spec.data() + colon + 1;
  const char* end = spec.data() + spec.size();
  unsigned port = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, port);
  if (ec != std::errc{} || ptr != end || begin == end || port == 0 || port > 65535) {
    throw LinkError("'" + spec + "': the port must be a number from 1 to 65535");
  }
  address.port = static_cast<std::uint16_t>(port);
  return address;
}

UdpSender::UdpSender(const std::string& spec) : spec_(spec) {
  const UdpAddress address = parse_udp_address(spec);
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(address.port);
  if (::getaddrinfo(address.host.c_str(), port.c_str(), &hints, &found) != 0 || found == nullptr) {
    throw LinkError(spec + ": cannot resolve " + address.host);
  }
  fd_ = ::socket(found->ai_family, found->ai_socktype | SOCK_CLOEXEC, found->ai_protocol);
  const int error = fd_ < 0 || ::connect(fd_, found->ai_addr, found->ai_addrlen) != 0 ? errno : 0;
  ::freeaddrinfo(found);
  if (error != 0) {
    if (fd_ >= 0) {
      ::close(fd_);
    }
    throw LinkError(spec + ": " + std::strerror(error));
  }
}

UdpSender::~UdpSender() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

void UdpSender::send(std::span<const std::uint8_t> datagram) {
  for (;;) {
    if (::send(fd_, datagram.data(), datagram.size(), 0) >= 0) {
      return;
    }
    if (errno == EINTR) {
      continue;
    }
    if (errno == ECONNREFUSED) {
      return;  // an ICMP "port unreachable" from an earlier datagram: no listener yet
    }
    throw LinkError(spec_ + ": send failed: " + std::strerror(errno));
  }
}

}  // namespace lgmd::link
