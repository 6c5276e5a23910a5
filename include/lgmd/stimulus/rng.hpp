// A portable random number generator and the distributions the stimuli use.
//
// The standard library's engines are portable but its distributions (std::normal_distribution, ...) are
// not: libstdc++, libc++ and MSVC give different numbers for the same seed. A stimulus must be the same
// clip for the same --seed everywhere, so the engine (xoshiro256**, seeded with SplitMix64) and the
// distributions (53-bit uniform, Box-Muller Gaussian) are written out here.
#pragma once

#include <array>
#include <cstdint>

namespace lgmd::stimulus {

/// SplitMix64 step: advances `state` and returns the next output (also a good 64-bit hash).
std::uint64_t splitmix64(std::uint64_t& state);

/// A stateless 64-bit hash of up to three values (for procedural textures: seed, cell x, cell y).
std::uint64_t hash64(std::uint64_t a, std::uint64_t b, std::uint64_t c);

/// xoshiro256** 1.0 (Blackman and Vigna), seeded from one 64-bit value through SplitMix64.
class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  /// Starts from a raw state (not all zero), for checking against the reference test vectors.
  explicit Rng(const std::array<std::uint64_t, 4>& state);

  /// The next 64 raw bits.
  std::uint64_t next();
  /// Uniform in [0, 1), from the top 53 bits.
  double uniform();
  /// Standard normal (mean 0, sigma 1), Box-Muller; the second value of each pair is kept for the next call.
  double gaussian();

 private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace lgmd::stimulus
