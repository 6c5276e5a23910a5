// The reassociated K sum of the fast path. This file alone is compiled with -fassociative-math (core/CMakeLists.txt)
// so that GCC may split the double sum into vector lanes: fast_pass2 uses the result only when every partial sum
// of every order is exact, where reassociation cannot change a bit.
#include <bit>
#include <cstddef>

#include "fast_pass.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && !defined(LGMD_NO_DISPATCH)
#define LGMD_DISPATCH __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define LGMD_DISPATCH
#endif

namespace lgmd::detail {

LGMD_DISPATCH double fast_k_reassociated(const FastLayout& layout, const float* product, const ProductRange* ranges,
                                         int count, float inv_omega, float t_de) {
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
    double sum = 0.0;
    for (std::ptrdiff_t i = 0; i < cells; ++i) {
      const float g = p[i] * inv_omega;
      sum += static_cast<double>(g >= t_de ? g : 0.0f);  // t_de > 0: a kept G is positive, |G| = G
    }
    k += sum;
  }
  return k;
}

}  // namespace lgmd::detail
