// The Cortex-M4 DSP instructions the integer path uses (ARMv7E-M: SADD16, SSUB16, UXTB16, PKHBT/PKHTB, SMLAxy, SMUAD,
// USADA8), each as one inline function: the instruction itself where the compiler targets it (__ARM_FEATURE_SIMD32 /
// __ARM_FEATURE_DSP, through <arm_acle.h> or inline assembly where it has no intrinsic), otherwise a portable emulation
// of exactly its semantics. The detector calls only these, so the host runs the emulation and the firmware the
// instruction, and both give the same bits (tests/core/dsp_test.cpp checks the emulation by hand, script/firmware-test
// the firmware against the host).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#if defined(__ARM_FEATURE_SIMD32) && defined(__ARM_FEATURE_DSP)
#include <arm_acle.h>
#define LGMD_DSP_NATIVE 1
#else
#define LGMD_DSP_NATIVE 0
#endif

namespace lgmd::dsp {

static_assert(std::endian::native == std::endian::little,
              "the packed halfword and byte lanes assume a little-endian target (x86-64, Cortex-M4)");

/// Two signed 16-bit lanes of one word: lane 0 in bits 0-15, lane 1 in bits 16-31.
constexpr std::uint32_t pack16(std::int32_t lane0, std::int32_t lane1) {
  return (static_cast<std::uint32_t>(lane0) & 0xFFFFU) | (static_cast<std::uint32_t>(lane1) << 16);
}
constexpr std::int32_t lane0(std::uint32_t v) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(v & 0xFFFFU));
}
constexpr std::int32_t lane1(std::uint32_t v) {
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(v >> 16));
}

/// SADD16: lane-wise a + b, each lane wrapping modulo 2^16 (the GE flags it also sets are not used).
inline std::uint32_t sadd16(std::uint32_t a, std::uint32_t b) {
#if LGMD_DSP_NATIVE
  return static_cast<std::uint32_t>(__sadd16(static_cast<int16x2_t>(a), static_cast<int16x2_t>(b)));
#else
  return pack16(lane0(a) + lane0(b), lane1(a) + lane1(b));
#endif
}

/// SSUB16: lane-wise a - b, each lane wrapping modulo 2^16.
inline std::uint32_t ssub16(std::uint32_t a, std::uint32_t b) {
#if LGMD_DSP_NATIVE
  return static_cast<std::uint32_t>(__ssub16(static_cast<int16x2_t>(a), static_cast<int16x2_t>(b)));
#else
  return pack16(lane0(a) - lane0(b), lane1(a) - lane1(b));
#endif
}

/// UXTB16: bytes 0 and 2 of v, zero-extended into the two 16-bit lanes.
inline std::uint32_t uxtb16(std::uint32_t v) {
#if LGMD_DSP_NATIVE
  return __uxtb16(v);
#else
  return v & 0x00FF00FFU;
#endif
}

/// UXTB16 with ROR #8: bytes 1 and 3 of v, zero-extended into the two 16-bit lanes.
inline std::uint32_t uxtb16_ror8(std::uint32_t v) {
#if LGMD_DSP_NATIVE
  std::uint32_t r;
  __asm__("uxtb16 %0, %1, ror #8" : "=r"(r) : "r"(v));
  return r;
#else
  return (v >> 8) & 0x00FF00FFU;
#endif
}

/// PKHBT with LSL #16: lane 0 of a, lane 0 of b as lane 1.
inline std::uint32_t pkhbt16(std::uint32_t a, std::uint32_t b) {
#if LGMD_DSP_NATIVE
  std::uint32_t r;
  __asm__("pkhbt %0, %1, %2, lsl #16" : "=r"(r) : "r"(a), "r"(b));
  return r;
#else
  return (a & 0xFFFFU) | (b << 16);
#endif
}

/// PKHTB with ASR #16: lane 1 of b as lane 0, lane 1 of a.
inline std::uint32_t pkhtb16(std::uint32_t a, std::uint32_t b) {
#if LGMD_DSP_NATIVE
  std::uint32_t r;
  __asm__("pkhtb %0, %1, %2, asr #16" : "=r"(r) : "r"(a), "r"(b));
  return r;
#else
  return (a & 0xFFFF0000U) | (b >> 16);
#endif
}

/// SMUAD: lane0(a) * lane0(b) + lane1(a) * lane1(b) as a 32-bit integer (wrapping; the Q flag is not used).
inline std::int32_t smuad(std::uint32_t a, std::uint32_t b) {
#if LGMD_DSP_NATIVE
  return __smuad(static_cast<int16x2_t>(a), static_cast<int16x2_t>(b));
#else
  const std::int64_t sum = std::int64_t{lane0(a)} * lane0(b) + std::int64_t{lane1(a)} * lane1(b);
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(sum)));
#endif
}

/// SMLAxy: acc + (a's lane X) * (b's lane Y), X, Y = B (lane 0) or T (lane 1), as a 32-bit integer (wrapping;
/// the Q flag is not used).
inline std::int32_t smlabb(std::uint32_t a, std::uint32_t b, std::int32_t acc) {
#if LGMD_DSP_NATIVE
  return __smlabb(static_cast<std::int32_t>(a), static_cast<std::int32_t>(b), acc);
#else
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(acc) + static_cast<std::uint32_t>(lane0(a) * lane0(b)));
#endif
}
inline std::int32_t smlabt(std::uint32_t a, std::uint32_t b, std::int32_t acc) {
#if LGMD_DSP_NATIVE
  return __smlabt(static_cast<std::int32_t>(a), static_cast<std::int32_t>(b), acc);
#else
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(acc) + static_cast<std::uint32_t>(lane0(a) * lane1(b)));
#endif
}
inline std::int32_t smlatb(std::uint32_t a, std::uint32_t b, std::int32_t acc) {
#if LGMD_DSP_NATIVE
  return __smlatb(static_cast<std::int32_t>(a), static_cast<std::int32_t>(b), acc);
#else
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(acc) + static_cast<std::uint32_t>(lane1(a) * lane0(b)));
#endif
}
inline std::int32_t smlatt(std::uint32_t a, std::uint32_t b, std::int32_t acc) {
#if LGMD_DSP_NATIVE
  return __smlatt(static_cast<std::int32_t>(a), static_cast<std::int32_t>(b), acc);
#else
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(acc) + static_cast<std::uint32_t>(lane1(a) * lane1(b)));
#endif
}

/// USADA8: acc + the sum of |a_i - b_i| over the four unsigned bytes (wrapping modulo 2^32).
inline std::uint32_t usada8(std::uint32_t a, std::uint32_t b, std::uint32_t acc) {
#if LGMD_DSP_NATIVE
  return __usada8(a, b, acc);
#else
  for (int i = 0; i < 32; i += 8) {
    const std::int32_t d = static_cast<std::int32_t>((a >> i) & 0xFFU) - static_cast<std::int32_t>((b >> i) & 0xFFU);
    acc += static_cast<std::uint32_t>(d < 0 ? -d : d);
  }
  return acc;
#endif
}

/// 32 bits from any address (the Cortex-M4 loads unaligned words in one instruction).
inline std::uint32_t load32(const void* p) {
  std::uint32_t v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store32(void* p, std::uint32_t v) {
  std::memcpy(p, &v, sizeof v);
}

}  // namespace lgmd::dsp
