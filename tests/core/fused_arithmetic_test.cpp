// The fused multiply-add and multiply-subtract that code without an FMA instruction uses (inhibition_kernel.hpp)
// against std::fma, which rounds once: they must give its bits, or the reference and the baseline x86-64 build
// would part from the AVX2 and AVX-512 builds that use the instruction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

#include "inhibition_kernel.hpp"

namespace lgmd::detail {
namespace {

// A case where rounding to double, then to float, is wrong: a - b * c = 1 + 2^-24 + 2^-70 lies just above the
// midpoint between 1 and 1 + 2^-23, but in double it is the midpoint, which then rounds to even (1).
TEST(FusedArithmetic, MultiplySubtractRoundsOnceWhereDoubleRoundingFails) {
  const float a = std::nextafter(1.0f, 2.0f);                     // 1 + 2^-23
  const float b = a;                                              // so b * c = (1 - 2^-46) 2^-24
  const float c = std::ldexp(1.0f - std::ldexp(1.0f, -23), -24);  // (1 - 2^-23) 2^-24
  const auto twice_rounded = static_cast<float>(static_cast<double>(a) - static_cast<double>(b) * c);
  EXPECT_EQ(twice_rounded, 1.0f) << "the case needs round-to-odd";
  EXPECT_EQ(std::fma(-b, c, a), a);
  EXPECT_EQ(fused_multiply_subtract(a, b, c), a);
}

float random_float(std::mt19937& rng, int min_exponent, int max_exponent) {
  std::uniform_real_distribution<float> mantissa(1.0f, 2.0f);
  std::uniform_int_distribution<int> exponent(min_exponent, max_exponent);
  const float magnitude = std::ldexp(mantissa(rng), exponent(rng));
  return rng() % 2 == 0 ? magnitude : -magnitude;
}

// S = E - W_I * I: E an integer difference of 8-bit frames, W_I and I any floats of the ranges S sees (and far
// beyond them), plus random a.
TEST(FusedArithmetic, MultiplySubtractEqualsFma) {
  std::mt19937 rng(7);
  for (int k = 0; k < 2000000; ++k) {
    const float a = k % 2 == 0 ? static_cast<float>(static_cast<int>(rng() % 511) - 255) : random_float(rng, -30, 30);
    const float b = random_float(rng, -40, 20);
    const float c = random_float(rng, -30, 20);
    ASSERT_EQ(fused_multiply_subtract(a, b, c), std::fma(-b, c, a)) << a << " - " << b << " * " << c;
  }
}

// I's operands: integer class sums below 2^12, a weight, and an addend on the grid fused_multiply_add documents.
TEST(FusedArithmetic, MultiplyAddEqualsFmaOnTheInhibitionsOperands) {
  std::mt19937 rng(8);
  const float weights[] = {kWCorner, kWKnight, 8.0f * kWCorner, 8.0f * kWKnight};
  for (int k = 0; k < 2000000; ++k) {
    const auto sum = static_cast<float>(static_cast<int>(rng() % 6121) - 3060);
    const float weight = weights[k % 4];
    const float addend = k % 3 == 0
                             ? static_cast<float>(static_cast<int>(rng() % 6121) - 3060)
                             : fused_multiply_add(static_cast<float>(static_cast<int>(rng() % 6121) - 3060), weight,
                                                  static_cast<float>(static_cast<int>(rng() % 6121) - 3060) * 0.125f);
    ASSERT_EQ(fused_multiply_add(sum, weight, addend), std::fma(sum, weight, addend))
        << sum << " * " << weight << " + " << addend;
  }
}

}  // namespace
}  // namespace lgmd::detail
