#include "lgmd/link/crc.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace lgmd::link {
namespace {

const auto* kCheck = reinterpret_cast<const std::uint8_t*>("123456789");

// The "check" values of the CRC catalogue (reveng): CRC-16/IBM-3740 alias CCITT-FALSE, and MCRF4XX.
TEST(Crc, CcittFalseCheckValue) {
  EXPECT_EQ(crc16_ccitt_false(kCheck, 9), 0x29B1);
}
TEST(Crc, Mcrf4xxCheckValue) {
  EXPECT_EQ(crc16_mcrf4xx(kCheck, 9), 0x6F91);
}
TEST(Crc, EmptyInputIsTheInitialValue) {
  EXPECT_EQ(crc16_ccitt_false(kCheck, 0), 0xFFFF);
  EXPECT_EQ(crc16_mcrf4xx(kCheck, 0), 0xFFFF);
}
TEST(Crc, ContinuesAcrossChunks) {
  EXPECT_EQ(crc16_ccitt_false(kCheck + 4, 5, crc16_ccitt_false(kCheck, 4)), 0x29B1);
  EXPECT_EQ(crc16_mcrf4xx(kCheck + 4, 5, crc16_mcrf4xx(kCheck, 4)), 0x6F91);
}

}  // namespace
}  // namespace lgmd::link
