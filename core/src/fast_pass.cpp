// The fast float path. Same arithmetic as the reference layers (reference_detector.cpp), in the same order for
// every cell, so its records are bit-identical; what changes is the memory traffic and the loop shapes:
//  - Pass 1 streams rows: P_{f-1} rows enter a 5-row ring, I_f and S_f of a row are made in one loop (I never
//    stored), S_f rows enter a 3-row ring and Ce_f of the row above is made from it. Only S_f * Ce_f reaches
//    memory: omega_f needs max|Ce_f| of the whole frame before G_f can be thresholded, so that is pass 2.
//  - Rings have two zero columns each side and a shared zero row stands for rows outside the frame, so interior
//    loops have no bounds checks. Adding an explicit +0 for an out-of-frame cell gives exactly what skipping it
//    does (no term or partial sum here is ever -0, see summation_row), and the centre weight of w_I is 0, so the
//    fast sum skips it.
//  - P is integral, so sum |P_{f-1}| is exact in integers, and P is recomputed from the kept 8-bit frames.
//  - On x86-64 Linux, GCC builds each pass for AVX-512, AVX2 and baseline x86-64 and picks one when the program
//    loads (target_clones); elsewhere (the Cortex-M4) the same portable loops are compiled once.
#include "fast_pass.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <utility>

#include "inhibition_kernel.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && !defined(LGMD_NO_DISPATCH)
#define LGMD_DISPATCH __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define LGMD_DISPATCH
#endif
// The row loops below are free of cross-iteration dependences (rows never overlap); the per-row loops inside them
// must be unrolled completely before vectorisation, which GCC's size limits would not do by themselves.
#if defined(__clang__)
#define LGMD_IVDEP _Pragma("clang loop vectorize(assume_safety)")
#define LGMD_UNROLL _Pragma("unroll")
#elif defined(__GNUC__)
#define LGMD_IVDEP _Pragma("GCC ivdep")
#define LGMD_UNROLL _Pragma("GCC unroll 8")
#else
#define LGMD_IVDEP
#define LGMD_UNROLL
#endif
// Helpers are forced inline so they are compiled for the instruction set of the clone that calls them.
#define LGMD_ALWAYS_INLINE inline __attribute__((always_inline))
#define LGMD_MEMBER_INLINE __attribute__((always_inline))
#define LGMD_LAMBDA_INLINE __attribute__((always_inline))

namespace lgmd::detail {
namespace {

using std::ptrdiff_t;

// A ring row has two zero cells before and after the frame's width; pointers point at cell x = 0.
constexpr int kPad = 2;
constexpr int kBlockRows = 4;               // rows computed side by side
constexpr int kPRingRows = kBlockRows + 4;  // P_{f-1} rows y-2 .. y+5 for S of rows y .. y+3
constexpr int kSRingRows = kBlockRows + 2;  // S rows y-2 .. y+3 until their products are made

ptrdiff_t ring_stride(Size size) {
  return size.width + 2 * kPad;
}

// L_now - L_before of one row into `out` (P_{f-1} or P_f); returns the sum of |differences| (< 2^32 for width
// <= 8192).
LGMD_ALWAYS_INLINE std::uint32_t p_prev_row(const std::uint8_t* __restrict now, const std::uint8_t* __restrict before,
                                            float* __restrict out, int w) {
  std::uint32_t sum = 0;
  for (int x = 0; x < w; ++x) {
    const int d = static_cast<int>(now[x]) - static_cast<int>(before[x]);
    out[x] = static_cast<float>(d);
    sum += static_cast<std::uint32_t>(d < 0 ? -d : d);
  }
  return sum;
}

// I_f and S_f of rows y .. y+R-1. p[k] is P_{f-1} row y-2+k; now/before are L_f/L_{f-1} rows y..; s gets S_f.
// The terms of each cell's I are added in the reference's order (kernel row by row, left to right), so every
// rounding is the same. That sum is a chain of 23 dependent adds, so R rows run side by side: input rows are
// walked top to bottom and each loaded value is added to every output row it belongs to (which keeps each
// row's order), so a value is loaded once for up to 5 rows and the R chains interleave. No partial sum is -0:
// terms are products of integers and positive weights, and x + y is -0 only if both are.
// f(std::integral_constant<int, r>) for r = 0 .. R-1, as straight-line code.
template <typename F, int... Rs>
LGMD_ALWAYS_INLINE void for_each_row_of(F&& f, std::integer_sequence<int, Rs...>) {
  (f(std::integral_constant<int, Rs>{}), ...);
}
template <int R, typename F>
LGMD_ALWAYS_INLINE void for_each_row(F&& f) {
  for_each_row_of(f, std::make_integer_sequence<int, R>{});
}

// One kernel term for output row r: input row k, column offset i - 2 (as template parameters, so the whole
// walk is straight-line code whatever the compiler's unrolling limits).
template <int R, int K, int I, int Rr>
LGMD_ALWAYS_INLINE void inhibition_term(float (&inh)[R], float value) {
  constexpr int kJ = K - Rr;                                   // kernel row of input row k for output row r
  if constexpr (kJ >= 0 && kJ <= 4 && !(kJ == 2 && I == 2)) {  // inside the kernel, not the centre (weight 0)
    const float term = value * kInhibition[kJ][I];
    if constexpr (kJ == 0 && I == 0) {
      inh[Rr] = term;
    } else {
      inh[Rr] += term;
    }
  }
}

template <int R, int K, int I, int... Rs>
LGMD_ALWAYS_INLINE void inhibition_value(float (&inh)[R], const float* const* p, int x,
                                         std::integer_sequence<int, Rs...>) {
  const float value = p[K][x + I - 2];
  (inhibition_term<R, K, I, Rs>(inh, value), ...);
}

template <int R, int... KI>
LGMD_ALWAYS_INLINE void inhibition_cells(float (&inh)[R], const float* const* p, int x,
                                         std::integer_sequence<int, KI...>) {
  (inhibition_value<R, KI / 5, KI % 5>(inh, p, x, std::make_integer_sequence<int, R>{}), ...);
}

// I_f and S_f of rows y .. y+R-1. p[k] is P_{f-1} row y-2+k; now/before are L_f/L_{f-1} rows y..; s gets S_f.
// The terms of each cell's I are added in the reference's order (kernel row by row, left to right), so every
// rounding is the same. That sum is a chain of 23 dependent adds, so R rows run side by side: input rows are
// walked top to bottom and each loaded value is added to every output row it belongs to (which keeps each
// row's order), so a value is loaded once for up to 5 rows and the R chains interleave. No partial sum is -0:
// terms are products of integers and positive weights, and x + y is -0 only if both are.
template <SRule rule, int R>
LGMD_ALWAYS_INLINE void summation_rows(const float* const* p, const float* const* excitation, float* const* s, int w,
                                       float w_i) {
  LGMD_IVDEP
  for (int x = 0; x < w; ++x) {
    float inh[R];
    inhibition_cells<R>(inh, p, x, std::make_integer_sequence<int, (R + 4) * 5>{});
    for_each_row<R>([&](auto row) LGMD_LAMBDA_INLINE {
      constexpr int r = decltype(row)::value;
      const float e = excitation[r][x];
      // Where E * I <= 0, S = E; elsewhere the rule's value. Selected with a bit mask rather than ?: so the loop
      // has no branch to if-convert (GCC gives up on that for 4 rows without AVX-512 masks).
      const std::uint32_t same_sign = 0U - static_cast<std::uint32_t>(e * inh[r] > 0.0f);
      if constexpr (rule == SRule::literal) {
        // E - 0 = E exactly (E is never -0), so subtracting the masked W_I * I is the select.
        s[r][x] = e - std::bit_cast<float>(std::bit_cast<std::uint32_t>(w_i * inh[r]) & same_sign);
      } else {
        // E != 0 where the signs agree, so copysign gives sign(E) * max(0, |E| - W_I * |I|).
        const float magnitude = std::copysign(std::max(0.0f, std::fabs(e) - w_i * std::fabs(inh[r])), e);
        s[r][x] = std::bit_cast<float>((std::bit_cast<std::uint32_t>(magnitude) & same_sign) |
                                       (std::bit_cast<std::uint32_t>(e) & ~same_sign));
      }
    });
  }
}

// A float's bits mapped to an int32 that orders like the float (negative values have their magnitude bits
// flipped). It is its own inverse. Integer max reductions vectorise; float ones do not without -ffast-math.
LGMD_ALWAYS_INLINE std::int32_t order_key(float value) {
  const auto bits = std::bit_cast<std::int32_t>(value);
  return bits ^ ((bits >> 31) & 0x7fffffff);
}

template <int R, int K, int I, int Rr>
LGMD_ALWAYS_INLINE void grouping_term(float (&sum)[R], float value) {
  constexpr int kJ = K - Rr;
  if constexpr (kJ >= 0 && kJ <= 2) {
    if constexpr (kJ == 0 && I == 0) {
      sum[Rr] = value;
    } else {
      sum[Rr] += value;
    }
  }
}

template <int R, int K, int I, int... Rs>
LGMD_ALWAYS_INLINE void grouping_value(float (&sum)[R], const float* const* s, int x,
                                       std::integer_sequence<int, Rs...>) {
  const float value = s[K][x + I - 1];
  (grouping_term<R, K, I, Rs>(sum, value), ...);
}

template <int R, int... KI>
LGMD_ALWAYS_INLINE void grouping_cells(float (&sum)[R], const float* const* s, int x,
                                       std::integer_sequence<int, KI...>) {
  (grouping_value<R, KI / 3, KI % 3>(sum, s, x, std::make_integer_sequence<int, R>{}), ...);
}

// Ce_f of rows y .. y+R-1 from S rows s[k] = y-1+k; stores S_f * Ce_f in product[r]. Tracks max |Ce_f| (as
// bits of a non-negative float, which order like the values) and each row's largest product (as an order key).
template <int R>
LGMD_ALWAYS_INLINE void product_rows(const float* const* s, float* const* product, int w, std::uint32_t& max_abs_bits,
                                     std::int32_t* max_key) {
  std::uint32_t abs_bits = max_abs_bits;
  std::int32_t key[R];
  for (int r = 0; r < R; ++r) {
    key[r] = max_key[r];
  }
  LGMD_IVDEP
  for (int x = 0; x < w; ++x) {
    // As in summation_rows: S rows top to bottom, each value added to the (up to 3) rows it belongs to, in the
    // reference's order for each row.
    float sum[R];
    grouping_cells<R>(sum, s, x, std::make_integer_sequence<int, (R + 2) * 3>{});
    for_each_row<R>([&](auto row) LGMD_LAMBDA_INLINE {
      constexpr int r = decltype(row)::value;
      const float ce = sum[r] * (1.0f / 9.0f);
      const float v = s[r + 1][x] * ce;
      product[r][x] = v;
      abs_bits = std::max(abs_bits, std::bit_cast<std::uint32_t>(ce) & 0x7fffffffU);
      key[r] = std::max(key[r], order_key(v));
    });
  }
  max_abs_bits = abs_bits;
  for (int r = 0; r < R; ++r) {
    max_key[r] = key[r];
  }
}

LGMD_ALWAYS_INLINE void copy_row(const FrameView& frame, int y, std::uint8_t* __restrict out) {
  const std::uint8_t* row = frame.data + static_cast<ptrdiff_t>(y) * frame.row_pitch;
  const int w = frame.size.width;
  if (frame.pixel_stride == 1) {
    std::memcpy(out, row, static_cast<std::size_t>(w));
  } else {
    for (int x = 0; x < w; ++x) {
      out[x] = row[static_cast<ptrdiff_t>(x) * frame.pixel_stride];
    }
  }
}

// Pass 1 in blocks of kBlockRows rows (single rows at the bottom), with rings of P_{f-1} and S rows.
template <SRule rule>
class Pass1 {
 public:
  LGMD_MEMBER_INLINE explicit Pass1(const FastFrame& in)
      : in_(in), w_(in.frame.size.width), h_(in.frame.size.height), stride_(ring_stride(in.frame.size)) {
    p_ring_ = in.scratch;
    s_ring_ = p_ring_ + kPRingRows * stride_;
    zero_ = s_ring_ + kSRingRows * stride_;
    e_rows_ = zero_ + stride_;
    std::fill(in.scratch, zero_ + stride_, 0.0f);
  }

  LGMD_MEMBER_INLINE FastSums run() {
    int y = 0;
    while (y < h_) {
      if (h_ - y >= kBlockRows) {
        summation_block<kBlockRows>(y);
        y += kBlockRows;
      } else {
        summation_block<1>(y);
        y += 1;
      }
      products_until(y - 1);  // product row y' needs S of row y' + 1
    }
    products_until(h_);
    sums_.max_abs_ce = std::bit_cast<float>(max_abs_bits_);
    return sums_;
  }

 private:
  LGMD_MEMBER_INLINE float* p_row(int y) const {
    return (y < 0 || y >= h_ ? zero_ : p_ring_ + (y % kPRingRows) * stride_) + kPad;
  }
  LGMD_MEMBER_INLINE float* s_row(int y) const {
    return (y < 0 || y >= h_ ? zero_ : s_ring_ + (y % kSRingRows) * stride_) + kPad;
  }
  template <typename T>
  LGMD_MEMBER_INLINE T* plane_row(T* plane, int y) const {
    return plane + static_cast<ptrdiff_t>(y) * w_;
  }

  // S_f of rows y .. y+R-1 (makes the P_{f-1} rows they need first).
  template <int R>
  LGMD_MEMBER_INLINE void summation_block(int y) {
    for (; p_done_ < std::min(y + R + 2, h_); ++p_done_) {
      sums_.abs_p_prev += p_prev_row(plane_row(in_.prev, p_done_), plane_row(in_.prev2, p_done_), p_row(p_done_), w_);
    }
    const float* p[R + 4];
    const float* e[R];
    float* s[R];
    for (int k = 0; k < R + 4; ++k) {
      p[k] = p_row(y - 2 + k);
    }
    for (int r = 0; r < R; ++r) {
      copy_row(in_.frame, y + r, plane_row(in_.copy, y + r));
      // E_f = P_f = L_f - L_{f-1}, as floats first: with bytes in the loop below, GCC would vectorise it 64
      // cells at a time and run out of registers.
      float* e_row = e_rows_ + r * stride_;
      (void)p_prev_row(plane_row(in_.copy, y + r), plane_row(in_.prev, y + r), e_row, w_);
      e[r] = e_row;
      s[r] = s_row(y + r);
    }
    summation_rows<rule, R>(p, e, s, w_, in_.w_i);
  }

  // S_f * Ce_f of every row before `until` not done yet.
  LGMD_MEMBER_INLINE void products_until(int until) {
    while (products_done_ < until) {
      if (until - products_done_ >= kBlockRows) {
        product_block<kBlockRows>(products_done_);
        products_done_ += kBlockRows;
      } else {
        product_block<1>(products_done_);
        products_done_ += 1;
      }
    }
  }

  template <int R>
  LGMD_MEMBER_INLINE void product_block(int y) {
    const float* s[R + 2];
    float* product[R];
    std::int32_t key[R];
    for (int k = 0; k < R + 2; ++k) {
      s[k] = s_row(y - 1 + k);
    }
    for (int r = 0; r < R; ++r) {
      product[r] = plane_row(in_.product, y + r);
      key[r] = order_key(-__builtin_huge_valf());
    }
    product_rows<R>(s, product, w_, max_abs_bits_, key);
    for (int r = 0; r < R; ++r) {
      in_.row_max[y + r] = std::bit_cast<float>(order_key(std::bit_cast<float>(key[r])));
    }
  }

  const FastFrame& in_;
  int w_;
  int h_;
  ptrdiff_t stride_;
  float* p_ring_;
  float* s_ring_;
  float* zero_;
  float* e_rows_;  // E_f of the block's rows
  int p_done_ = 0;
  int products_done_ = 0;
  std::uint32_t max_abs_bits_ = 0;
  FastSums sums_;
};

}  // namespace

std::size_t fast_scratch_floats(Size size) {
  return static_cast<std::size_t>((kPRingRows + kSRingRows + 1 + kBlockRows) * ring_stride(size));
}

LGMD_DISPATCH FastSums fast_pass1(const FastFrame& in) {
  return in.rule == SRule::literal ? Pass1<SRule::literal>(in).run() : Pass1<SRule::rectified>(in).run();
}

namespace {

// Sum of |G| over G >= t_de in cell order, exactly as the reference adds them.
LGMD_ALWAYS_INLINE double k_in_order(const float* product, const float* row_max, Size size, float inv_omega,
                                     float t_de) {
  const int w = size.width;
  double k = 0.0;
  for (int y = 0; y < size.height; ++y) {
    if (!(row_max[y] * inv_omega >= t_de)) {
      continue;
    }
    const float* p = product + static_cast<ptrdiff_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      const float g = p[x] * inv_omega;
      if (g >= t_de) {
        k += static_cast<double>(std::fabs(g));
      }
    }
  }
  return k;
}

}  // namespace

// G_f = (S_f * Ce_f) * inv_omega rounds exactly as the reference's s * ce * inv_omega. Rows whose largest product
// cannot reach T_de are skipped (x -> x * inv_omega is monotone). K must equal the reference's in-order double
// sum bit for bit. Every term |G| >= T_de >= 2^e is a float, hence a multiple of q = 2^(e-23); while all sums stay
// below 2^53 q, every partial sum is exact in double, in any order, so the in-order sum is the exact sum and
// any other order gives the same bits (fast_k.cpp). Otherwise (T_de = 0 or a huge K) the terms are added in order.
LGMD_DISPATCH double fast_pass2(const float* product, const float* row_max, Size size, float inv_omega, float t_de) {
  if (t_de > 0.0f) {
    const double exact_below = std::ldexp(1.0, 52 + std::ilogb(t_de) - 23);  // 2^52 q: margin for rounding
    const double k = fast_k_reassociated(product, row_max, size, inv_omega, t_de);
    if (k < exact_below) {
      return k;
    }
  }
  return k_in_order(product, row_max, size, inv_omega, t_de);
}

void copy_luma(const FrameView& frame, std::uint8_t* out) {
  for (int y = 0; y < frame.size.height; ++y) {
    copy_row(frame, y, out + static_cast<ptrdiff_t>(y) * frame.size.width);
  }
}

}  // namespace lgmd::detail
