// The reassociated K sum of the fast path. This file alone is compiled with -fassociative-math (core/CMakeLists.txt)
// so that GCC may split the double sum into vector lanes: fast_pass2 uses the result only when every partial sum
// of every order is exact, where reassociation cannot change a bit.
#include <cstddef>

#include "fast_pass.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && !defined(LGMD_NO_DISPATCH)
#define LGMD_DISPATCH __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define LGMD_DISPATCH
#endif

namespace lgmd::detail {

LGMD_DISPATCH double fast_k_reassociated(const float* product, const float* row_max, Size size, float inv_omega,
                                         float t_de) {
  const int w = size.width;
  double k = 0.0;
  for (int y = 0; y < size.height; ++y) {
    if (!(row_max[y] * inv_omega >= t_de)) {
      continue;  // x -> x * inv_omega is monotone: no cell of this row reaches T_de
    }
    const float* p = product + static_cast<std::ptrdiff_t>(y) * w;
    double row = 0.0;
    for (int x = 0; x < w; ++x) {
      const float g = p[x] * inv_omega;
      row += static_cast<double>(g >= t_de ? g : 0.0f);  // t_de > 0: a kept G is positive, |G| = G
    }
    k += row;
  }
  return k;
}

}  // namespace lgmd::detail
