// The portable emulation of the Cortex-M4 DSP instructions the integer path uses (core/src/dsp.hpp), by hand:
// the host runs these and the firmware the instructions, so they must mean exactly what the ARM ARM says.
#include "dsp.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace lgmd::dsp {
namespace {

TEST(Dsp, LanesPackAndUnpackSigned) {
  EXPECT_EQ(pack16(-1, 2), 0x0002FFFFU);
  EXPECT_EQ(lane0(0x8000FFFFU), -1);
  EXPECT_EQ(lane1(0x8000FFFFU), -32768);
  EXPECT_EQ(lane0(pack16(-300, 7)), -300);
  EXPECT_EQ(lane1(pack16(-300, 7)), 7);
}

TEST(Dsp, Sadd16AndSsub16WorkPerLaneAndWrap) {
  EXPECT_EQ(sadd16(pack16(100, -200), pack16(-300, 50)), pack16(-200, -150));
  EXPECT_EQ(sadd16(pack16(32767, 0), pack16(1, 0)), pack16(-32768, 0));  // wraps, no carry into lane 1
  EXPECT_EQ(sadd16(0x0000FFFFU, 0x00000001U), 0x00000000U);
  EXPECT_EQ(ssub16(pack16(5, -5), pack16(7, -9)), pack16(-2, 4));
  EXPECT_EQ(ssub16(pack16(-32768, 0), pack16(1, 1)), pack16(32767, -1));
}

TEST(Dsp, Uxtb16TakesBytesZeroAndTwo) {
  EXPECT_EQ(uxtb16(0xA1B2C3D4U), 0x00B200D4U);
  EXPECT_EQ(uxtb16(0xA1B2C3D4U >> 8), 0x00A100C3U);
}

TEST(Dsp, Uxtb16Ror8TakesBytesOneAndThree) {
  EXPECT_EQ(uxtb16_ror8(0xA1B2C3D4U), 0x00A100C3U);
  EXPECT_EQ(uxtb16_ror8(0x00FF00FFU), 0x00000000U);
  EXPECT_EQ(uxtb16_ror8(0xFF00FF00U), 0x00FF00FFU);
}

TEST(Dsp, PackHalfwordsTakeTheNamedHalves) {
  // PKHBT: bottom of a, bottom of b on top; PKHTB: top of a, top of b at the bottom.
  EXPECT_EQ(pkhbt16(0x11112222U, 0x33334444U), 0x44442222U);
  EXPECT_EQ(pkhtb16(0x11112222U, 0x33334444U), 0x11113333U);
  // Signed lanes pass through unchanged: P's even and odd cells back in order.
  const std::uint32_t even = pack16(-255, 7);  // cells 0, 2
  const std::uint32_t odd = pack16(100, -1);   // cells 1, 3
  EXPECT_EQ(pkhbt16(even, odd), pack16(-255, 100));
  EXPECT_EQ(pkhtb16(odd, even), pack16(7, -1));
}

TEST(Dsp, MultiplyAccumulatesUseTheNamedHalves) {
  const std::uint32_t a = pack16(-3, 1000);
  const std::uint32_t b = pack16(-19195, -6919);
  EXPECT_EQ(smlabb(a, b, 10), 10 + (-3) * (-19195));
  EXPECT_EQ(smlabt(a, b, 10), 10 + (-3) * (-6919));
  EXPECT_EQ(smlatb(a, b, 10), 10 + 1000 * (-19195));
  EXPECT_EQ(smlatt(a, b, -10), -10 + 1000 * (-6919));
  EXPECT_EQ(smuad(a, b), (-3) * (-19195) + 1000 * (-6919));
  // The largest the inhibition forms: 2^16 * 8160 - 19195 * 3060 - 6919 * 2040, no overflow.
  EXPECT_EQ(smlabt(pack16(2040, 0), b, smlabb(pack16(3060, 0), b, 8160 << 16)), 534773760 - 58736700 - 14114760);
}

TEST(Dsp, Usada8SumsAbsoluteByteDifferences) {
  EXPECT_EQ(usada8(0x00FF1080U, 0xFF00207FU, 5U), 5U + 255U + 255U + 16U + 1U);
  EXPECT_EQ(usada8(0x12345678U, 0x12345678U, 0U), 0U);
}

TEST(Dsp, UnalignedWordsReadAndWriteLittleEndian) {
  std::uint8_t bytes[7] = {1, 2, 3, 4, 5, 6, 7};
  EXPECT_EQ(load32(bytes + 1), 0x05040302U);
  store32(bytes + 3, 0xDDCCBBAAU);
  EXPECT_EQ(bytes[2], 3);
  EXPECT_EQ(bytes[3], 0xAA);
  EXPECT_EQ(bytes[6], 0xDD);
}

}  // namespace
}  // namespace lgmd::dsp
