// AVX-512 versions of the fast path's three hottest loops (avx512_kernels.hpp). The arithmetic per cell is the
// portable loops', in the same order, so the records stay bit-identical; the savings, measured in
// docs/performance.md, come from what GCC 12's vectoriser does around it:
//  - summation_rows4 converts its 16-bit class sums to float by even and odd cells (vpmaddwd and vpsrad), not by
//    halves (an extract and two sign extensions), and keeps a sliding window of five P rows, so nothing spills;
//    S goes back to cell order with one two-source permute per 16 cells.
//  - products_rows4 addresses its six S rows from two pointers and the stride, where GCC keeps one pointer per
//    row and spills them; the column mask is applied only where a row ends, and max |Ce| takes one vrangeps per
//    two values (the larger magnitude, sign cleared) instead of two ANDs and a max.
//  - kept_sum skips every 64 cells without a G >= T_de, where the vectorised loop converts and adds them all;
//    kept_sum_fixed walks the cells the same way and adds the kept G as integers where that is exact.
//  - difference_rows makes E a row at a time with the row's last 64 cells under a mask.
// Every function here carries target("arch=x86-64-v4") and is called only by the fast path's x86-64-v4 version
// (or in a build for AVX-512 alone), so no AVX-512 instruction reaches a CPU without it.
#include "avx512_kernels.hpp"

#if defined(LGMD_AVX512_KERNELS)

// GCC 12's AVX-512 intrinsics start from _mm512_undefined_*() and trip -W(maybe-)uninitialized in their callers
// (GCC bug 105593, fixed in GCC 13).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <immintrin.h>

#include "inhibition_kernel.hpp"

#define LGMD_AVX512 __attribute__((target("arch=x86-64-v4")))
#define LGMD_AVX512_INLINE inline __attribute__((target("arch=x86-64-v4"), always_inline))
#define LGMD_AVX512_LAMBDA __attribute__((target("arch=x86-64-v4"), always_inline))

namespace lgmd::detail::avx512 {
namespace {

using std::ptrdiff_t;

// --- summation_rows4 ---

// 32 cells of 16-bit integers, and 16 for a row's last vector when its cell count is an odd multiple of 16.
struct Zmm16 {
  using V = __m512i;
  static LGMD_AVX512_INLINE V load(const std::int16_t* at) { return _mm512_loadu_si512(at); }
  static LGMD_AVX512_INLINE V add(V a, V b) { return _mm512_add_epi16(a, b); }
};
struct Ymm16 {
  using V = __m256i;
  static LGMD_AVX512_INLINE V load(const std::int16_t* at) {
    return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(at));
  }
  static LGMD_AVX512_INLINE V add(V a, V b) { return _mm256_add_epi16(a, b); }
};

struct SummationConstants {
  __m512 corner8;  // 8 * w_corner and 8 * w_knight: eight_inhibition_of's factors
  __m512 knight8;
  __m512 w_i_8;           // W_I / 8 (summation_rows)
  __m512i even_odd_low;   // cells 0..15 from the even and odd vectors
  __m512i even_odd_high;  // cells 16..31
};

LGMD_AVX512_INLINE SummationConstants summation_constants(float w_i) {
  return {_mm512_set1_ps(8.0f * kWCorner), _mm512_set1_ps(8.0f * kWKnight), _mm512_set1_ps(w_i * 0.125f),
          _mm512_setr_epi32(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23),
          _mm512_setr_epi32(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31)};
}

// S of 16 cells from their class sums and E as floats: eight_inhibition_of, then summation_of.
template <SRule rule>
LGMD_AVX512_INLINE __m512 summation16(__m512 near_far, __m512 diag_corner, __m512 knight, __m512 e,
                                      const SummationConstants& k) {
  const __m512 inh8 = _mm512_fmadd_ps(knight, k.knight8, _mm512_fmadd_ps(diag_corner, k.corner8, near_far));
  const __mmask16 same_sign = _mm512_cmp_ps_mask(_mm512_mul_ps(e, inh8), _mm512_setzero_ps(), _CMP_GT_OQ);
  if constexpr (rule == SRule::literal) {
    return _mm512_mask3_fnmadd_ps(k.w_i_8, inh8, e, same_sign);  // E - W_I I, rounded once, where the signs agree
  } else {
    // max(|E| - W_I |I|, 0) with max(x, 0) = x > 0 ? x : 0, as std::max(0.0f, x); then E's sign.
    const __m512 magnitude =
        _mm512_max_ps(_mm512_fnmadd_ps(k.w_i_8, _mm512_abs_ps(inh8), _mm512_abs_ps(e)), _mm512_setzero_ps());
    const __m512 signed_magnitude = _mm512_or_ps(magnitude, _mm512_and_ps(e, _mm512_set1_ps(-0.0f)));
    return _mm512_mask_mov_ps(e, same_sign, signed_magnitude);
  }
}

// Even cells (the low half of each 32-bit lane, times 1 plus the high half times 0) and odd cells as floats.
LGMD_AVX512_INLINE __m512 even_cells(__m512i v) {
  return _mm512_cvtepi32_ps(_mm512_madd_epi16(v, _mm512_set1_epi32(1)));
}
LGMD_AVX512_INLINE __m512 odd_cells(__m512i v) {
  return _mm512_cvtepi32_ps(_mm512_srai_epi32(v, 16));
}
LGMD_AVX512_INLINE __m512 cells16(__m256i v) {
  return _mm512_cvtepi32_ps(_mm512_cvtepi16_epi32(v));
}

template <SRule rule>
LGMD_AVX512_INLINE void store_summation(__m512i near_far, __m512i diag_corner, __m512i knight, __m512i e, float* s,
                                        const SummationConstants& k) {
  const __m512 even =
      summation16<rule>(even_cells(near_far), even_cells(diag_corner), even_cells(knight), even_cells(e), k);
  const __m512 odd = summation16<rule>(odd_cells(near_far), odd_cells(diag_corner), odd_cells(knight), odd_cells(e), k);
  _mm512_storeu_ps(s, _mm512_permutex2var_ps(even, k.even_odd_low, odd));
  _mm512_storeu_ps(s + 16, _mm512_permutex2var_ps(even, k.even_odd_high, odd));
}
template <SRule rule>
LGMD_AVX512_INLINE void store_summation(__m256i near_far, __m256i diag_corner, __m256i knight, __m256i e, float* s,
                                        const SummationConstants& k) {
  _mm512_storeu_ps(s, summation16<rule>(cells16(near_far), cells16(diag_corner), cells16(knight), cells16(e), k));
}

// One P row's centre value and pair sums P(x-1) + P(x+1), P(x-2) + P(x+2).
template <class Ops>
struct PRow {
  typename Ops::V centre;
  typename Ops::V near;
  typename Ops::V far;
};
template <class Ops>
LGMD_AVX512_INLINE PRow<Ops> p_row(const std::int16_t* row) {
  return {Ops::load(row), Ops::add(Ops::load(row - 1), Ops::load(row + 1)),
          Ops::add(Ops::load(row - 2), Ops::load(row + 2))};
}

// One vector's worth of cells of four rows; P rows -2 .. 5 pass through a window of five. The class sums are
// summation_rows' (exact 16-bit integers).
template <SRule rule, class Ops>
LGMD_AVX512_INLINE void summation_block(const std::int16_t* p, const std::int16_t* e, float* s, ptrdiff_t stride,
                                        const SummationConstants& k) {
  PRow<Ops> w0 = p_row<Ops>(p - 2 * stride);
  PRow<Ops> w1 = p_row<Ops>(p - stride);
  PRow<Ops> w2 = p_row<Ops>(p);
  PRow<Ops> w3 = p_row<Ops>(p + stride);
#pragma GCC unroll 4
  for (int r = 0; r < 4; ++r) {
    const PRow<Ops> w4 = p_row<Ops>(p + (r + 2) * stride);
    const auto near_sum = Ops::add(w2.near, Ops::add(w1.centre, w3.centre));
    const auto far_sum = Ops::add(w2.far, Ops::add(w0.centre, w4.centre));
    const auto diag = Ops::add(w1.near, w3.near);
    const auto corner = Ops::add(w0.far, w4.far);
    const auto knight = Ops::add(Ops::add(w1.far, w3.far), Ops::add(w0.near, w4.near));
    const auto near_far = Ops::add(Ops::add(near_sum, near_sum), far_sum);
    const auto diag_corner = Ops::add(Ops::add(diag, diag), corner);
    store_summation<rule>(near_far, diag_corner, knight, Ops::load(e + r * stride), s + r * stride, k);
    w0 = w1;
    w1 = w2;
    w2 = w3;
    w3 = w4;
  }
}

template <SRule rule>
LGMD_AVX512_INLINE void summation_rows4_for(const std::int16_t* p, const std::int16_t* e, float* s, ptrdiff_t count,
                                            ptrdiff_t stride, float w_i) {
  const SummationConstants k = summation_constants(w_i);
  ptrdiff_t x = 0;
  for (; x + 32 <= count; x += 32) {
    summation_block<rule, Zmm16>(p + x, e + x, s + x, stride, k);
  }
  if (x < count) {
    summation_block<rule, Ymm16>(p + x, e + x, s + x, stride, k);
  }
}

// --- products_rows4 ---

LGMD_AVX512_INLINE __m512 row_sum(const float* at) {
  return _mm512_add_ps(_mm512_add_ps(_mm512_loadu_ps(at - 1), _mm512_loadu_ps(at)), _mm512_loadu_ps(at + 1));
}

// max(|a|, |b|) in one vrangeps (imm 0b1011: the input of larger magnitude, sign bit cleared).
LGMD_AVX512_INLINE __m512 max_abs(__m512 a, __m512 b) {
  return _mm512_range_ps(a, b, 0x0b);
}

struct ProductMaxima {
  __m512i abs_ce;   // max |Ce| bits
  __m512i product;  // max product bits, as int32
};

// 16 cells of four rows. sa points at S row -1, sb at S row 2, pa at the product row 0, pb at row 2; rs is the
// row stride in bytes. The pointers are byte pointers so that every access is one base, the stride and an
// offset; `kMasked` applies the column mask (the row's last vector).
template <bool kMasked>
LGMD_AVX512_INLINE void products_step(const char* sa, const char* sb, char* pa, char* pb, ptrdiff_t rs,
                                      const std::uint32_t* column_mask, ProductMaxima& m) {
  const auto f = [](const char* at) { return reinterpret_cast<const float*>(at); };
  const __m512 r0 = row_sum(f(sa));
  const __m512 r1 = row_sum(f(sa + rs));
  const __m512 r2 = row_sum(f(sa + 2 * rs));
  const __m512 r3 = row_sum(f(sb));
  const __m512 r4 = row_sum(f(sb + rs));
  const __m512 r5 = row_sum(f(sb + 2 * rs));
  const __m512 ninth = _mm512_set1_ps(1.0f / 9.0f);
  const __m512 c0 = _mm512_mul_ps(_mm512_add_ps(_mm512_add_ps(r0, r1), r2), ninth);
  const __m512 c1 = _mm512_mul_ps(_mm512_add_ps(_mm512_add_ps(r1, r2), r3), ninth);
  const __m512 c2 = _mm512_mul_ps(_mm512_add_ps(_mm512_add_ps(r2, r3), r4), ninth);
  const __m512 c3 = _mm512_mul_ps(_mm512_add_ps(_mm512_add_ps(r3, r4), r5), ninth);
  const __m512 v0 = _mm512_mul_ps(_mm512_loadu_ps(f(sa + rs)), c0);
  const __m512 v1 = _mm512_mul_ps(_mm512_loadu_ps(f(sa + 2 * rs)), c1);
  const __m512 v2 = _mm512_mul_ps(_mm512_loadu_ps(f(sb)), c2);
  const __m512 v3 = _mm512_mul_ps(_mm512_loadu_ps(f(sb + rs)), c3);
  _mm512_storeu_ps(reinterpret_cast<float*>(pa), v0);
  _mm512_storeu_ps(reinterpret_cast<float*>(pa + rs), v1);
  _mm512_storeu_ps(reinterpret_cast<float*>(pb), v2);
  _mm512_storeu_ps(reinterpret_cast<float*>(pb + rs), v3);
  __m512i last = _mm512_castps_si512(v3);
  __m512 ce = max_abs(max_abs(c0, c1), max_abs(c2, c3));
  if constexpr (kMasked) {
    const __m512i columns = _mm512_loadu_si512(column_mask);
    ce = _mm512_castsi512_ps(_mm512_and_si512(_mm512_castps_si512(ce), columns));
    last = _mm512_and_si512(last, columns);  // products_rows masks the block's last row only
  }
  m.abs_ce = _mm512_max_epu32(m.abs_ce, _mm512_castps_si512(ce));
  m.product =
      _mm512_max_epi32(m.product, _mm512_max_epi32(_mm512_max_epi32(_mm512_castps_si512(v0), _mm512_castps_si512(v1)),
                                                   _mm512_max_epi32(_mm512_castps_si512(v2), last)));
}

// --- kept_sum ---

// The kept G of 16 cells (the others 0) as doubles, added in two halves.
LGMD_AVX512_INLINE __m512d kept16(__m512 g, __mmask16 keep) {
  const __m256 high = _mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(g), 1));
  return _mm512_add_pd(_mm512_maskz_cvtps_pd(static_cast<__mmask8>(keep), _mm512_castps512_ps256(g)),
                       _mm512_maskz_cvtps_pd(static_cast<__mmask8>(keep >> 8), high));
}

// The walk both K sums make: G = p[i] * inv_omega of 64 cells at a time, skipped when none is >= t_de (the common
// case); `group(g, keep)` gets the four vectors of a group with a cell kept, `tail(g, keep)` the last cells 16 at
// a time (the others 0 and not kept).
template <class Group, class Tail>
LGMD_AVX512_INLINE void for_each_kept_group(const float* p, ptrdiff_t cells, float inv_omega, float t_de, Group&& group,
                                            Tail&& tail) {
  const __m512 inv = _mm512_set1_ps(inv_omega);
  const __m512 t = _mm512_set1_ps(t_de);
  ptrdiff_t i = 0;
  for (; i + 64 <= cells; i += 64) {
    const __m512 g[4] = {_mm512_mul_ps(_mm512_loadu_ps(p + i), inv), _mm512_mul_ps(_mm512_loadu_ps(p + i + 16), inv),
                         _mm512_mul_ps(_mm512_loadu_ps(p + i + 32), inv),
                         _mm512_mul_ps(_mm512_loadu_ps(p + i + 48), inv)};
    const __mmask16 keep[4] = {_mm512_cmp_ps_mask(g[0], t, _CMP_GE_OQ), _mm512_cmp_ps_mask(g[1], t, _CMP_GE_OQ),
                               _mm512_cmp_ps_mask(g[2], t, _CMP_GE_OQ), _mm512_cmp_ps_mask(g[3], t, _CMP_GE_OQ)};
    if ((keep[0] | keep[1] | keep[2] | keep[3]) == 0) {
      continue;  // the common case: few cells pass T_de
    }
    group(g, keep);
  }
  for (; i < cells; i += 16) {
    const ptrdiff_t left = cells - i;
    const auto in = static_cast<__mmask16>(left >= 16 ? 0xffffU : (1U << left) - 1U);
    const __m512 g = _mm512_mul_ps(_mm512_maskz_loadu_ps(in, p + i), inv);
    tail(g, _mm512_mask_cmp_ps_mask(in, g, t, _CMP_GE_OQ));
  }
}

}  // namespace

LGMD_AVX512 void summation_rows4(const std::int16_t* p, const std::int16_t* e, float* s, ptrdiff_t count,
                                 ptrdiff_t stride, float w_i, SRule rule) {
  if (rule == SRule::literal) {
    summation_rows4_for<SRule::literal>(p, e, s, count, stride, w_i);
  } else {
    summation_rows4_for<SRule::rectified>(p, e, s, count, stride, w_i);
  }
}

LGMD_AVX512 void products_rows4(const float* s, float* product, const std::uint32_t* column_mask, ptrdiff_t count,
                                ptrdiff_t width, ptrdiff_t stride, std::uint32_t& max_abs_ce,
                                std::int32_t& max_product) {
  const auto* sa = reinterpret_cast<const char*>(s - stride);
  const auto* sb = reinterpret_cast<const char*>(s + 2 * stride);
  auto* pa = reinterpret_cast<char*>(product);
  auto* pb = reinterpret_cast<char*>(product + 2 * stride);
  const ptrdiff_t rs = stride * static_cast<ptrdiff_t>(sizeof(float));
  ProductMaxima m{_mm512_set1_epi32(static_cast<int>(max_abs_ce)), _mm512_set1_epi32(max_product)};
  // Whole vectors of the row first, then the vector (if any) that runs past its end, under the column mask.
  const ptrdiff_t whole = width < count ? width / 16 * 16 : count;
  ptrdiff_t x = 0;
  for (; x < whole; x += 16) {
    // Opaque to the optimiser each step, so that it cannot split them into one pointer per row again.
    __asm__("" : "+r"(sa), "+r"(sb), "+r"(pa), "+r"(pb));
    products_step<false>(sa, sb, pa, pb, rs, column_mask + x, m);
    sa += 64;
    sb += 64;
    pa += 64;
    pb += 64;
  }
  for (; x < count; x += 16) {
    products_step<true>(sa, sb, pa, pb, rs, column_mask + x, m);
    sa += 64;
    sb += 64;
    pa += 64;
    pb += 64;
  }
  max_abs_ce = static_cast<std::uint32_t>(_mm512_reduce_max_epu32(m.abs_ce));
  max_product = _mm512_reduce_max_epi32(m.product);
}

LGMD_AVX512 double kept_sum(const float* p, ptrdiff_t cells, float inv_omega, float t_de) {
  __m512d acc = _mm512_setzero_pd();
  for_each_kept_group(
      p, cells, inv_omega, t_de,
      [&](const __m512* g, const __mmask16* keep) LGMD_AVX512_LAMBDA {
        acc = _mm512_add_pd(acc, _mm512_add_pd(_mm512_add_pd(kept16(g[0], keep[0]), kept16(g[1], keep[1])),
                                               _mm512_add_pd(kept16(g[2], keep[2]), kept16(g[3], keep[3]))));
      },
      [&](__m512 g, __mmask16 keep) LGMD_AVX512_LAMBDA { acc = _mm512_add_pd(acc, kept16(g, keep)); });
  alignas(64) double lanes[8];
  _mm512_store_pd(lanes, acc);
  return ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3])) + ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]));
}

LGMD_AVX512 std::int64_t kept_sum_fixed(const float* p, ptrdiff_t cells, float inv_omega, float t_de, int flush_every) {
  // Kept G are integers below 2^29 here; a group of 64 cells adds at most four per lane, so the 32-bit lanes take
  // `flush_every` groups before they are added into the 64-bit sums.
  __m512i lanes = _mm512_setzero_si512();
  __m512i low = _mm512_setzero_si512();
  __m512i high = _mm512_setzero_si512();
  int groups = 0;
  const auto add = [&](__m512i kept) LGMD_AVX512_LAMBDA {
    lanes = _mm512_add_epi32(lanes, kept);
    if (++groups == flush_every) {
      low = _mm512_add_epi64(low, _mm512_cvtepi32_epi64(_mm512_castsi512_si256(lanes)));
      high = _mm512_add_epi64(high, _mm512_cvtepi32_epi64(_mm512_extracti64x4_epi64(lanes, 1)));
      lanes = _mm512_setzero_si512();
      groups = 0;
    }
  };
  for_each_kept_group(
      p, cells, inv_omega, t_de,
      [&](const __m512* g, const __mmask16* keep) LGMD_AVX512_LAMBDA {
        add(_mm512_add_epi32(
            _mm512_add_epi32(_mm512_maskz_cvtps_epi32(keep[0], g[0]), _mm512_maskz_cvtps_epi32(keep[1], g[1])),
            _mm512_add_epi32(_mm512_maskz_cvtps_epi32(keep[2], g[2]), _mm512_maskz_cvtps_epi32(keep[3], g[3]))));
      },
      [&](__m512 g, __mmask16 keep) LGMD_AVX512_LAMBDA { add(_mm512_maskz_cvtps_epi32(keep, g)); });
  low = _mm512_add_epi64(low, _mm512_cvtepi32_epi64(_mm512_castsi512_si256(lanes)));
  high = _mm512_add_epi64(high, _mm512_cvtepi32_epi64(_mm512_extracti64x4_epi64(lanes, 1)));
  return _mm512_reduce_add_epi64(_mm512_add_epi64(low, high));
}

LGMD_AVX512 std::uint64_t difference_rows(const std::uint8_t* now, ptrdiff_t now_pitch, const std::uint8_t* before,
                                          ptrdiff_t before_pitch, std::uint8_t* copy, std::int16_t* e, ptrdiff_t stride,
                                          int rows, ptrdiff_t width) {
  // 64 cells a step; a row's last step reads and writes only its cells (masked). The sum |E| stays in vector lanes
  // over all rows.
  const ptrdiff_t last = (width - 1) / 64 * 64;  // the last step's first cell
  const __mmask64 in_row = ~__mmask64{0} >> (64 - (width - last));
  __m512i sums = _mm512_setzero_si512();
  for (int y = 0; y < rows; ++y) {
    const std::uint8_t* a = now + y * now_pitch;
    const std::uint8_t* b = before + y * before_pitch;
    std::int16_t* out = e + y * stride;
    std::uint8_t* kept = copy == nullptr ? nullptr : copy + y * stride;
    for (ptrdiff_t x = 0; x <= last; x += 64) {
      const __mmask64 cells = x == last ? in_row : ~__mmask64{0};
      const __m512i va = _mm512_maskz_loadu_epi8(cells, a + x);
      const __m512i vb = _mm512_maskz_loadu_epi8(cells, b + x);
      if (kept != nullptr) {
        _mm512_mask_storeu_epi8(kept + x, cells, va);
      }
      sums = _mm512_add_epi64(sums, _mm512_sad_epu8(va, vb));
      const __m512i low = _mm512_sub_epi16(_mm512_cvtepu8_epi16(_mm512_castsi512_si256(va)),
                                           _mm512_cvtepu8_epi16(_mm512_castsi512_si256(vb)));
      const __m512i high = _mm512_sub_epi16(_mm512_cvtepu8_epi16(_mm512_extracti64x4_epi64(va, 1)),
                                            _mm512_cvtepu8_epi16(_mm512_extracti64x4_epi64(vb, 1)));
      _mm512_mask_storeu_epi16(out + x, static_cast<__mmask32>(cells), low);
      _mm512_mask_storeu_epi16(out + x + 32, static_cast<__mmask32>(cells >> 32), high);
    }
    out[width] = 0;  // the padding after the row
    out[width + 1] = 0;
  }
  return static_cast<std::uint64_t>(_mm512_reduce_add_epi64(sums));
}

}  // namespace lgmd::detail::avx512

#endif
