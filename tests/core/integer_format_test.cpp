// format_decimal / format_integer_record_csv give exactly std::to_chars' shortest text.
#include <gtest/gtest.h>

#include <charconv>
#include <random>
#include <string>

#include "lgmd/core/integer_detector.hpp"

namespace lgmd {
namespace {

std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string mine(double v, int decimals) {
  char buf[64];
  const std::size_t n = format_decimal(v, decimals, buf, sizeof buf);
  return std::string(buf, n);
}

double pow10(int k) {
  double p = 1;
  for (int i = 0; i < k; ++i) p *= 10;
  return p;
}

TEST(IntegerFormat, HandPickedValues) {
  EXPECT_EQ(mine(0.0, 4), "0");
  EXPECT_EQ(mine(1.5, 4), "1.5");
  EXPECT_EQ(mine(0.0001, 4), "1e-04");
  EXPECT_EQ(mine(0.001, 4), "0.001");
  EXPECT_EQ(mine(1000000.0, 4), "1e+06");
  EXPECT_EQ(mine(1200000.0, 4), "1200000");
  EXPECT_EQ(mine(12000000.0, 0), "1.2e+07");
  EXPECT_EQ(mine(398.5652, 4), "398.5652");
  EXPECT_EQ(mine(-2.25, 2), "-2.25");
}

TEST(IntegerFormat, MatchesToCharsOnRandomDecimals) {
  std::mt19937_64 rng(7);
  for (int decimals = 0; decimals <= 9; ++decimals) {
    for (int digits = 1; digits <= 15; ++digits) {
      const auto top = static_cast<std::uint64_t>(pow10(digits));
      for (int k = 0; k < 300; ++k) {
        std::uint64_t m = rng() % top;
        if (k % 3 == 0) m = m / 1000 * 1000;  // trailing zeros
        const double v = static_cast<double>(m) / pow10(decimals);
        ASSERT_EQ(mine(v, decimals), shortest(v)) << m << "e-" << decimals;
      }
    }
  }
}

TEST(IntegerFormat, TooSmallBufferGivesZero) {
  char buf[3];
  EXPECT_EQ(format_decimal(123.25, 2, buf, sizeof buf), 0U);
  Record r;
  char line[8];
  EXPECT_EQ(format_integer_record_csv(r, line, sizeof line), 0U);
}

TEST(IntegerFormat, CsvLine) {
  Record r;
  r.frame = 1234;
  r.K = 398.5652;
  r.kappa = 0.012345;
  r.ffi = 90.5;
  r.spike = true;
  r.ffi_alarm = true;
  r.command = Command::slowdown;
  char line[96];
  const std::size_t n = format_integer_record_csv(r, line, sizeof line);
  EXPECT_EQ(std::string(line, n), "1234,398.5652,0.012345,90.5,1,0,1,slowdown\n");
}

}  // namespace
}  // namespace lgmd
