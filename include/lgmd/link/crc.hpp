// The two CRC-16 variants on our links. Both use the polynomial 0x1021 and start from 0xFFFF;
// they differ in bit order, which is why MAVLink frames cannot be checked with the detector CRC.
#pragma once

#include <cstddef>
#include <cstdint>

namespace lgmd::link {

/// CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, MSB first, no final xor) of the detector frame.
/// Pass a previous result as `crc` to continue over more bytes. check("123456789") = 0x29B1.
std::uint16_t crc16_ccitt_false(const std::uint8_t* data, std::size_t size, std::uint16_t crc = 0xFFFF);

/// CRC-16/MCRF4XX (poly 0x1021 reflected, init 0xFFFF, LSB first), MAVLink's "X.25" checksum.
/// Pass a previous result as `crc` to continue. check("123456789") = 0x6F91.
std::uint16_t crc16_mcrf4xx(const std::uint8_t* data, std::size_t size, std::uint16_t crc = 0xFFFF);

}  // namespace lgmd::link
