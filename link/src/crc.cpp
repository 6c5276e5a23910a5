#include "lgmd/link/crc.hpp"

namespace lgmd::link {

// Bitwise, without tables: 256-entry tables would cost 1 KB of flash for a link of a few kB/s.
std::uint16_t crc16_ccitt_false(const std::uint8_t* data, std::size_t size, std::uint16_t crc) {
  for (std::size_t i = 0; i < size; ++i) {
    crc = static_cast<std::uint16_t>(crc ^ (data[i] << 8));
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000U) != 0 ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021U)
                                 : static_cast<std::uint16_t>(crc << 1);
    }
  }
  return crc;
}

// MAVLink's crc_accumulate, byte-wise as in its C library (checksum.h).
std::uint16_t crc16_mcrf4xx(const std::uint8_t* data, std::size_t size, std::uint16_t crc) {
  for (std::size_t i = 0; i < size; ++i) {
    std::uint8_t tmp = static_cast<std::uint8_t>(data[i] ^ (crc & 0xFFU));
    tmp = static_cast<std::uint8_t>(tmp ^ (tmp << 4));
    crc = static_cast<std::uint16_t>((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
  }
  return crc;
}

}  // namespace lgmd::link
