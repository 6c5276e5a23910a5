// AVX-512 version of the ON/OFF model's O3-O5 (model_avx512.hpp). Per cell the portable loop's operations in its
// order: I^ON from +0 over the 9 `now` taps on ON_f then the 9 `before` taps on ON_{f-1} (one multiply and one add
// each, never fused), the same for OFF, then S. GCC's vectorised loop keeps one pointer per tap (36) and reloads
// them from the stack every vector, and its one cell per lane makes each sum a chain of 18 dependent adds; here
// four rows go at once (8 independent sums, each plane row loaded once for the three output rows it feeds), and
// each plane is addressed from one pointer and the row stride.
#include "model_avx512.hpp"

#if defined(LGMD_AVX512_KERNELS)

// GCC 12's AVX-512 intrinsics trip -W(maybe-)uninitialized in their callers (GCC bug 105593, fixed in GCC 13).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <immintrin.h>

#define LGMD_AVX512 __attribute__((target("arch=x86-64-v4")))
#define LGMD_AVX512_INLINE inline __attribute__((target("arch=x86-64-v4"), always_inline))

namespace lgmd::detail::avx512 {
namespace {

using std::ptrdiff_t;

// A plane row's cells x - 1, x and x + 1.
struct Row3 {
  __m512 l, c, r;
};

LGMD_AVX512_INLINE Row3 row3(const float* at) {
  return {_mm512_loadu_ps(at - 1), _mm512_loadu_ps(at), _mm512_loadu_ps(at + 1)};
}

struct Weights {
  __m512 w[9];
};

// sum += w_k X(x + dx_k, y + dy_k) for the three taps of kernel row g (0: dy = -1, 1: dy = 0, 2: dy = 1), in
// kernel order (add_taps3).
LGMD_AVX512_INLINE __m512 taps_of_row(__m512 sum, const Weights& k, int g, const Row3& row) {
  sum = _mm512_add_ps(sum, _mm512_mul_ps(k.w[3 * g], row.l));
  sum = _mm512_add_ps(sum, _mm512_mul_ps(k.w[3 * g + 1], row.c));
  sum = _mm512_add_ps(sum, _mm512_mul_ps(k.w[3 * g + 2], row.r));
  return sum;
}

// sums[o] += the 3 x 3 taps of `k` on the plane at `plane` for output rows o = 0 .. R - 1: the plane's rows -1 .. R
// in turn, each added to the output rows it is the dy = 1, 0 and -1 row of. Each output row so gets its three
// kernel rows in kernel order.
template <int R>
LGMD_AVX512_INLINE void add_kernel(__m512 (&sums)[R], const Weights& k, const char* plane, ptrdiff_t rs) {
#pragma GCC unroll 6
  for (int r = -1; r <= R; ++r) {
    const Row3 row = row3(reinterpret_cast<const float*>(plane + r * rs));
    if (r - 1 >= 0 && r - 1 < R) sums[r - 1] = taps_of_row(sums[r - 1], k, 2, row);
    if (r >= 0 && r < R) sums[r] = taps_of_row(sums[r], k, 1, row);
    if (r + 1 >= 0 && r + 1 < R) sums[r + 1] = taps_of_row(sums[r + 1], k, 0, row);
  }
}

struct Biases {
  __m512 w_on, w_off, w_onoff;
};

// 16 cells of R rows from byte offset `x` of each plane (rows rs bytes apart).
template <int R>
LGMD_AVX512_INLINE void onoff_block(const char* on, const char* on_prev, const char* off, const char* off_prev,
                                    ptrdiff_t rs, ptrdiff_t x, const Weights& now, const Weights& before,
                                    const Biases& b, char* s_plane, char* inh_plane) {
  const auto f = [](const char* at) { return reinterpret_cast<const float*>(at); };
  __m512 i_on[R];
  __m512 i_off[R];
#pragma GCC unroll 4
  for (int r = 0; r < R; ++r) i_on[r] = i_off[r] = _mm512_setzero_ps();
  // I from +0: the now taps on X_f, then the before taps on X_{f-1}.
  add_kernel<R>(i_on, now, on + x, rs);
  add_kernel<R>(i_off, now, off + x, rs);
  add_kernel<R>(i_on, before, on_prev + x, rs);
  add_kernel<R>(i_off, before, off_prev + x, rs);
  const __m512 zero = _mm512_setzero_ps();
#pragma GCC unroll 4
  for (int r = 0; r < R; ++r) {
    // max(d, 0) = d > 0 ? d : 0 (vmaxps returns its second operand unless the first is larger), as
    // std::max(0.0f, d).
    const __m512 son =
        _mm512_max_ps(_mm512_sub_ps(_mm512_loadu_ps(f(on + x + r * rs)), _mm512_mul_ps(b.w_on, i_on[r])), zero);
    const __m512 soff =
        _mm512_max_ps(_mm512_sub_ps(_mm512_loadu_ps(f(off + x + r * rs)), _mm512_mul_ps(b.w_off, i_off[r])), zero);
    const __m512 sum = _mm512_add_ps(_mm512_add_ps(son, soff), _mm512_mul_ps(_mm512_mul_ps(b.w_onoff, son), soff));
    _mm512_storeu_ps(reinterpret_cast<float*>(s_plane + x + r * rs), sum);
    _mm512_storeu_ps(reinterpret_cast<float*>(inh_plane + x + r * rs), _mm512_add_ps(i_on[r], i_off[r]));
  }
}

template <int R>
LGMD_AVX512_INLINE void onoff_rows_for(const float* on, const float* on_prev, const float* off, const float* off_prev,
                                       ptrdiff_t stride, ptrdiff_t count, const Weights& now, const Weights& before,
                                       const Biases& b, float* s_plane, float* inh_plane) {
  const auto c = [](const float* p) { return reinterpret_cast<const char*>(p); };
  const ptrdiff_t rs = stride * static_cast<ptrdiff_t>(sizeof(float));
  const ptrdiff_t bytes = count * static_cast<ptrdiff_t>(sizeof(float));
  for (ptrdiff_t x = 0; x < bytes; x += 64) {
    onoff_block<R>(c(on), c(on_prev), c(off), c(off_prev), rs, x, now, before, b, reinterpret_cast<char*>(s_plane),
                   reinterpret_cast<char*>(inh_plane));
  }
}

}  // namespace

LGMD_AVX512 void onoff_rows(const float* on, const float* on_prev, const float* off, const float* off_prev,
                            ptrdiff_t stride, ptrdiff_t count, int rows, const float* now, const float* before,
                            float w_on, float w_off, float w_onoff, float* s_plane, float* inh_plane) {
  Weights n;
  Weights p;
  for (int k = 0; k < 9; ++k) {
    n.w[k] = _mm512_set1_ps(now[k]);
    p.w[k] = _mm512_set1_ps(before[k]);
  }
  const Biases b{_mm512_set1_ps(w_on), _mm512_set1_ps(w_off), _mm512_set1_ps(w_onoff)};
  switch (rows) {
    case 4: onoff_rows_for<4>(on, on_prev, off, off_prev, stride, count, n, p, b, s_plane, inh_plane); break;
    case 3: onoff_rows_for<3>(on, on_prev, off, off_prev, stride, count, n, p, b, s_plane, inh_plane); break;
    case 2: onoff_rows_for<2>(on, on_prev, off, off_prev, stride, count, n, p, b, s_plane, inh_plane); break;
    default: onoff_rows_for<1>(on, on_prev, off, off_prev, stride, count, n, p, b, s_plane, inh_plane); break;
  }
}

LGMD_AVX512 std::uint32_t photoreceptor_row(const std::uint8_t* in, float* luma, const float* luma_prev, float* p,
                                            ptrdiff_t width, bool first) {
  // 16 cells at a time, the row's last ones under a mask (GCC's loops ran them one by one). L and P are small
  // integers, exact in float, so each cell's values are the portable loop's.
  __m512i sum = _mm512_setzero_si512();
  for (ptrdiff_t x = 0; x < width; x += 16) {
    const ptrdiff_t left = width - x;
    const auto m = static_cast<__mmask16>(left >= 16 ? 0xFFFFU : (1U << left) - 1U);
    const __m512 l = _mm512_cvtepi32_ps(_mm512_cvtepu8_epi32(_mm_maskz_loadu_epi8(m, in + x)));
    _mm512_mask_storeu_ps(luma + x, m, l);
    if (first) {
      _mm512_mask_storeu_ps(p + x, m, _mm512_setzero_ps());
      continue;
    }
    const __m512 d = _mm512_sub_ps(l, _mm512_maskz_loadu_ps(m, luma_prev + x));
    _mm512_mask_storeu_ps(p + x, m, d);
    sum = _mm512_add_epi32(sum, _mm512_cvttps_epi32(_mm512_abs_ps(d)));  // masked-off lanes: |0 - 0| = 0
  }
  return static_cast<std::uint32_t>(_mm512_reduce_add_epi32(sum));
}

namespace {

// Eight of horn_row's lanes: cells x .. x + 7 (those of `m`) into radial and the lanes' sums.
LGMD_AVX512_INLINE void horn_lanes8(const float* ex, const float* ey, const float* et, float* radial, int x, __mmask8 m,
                                    __m512d cx, __m512d dy, __m512d& ge, __m512d& gg) {
  const __m256i idx = _mm256_add_epi32(_mm256_set1_epi32(x), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  const __m512d xs = _mm512_sub_pd(_mm512_cvtepi32_pd(idx), cx);  // x + j - cx: exact, as the int to double is
  const __m512d exd = _mm512_cvtps_pd(_mm256_maskz_loadu_ps(m, ex + x));
  const __m512d eyd = _mm512_cvtps_pd(_mm256_maskz_loadu_ps(m, ey + x));
  const __m512d etd = _mm512_cvtps_pd(_mm256_maskz_loadu_ps(m, et + x));
  const __m512d g = _mm512_add_pd(_mm512_mul_pd(xs, exd), _mm512_mul_pd(dy, eyd));
  _mm256_mask_storeu_ps(radial + x, m, _mm512_cvtpd_ps(g));
  ge = _mm512_mask_add_pd(ge, m, ge, _mm512_mul_pd(g, etd));
  gg = _mm512_mask_add_pd(gg, m, gg, _mm512_mul_pd(g, g));
}

}  // namespace

LGMD_AVX512 void horn_row(const float* ex, const float* ey, const float* et, float* radial, int x0, int x1, double cx,
                          double dy, double* ge, double* gg) {
  // GCC kept the 32 lane sums of the portable loop on the stack and ran it in scalar double; here they are four
  // registers. Lane j takes cells x0 + j, x0 + j + 16, ... and the row's last cells lanes 0, 1, ..., as there.
  __m512d ge0 = _mm512_loadu_pd(ge);
  __m512d ge1 = _mm512_loadu_pd(ge + 8);
  __m512d gg0 = _mm512_loadu_pd(gg);
  __m512d gg1 = _mm512_loadu_pd(gg + 8);
  const __m512d vcx = _mm512_set1_pd(cx);
  const __m512d vdy = _mm512_set1_pd(dy);
  int x = x0;
  for (; x + 16 <= x1; x += 16) {
    horn_lanes8(ex, ey, et, radial, x, 0xFF, vcx, vdy, ge0, gg0);
    horn_lanes8(ex, ey, et, radial, x + 8, 0xFF, vcx, vdy, ge1, gg1);
  }
  const int left = x1 - x;
  if (left > 0) {
    horn_lanes8(ex, ey, et, radial, x, static_cast<__mmask8>(left >= 8 ? 0xFFU : (1U << left) - 1U), vcx, vdy, ge0,
                gg0);
    if (left > 8) {
      horn_lanes8(ex, ey, et, radial, x + 8, static_cast<__mmask8>((1U << (left - 8)) - 1U), vcx, vdy, ge1, gg1);
    }
  }
  _mm512_storeu_pd(ge, ge0);
  _mm512_storeu_pd(ge + 8, ge1);
  _mm512_storeu_pd(gg, gg0);
  _mm512_storeu_pd(gg + 8, gg1);
}

}  // namespace lgmd::detail::avx512

#endif
