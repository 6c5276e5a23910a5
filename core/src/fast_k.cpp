// The reassociated K sum of the fast path. This file alone is compiled with -fassociative-math (core/CMakeLists.txt)
// so that GCC may split the double sum into vector lanes: fast_pass2 uses the result only when every partial sum
// of every order is exact, where reassociation cannot change a bit. On CPUs with AVX-512 the sum of a run is
// avx512_kernels.cpp's, which skips the cells without a G >= T_de.
#include <bit>
#include <cstddef>

#include "avx512_kernels.hpp"
#include "fast_pass.hpp"

namespace lgmd::detail {

namespace {

// Forced inline, so that each version below gets it vectorised for its own instruction set.
inline __attribute__((always_inline)) double portable_kept_sum(const float* p, std::ptrdiff_t cells, float inv_omega,
                                                               float t_de) {
  double sum = 0.0;
  for (std::ptrdiff_t i = 0; i < cells; ++i) {
    const float g = p[i] * inv_omega;
    sum += static_cast<double>(g >= t_de ? g : 0.0f);  // t_de > 0: a kept G is positive, |G| = G
  }
  return sum;
}

#if defined(LGMD_X86_DISPATCH)
// One version per instruction set, resolved at the first call (an ifunc).
__attribute__((target("arch=x86-64-v4"))) double kept_sum(const float* p, std::ptrdiff_t cells, float inv_omega,
                                                          float t_de) {
  return avx512::kept_sum(p, cells, inv_omega, t_de);
}
__attribute__((target("arch=x86-64-v3"))) double kept_sum(const float* p, std::ptrdiff_t cells, float inv_omega,
                                                          float t_de) {
  return portable_kept_sum(p, cells, inv_omega, t_de);
}
__attribute__((target("default"))) double kept_sum(const float* p, std::ptrdiff_t cells, float inv_omega, float t_de) {
  return portable_kept_sum(p, cells, inv_omega, t_de);
}
#elif defined(LGMD_AVX512_KERNELS)
double kept_sum(const float* p, std::ptrdiff_t cells, float inv_omega, float t_de) {
  return avx512::kept_sum(p, cells, inv_omega, t_de);
}
#else
double kept_sum(const float* p, std::ptrdiff_t cells, float inv_omega, float t_de) {
  return portable_kept_sum(p, cells, inv_omega, t_de);
}
#endif

}  // namespace

double fast_k_reassociated(const FastLayout& layout, const float* product, const ProductRange* ranges, int count,
                           float inv_omega, float t_de) {
  // x -> x * inv_omega is monotone: no cell of a range reaches T_de > 0 unless its largest product does
  // (max_bits <= 0: no positive product at all).
  const auto may_pass = [&](const ProductRange& range) {
    return range.max_bits > 0 && std::bit_cast<float>(range.max_bits) * inv_omega >= t_de;
  };
  double k = 0.0;
  int r = 0;
  while (r < count) {
    if (!may_pass(ranges[r])) {
      ++r;
      continue;
    }
    // Adjacent ranges that may pass are summed as one run of cells, so that the loop's remainder (a few cells
    // one at a time, with branches that noise mispredicts) comes once per run, not once per range.
    const int begin = ranges[r].begin;
    int end = ranges[r].end;
    for (++r; r < count && ranges[r].begin == end && may_pass(ranges[r]); ++r) {
      end = ranges[r].end;
    }
    // The cells between rows hold products of 0, which never reach T_de > 0.
    const float* p = product + layout.row(begin);
    const std::ptrdiff_t cells = (end - begin) * layout.stride - FastLayout::kLead;
    k += kept_sum(p, cells, inv_omega, t_de);
  }
  return k;
}

}  // namespace lgmd::detail
