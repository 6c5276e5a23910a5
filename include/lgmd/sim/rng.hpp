// A deterministic random source: the same seed gives the same numbers on every platform.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace lgmd::sim {

/// std::mt19937_64 is fully specified by the standard; the distributions of <random> are not, so
/// uniform and normal variates are derived here by hand (53-bit uniform, Box-Muller normal).
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) : engine_(seed) {}
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal.
  double normal() {
    if (have_spare_) {
      have_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * 3.14159265358979323846 * u2);
    have_spare_ = true;
    return r * std::cos(2.0 * 3.14159265358979323846 * u2);
  }
  double normal(double sigma) { return sigma * normal(); }
  std::uint64_t next() { return engine_(); }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool have_spare_ = false;
};

}  // namespace lgmd::sim
