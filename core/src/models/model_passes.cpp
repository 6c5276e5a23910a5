// The models' fast row loops (model_passes.hpp). Each loop computes every cell with the same float operations in the
// same order as the model's reference loops, which add the taps of a convolution one by one and skip taps outside
// the frame. Here the taps outside the frame read the planes' zero padding instead: each such tap adds
// weight * 0 = +-0, and x + (+-0) = x for every x but -0, which no sum here can be (each starts from +0, as the
// reference's does). So the results are the reference's bits. What changes is the work: no bounds checks, the taps
// of a cell added in registers (not read and written back per tap), and the row loops built for the CPU's vector
// unit. The dispatch is the paper's fast path's (avx512_kernels.hpp): on x86-64 Linux each entry point is built for
// x86-64-v4, x86-64-v3 and baseline x86-64 and resolved when the program loads; elsewhere compiled once.
#include "model_passes.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "../avx512_kernels.hpp"
#include "../inhibition_kernel.hpp"
#include "model_avx512.hpp"

#if defined(__GNUC__)
#define LGMD_MODEL_INLINE inline __attribute__((always_inline))
#define LGMD_MODEL_LAMBDA __attribute__((always_inline))
#define LGMD_MODEL_UNROLL _Pragma("GCC unroll 16")
// The row loops read many rows of the same planes and write others; without this GCC gives up on the run-time
// alias checks it would need (more than its limit of 10) and leaves them scalar.
#define LGMD_MODEL_IVDEP _Pragma("GCC ivdep")
#else
#define LGMD_MODEL_INLINE inline
#define LGMD_MODEL_LAMBDA
#define LGMD_MODEL_UNROLL
#define LGMD_MODEL_IVDEP
#endif

// One version per instruction set (GCC function multiversioning, resolved when the program loads), as the paper's
// pass 1 (fast_pass.cpp); each inlines the same body, vectorised for its own instruction set. The versions are
// internal and called through a plain function: a caller in another file would bind to the default version.
#if defined(LGMD_X86_DISPATCH)
#define LGMD_MODEL_VERSIONS(ret, name, params, ...)                                   \
  namespace {                                                                         \
  __attribute__((target("arch=x86-64-v4"))) ret name##_for_cpu params __VA_ARGS__     \
      __attribute__((target("arch=x86-64-v3"))) ret name##_for_cpu params __VA_ARGS__ \
      __attribute__((target("default"))) ret name##_for_cpu params __VA_ARGS__        \
  }
#else
#define LGMD_MODEL_VERSIONS(ret, name, params, ...) \
  namespace {                                       \
  inline ret name##_for_cpu params __VA_ARGS__      \
  }
#endif

namespace lgmd::detail {

namespace {

using std::ptrdiff_t;

// Ce of the cell at `s` of a padded plane with rows `stride` apart: its 3 x 3 row sums as grouping_coefficient_of
// takes them.
LGMD_MODEL_INLINE float padded_grouping_coefficient(const float* __restrict s, ptrdiff_t stride) {
  const float above = (s[-stride - 1] + s[-stride]) + s[-stride + 1];
  const float at = (s[-1] + s[0]) + s[1];
  const float below = (s[stride - 1] + s[stride]) + s[stride + 1];
  return grouping_coefficient_of(above, at, below);
}

// The weights of a 3 x 3 kernel in kernel order (dy outer, dx inner, -1 to 1), as scalars so that they stay in
// registers.
struct Weights3 {
  float w0, w1, w2, w3, w4, w5, w6, w7, w8;
  explicit Weights3(const float* w)
      : w0(w[0]), w1(w[1]), w2(w[2]), w3(w[3]), w4(w[4]), w5(w[5]), w6(w[6]), w7(w[7]), w8(w[8]) {}
};

// sum += w_k X(x + dx_k, y + dy_k) for the 3 x 3 taps in kernel order; up, at and down are rows y - 1, y, y + 1.
LGMD_MODEL_INLINE float add_taps3(float sum, const Weights3& k, const float* __restrict up, const float* __restrict at,
                                  const float* __restrict down, ptrdiff_t x) {
  sum += k.w0 * up[x - 1];
  sum += k.w1 * up[x];
  sum += k.w2 * up[x + 1];
  sum += k.w3 * at[x - 1];
  sum += k.w4 * at[x];
  sum += k.w5 * at[x + 1];
  sum += k.w6 * down[x - 1];
  sum += k.w7 * down[x];
  sum += k.w8 * down[x + 1];
  return sum;
}

// O3-O5 of one row: on, on_prev, off and off_prev point at the row's first cell in padded planes.
LGMD_MODEL_INLINE void onoff_row(const float* on, const float* on_prev, const float* off, const float* off_prev,
                                 ptrdiff_t stride, ptrdiff_t count, const Weights3& now, const Weights3& before,
                                 float w_on, float w_off, float w_onoff, float* __restrict s_plane,
                                 float* __restrict inh_plane) {
  // Rows y - 1 (u), y (a) and y + 1 (d) of each.
  const float* __restrict on_u = on - stride;
  const float* __restrict on_a = on;
  const float* __restrict on_d = on + stride;
  const float* __restrict onp_u = on_prev - stride;
  const float* __restrict onp_a = on_prev;
  const float* __restrict onp_d = on_prev + stride;
  const float* __restrict off_u = off - stride;
  const float* __restrict off_a = off;
  const float* __restrict off_d = off + stride;
  const float* __restrict offp_u = off_prev - stride;
  const float* __restrict offp_a = off_prev;
  const float* __restrict offp_d = off_prev + stride;
  LGMD_MODEL_IVDEP
  for (ptrdiff_t x = 0; x < count; ++x) {
    // O3: the now taps on X_f, then the before taps on X_{f-1}, one by one from +0, as the reference's two
    // convolutions add them.
    const float i_on = add_taps3(add_taps3(0.0f, now, on_u, on_a, on_d, x), before, onp_u, onp_a, onp_d, x);
    const float i_off = add_taps3(add_taps3(0.0f, now, off_u, off_a, off_d, x), before, offp_u, offp_a, offp_d, x);
    const float son = std::max(0.0f, on_a[x] - w_on * i_on);
    const float soff = std::max(0.0f, off_a[x] - w_off * i_off);
    const float sum = son + soff + w_onoff * son * soff;
    s_plane[x] = sum;
    inh_plane[x] = i_on + i_off;
  }
}

template <bool kAvx512>
LGMD_MODEL_INLINE OnOffSums onoff_pass1_body(const FastLayout& layout, const OnOffPass& in) {
  const int w = layout.width;
  const int h = layout.height;
  const ptrdiff_t stride = layout.stride;
  const Weights3 now(in.now);
  const Weights3 before(in.before);
  const float dc = in.dc;
  const ptrdiff_t count = layout.row_cells();
  const float w_on = in.w_on;
  const float w_off = in.w_off;
  const float w_onoff = in.w_onoff;
  // The frame goes in blocks of 4 rows, each pass of a block while the rows it reads are in the L1 cache: O2 of
  // the rows O3 reads next, O3-O5 of the block, then O6 of the block before (it reads S one row below).
  int ranges = 0;
  std::int32_t max_ce_bits = 0;
  // (The lambdas are inlined: one left as a call would not inherit the version's target and would run baseline.)
  const auto o2_rows = [&](int y0, int y1) LGMD_MODEL_LAMBDA {
    for (int y = y0; y < y1; ++y) {
      const float* __restrict p = in.p + static_cast<ptrdiff_t>(y) * w;
      float* __restrict on = in.on + layout.row(y);
      float* __restrict off = in.off + layout.row(y);
      const float* __restrict on_prev = in.on_prev + layout.row(y);
      const float* __restrict off_prev = in.off_prev + layout.row(y);
      for (int x = 0; x < w; ++x) {
        on[x] = std::max(p[x], 0.0f) + dc * on_prev[x];
        off[x] = std::max(-p[x], 0.0f) + dc * off_prev[x];
      }
    }
  };
  // O6 up to the product: Ce from S's row sums (zero padding) and S * Ce, to whole vectors past each row's end as
  // O3-O5 runs (the cells between rows get S = 0, so their products are 0, as fast_pass2 needs), with the largest
  // product of each 4-row block (over the cells past the rows too: still an upper bound). S, Ce and the products
  // are never negative, so their bits order like their values and the maxima are integer maxima, which vectorise.
  // Then the maps s, i and ce (packed), and max |Ce| over the frame's own cells.
  const auto o6_rows = [&](int y0, int y1) LGMD_MODEL_LAMBDA {
    std::int32_t max_product_bits = 0;
    for (int y = y0; y < y1; ++y) {
      const float* __restrict s = in.s_plane + layout.row(y);
      float* __restrict ce = in.ce_plane + layout.row(y);
      float* __restrict product = in.product + layout.row(y);
      std::int32_t product_bits = 0;
      LGMD_MODEL_IVDEP
      for (ptrdiff_t x = 0; x < count; ++x) {
        const float value = padded_grouping_coefficient(s + x, stride);
        const float g = s[x] * value;
        ce[x] = value;
        product[x] = g;
        product_bits = std::max(product_bits, std::bit_cast<std::int32_t>(g));
      }
      max_product_bits = std::max(max_product_bits, product_bits);
      const float* __restrict i_row = in.inh_plane + layout.row(y);
      float* __restrict s_map = in.s + static_cast<ptrdiff_t>(y) * w;
      float* __restrict i_map = in.inh + static_cast<ptrdiff_t>(y) * w;
      float* __restrict ce_map = in.ce + static_cast<ptrdiff_t>(y) * w;
      std::int32_t ce_bits = 0;
      LGMD_MODEL_IVDEP
      for (int x = 0; x < w; ++x) {
        s_map[x] = s[x];
        i_map[x] = i_row[x];
        ce_map[x] = ce[x];
        ce_bits = std::max(ce_bits, std::bit_cast<std::int32_t>(ce[x]));
      }
      max_ce_bits = std::max(max_ce_bits, ce_bits);
    }
    in.ranges[ranges++] = ProductRange{y0, y1, max_product_bits};
  };
  o2_rows(0, std::min(1, h));
  for (int y0 = 0; y0 < h; y0 += 4) {
    const int y1 = std::min(y0 + 4, h);
    o2_rows(y0 + 1, std::min(y1 + 1, h));
    // O3-O5 of the block, each row to whole vectors past its end (FastLayout::row_cells), as the paper's fast
    // path runs its rows: a cell there is the next row's (or a padding cell's) computed from its own
    // neighbourhood, since the taps are the same offsets in the padded planes, so it is right, and rewritten with
    // the same value when its row comes. Where ON and OFF are 0 (the cells between rows, the rows below the
    // frame), S = max(0, 0 - w I) = +0: the planes' zero padding for Ce stays zero.
#if defined(LGMD_AVX512_KERNELS)
    if constexpr (kAvx512) {
      const ptrdiff_t r = layout.row(y0);
      avx512::onoff_rows(in.on + r, in.on_prev + r, in.off + r, in.off_prev + r, stride, count, y1 - y0, in.now,
                         in.before, w_on, w_off, w_onoff, in.s_plane + r, in.inh_plane + r);
    }
#endif
    if constexpr (!kAvx512) {
      for (int y = y0; y < y1; ++y) {
        const ptrdiff_t r = layout.row(y);
        onoff_row(in.on + r, in.on_prev + r, in.off + r, in.off_prev + r, stride, count, now, before, w_on, w_off,
                  w_onoff, in.s_plane + r, in.inh_plane + r);
      }
    }
    if (y0 > 0) o6_rows(y0 - 4, y0);
  }
  o6_rows((h - 1) / 4 * 4, h);
  return OnOffSums{std::bit_cast<float>(max_ce_bits), ranges};
}

LGMD_MODEL_INLINE void threshold_body(const FastLayout& layout, const float* product, float inv_omega, float t_de,
                                      float* g) {
  const int w = layout.width;
  for (int y = 0; y < layout.height; ++y) {
    const float* __restrict in = product + layout.row(y);
    float* __restrict out = g + static_cast<ptrdiff_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      const float v = in[x] * inv_omega;
      out[x] = v >= t_de ? v : 0.0f;
    }
  }
}

// Sums of |values| in 16 partial sums: cell x0 + 16 i + j of a run into sum j, the runs of every row into the same
// sums; total() adds them in a fixed tree.
class Lanes {
 public:
  static constexpr int kCount = 16;
  LGMD_MODEL_INLINE void add(const float* __restrict row, int x0, int x1) {
    int x = x0;
    for (; x + kCount <= x1; x += kCount) {
      LGMD_MODEL_UNROLL
      for (int j = 0; j < kCount; ++j) lane_[j] += static_cast<double>(std::fabs(row[x + j]));
    }
    for (int j = 0; x < x1; ++x, ++j) lane_[j] += static_cast<double>(std::fabs(row[x]));
  }
  [[nodiscard]] double total() const {
    double t[kCount];
    for (int j = 0; j < kCount; ++j) t[j] = lane_[j];
    for (int width = kCount / 2; width > 0; width /= 2) {
      for (int j = 0; j < width; ++j) t[j] += t[j + width];
    }
    return t[0];
  }

 private:
  double lane_[kCount] = {};
};

// The adaptive model's threshold and latency in one pass: threshold_body's G~, then the latency's update and the sums
// (model_passes.hpp), cell for cell the reference's operations.
LGMD_MODEL_INLINE void threshold_latency_body(const FastLayout& layout, const float* product, float inv_omega,
                                              float t_de, float* g, float* g_prev, float alpha, double& k, double& left,
                                              double& right) {
  const int w = layout.width;
  const int half = w / 2;
  const bool odd = (w % 2) != 0;
  const float rest = 1.0f - alpha;
  Lanes l;
  Lanes r;
  double mid = 0.0;
  for (int y = 0; y < layout.height; ++y) {
    const float* __restrict in = product + layout.row(y);
    float* __restrict row = g + static_cast<ptrdiff_t>(y) * w;
    float* __restrict prev = g_prev + static_cast<ptrdiff_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      const float p = in[x] * inv_omega;
      const float kept = p >= t_de ? p : 0.0f;
      const float v = alpha * kept + rest * prev[x];
      row[x] = v;
      prev[x] = v;
    }
    l.add(row, 0, half);
    r.add(row, odd ? half + 1 : half, w);
    if (odd) {
      mid += static_cast<double>(std::fabs(row[half]));
    }
  }
  const double lt = l.total();
  const double rt = r.total();
  k = (lt + rt) + mid;
  left = lt + 0.5 * mid;
  right = rt + 0.5 * mid;
}

LGMD_MODEL_INLINE std::uint64_t photoreceptor_body(const FrameView& frame, float* luma, const float* luma_prev,
                                                   float* p, bool first) {
  const int w = frame.size.width;
  std::uint64_t abs_sum = 0;
  for (int y = 0; y < frame.size.height; ++y) {
    const std::uint8_t* __restrict in = frame.data + static_cast<ptrdiff_t>(y) * frame.row_pitch;
    float* __restrict l_row = luma + static_cast<ptrdiff_t>(y) * w;
    const float* __restrict prev_row = luma_prev + static_cast<ptrdiff_t>(y) * w;
    float* __restrict p_row = p + static_cast<ptrdiff_t>(y) * w;
    if (frame.pixel_stride == 1) {
      for (int x = 0; x < w; ++x) l_row[x] = static_cast<float>(in[x]);
    } else {
      for (int x = 0; x < w; ++x) l_row[x] = static_cast<float>(in[static_cast<ptrdiff_t>(x) * frame.pixel_stride]);
    }
    if (first) {
      for (int x = 0; x < w; ++x) p_row[x] = 0.0f;
      continue;
    }
    std::uint32_t row_sum = 0;
    for (int x = 0; x < w; ++x) {
      const float d = l_row[x] - prev_row[x];
      p_row[x] = d;
      row_sum += static_cast<std::uint32_t>(static_cast<std::int32_t>(std::fabs(d)));
    }
    abs_sum += row_sum;
  }
  return abs_sum;
}

// H of one row (SeparableKernel) over cells 0 to count - 1 of a padded row: the terms h_j (in(x - j) + in(x + j))
// (j = 0: h_0 in(x)) of the j in kMask from j = 3 down, as the reference adds them (it starts from +0, which adds
// nothing here: every term is a product of non-negative floats, never -0). After term j the sum so far goes to
// out[j] if kStores has j, so the suffixes {lo..3} of one mask, which is what the far ring's rows are, come from one
// pass.
#define LGMD_DLGMD_TERM(j) ((j) == 0 ? h0 * in[x] : h##j * (in[x - (j)] + in[x + (j)]))
template <unsigned kMask, unsigned kStores>
LGMD_MODEL_INLINE void horizontal_row(const float* __restrict in, float* const (&out)[4], ptrdiff_t count,
                                      const float (&h)[4]) {
  constexpr int kTop = std::bit_width(kMask) - 1;
  const float h0 = h[0];
  const float h1 = h[1];
  const float h2 = h[2];
  const float h3 = h[3];
  float* __restrict o0 = out[0];
  float* __restrict o1 = out[1];
  float* __restrict o2 = out[2];
  float* __restrict o3 = out[3];
  LGMD_MODEL_IVDEP
  for (ptrdiff_t x = 0; x < count; ++x) {
    float sum = kTop == 3   ? LGMD_DLGMD_TERM(3)
                : kTop == 2 ? LGMD_DLGMD_TERM(2)
                : kTop == 1 ? LGMD_DLGMD_TERM(1)
                            : LGMD_DLGMD_TERM(0);
    if constexpr ((kStores & 8U) != 0) o3[x] = sum;
    if constexpr (kTop > 2 && (kMask & 4U) != 0) sum += LGMD_DLGMD_TERM(2);
    if constexpr ((kStores & 4U) != 0) o2[x] = sum;
    if constexpr (kTop > 1 && (kMask & 2U) != 0) sum += LGMD_DLGMD_TERM(1);
    if constexpr ((kStores & 2U) != 0) o1[x] = sum;
    if constexpr (kTop > 0 && (kMask & 1U) != 0) sum += LGMD_DLGMD_TERM(0);
    if constexpr ((kStores & 1U) != 0) o0[x] = sum;
  }
}
#undef LGMD_DLGMD_TERM

// One mask's H into out[lowest j of the mask].
LGMD_MODEL_INLINE void horizontal_row(unsigned mask, const float* in, float* const (&out)[4], ptrdiff_t count,
                                      const float (&h)[4]) {
  switch (mask) {
#define LGMD_MODEL_MASK(m) \
  case m: horizontal_row<m, (m) & (0U - (m))>(in, out, count, h); break;
    LGMD_MODEL_MASK(1)
    LGMD_MODEL_MASK(2)
    LGMD_MODEL_MASK(3)
    LGMD_MODEL_MASK(4)
    LGMD_MODEL_MASK(5)
    LGMD_MODEL_MASK(6)
    LGMD_MODEL_MASK(7)
    LGMD_MODEL_MASK(8)
    LGMD_MODEL_MASK(9)
    LGMD_MODEL_MASK(10)
    LGMD_MODEL_MASK(11)
    LGMD_MODEL_MASK(12)
    LGMD_MODEL_MASK(13)
    LGMD_MODEL_MASK(14)
    LGMD_MODEL_MASK(15)
#undef LGMD_MODEL_MASK
    default: break;
  }
}

// The suffixes {lo..3} for the lo in `stores` in one pass, each into out[lo].
LGMD_MODEL_INLINE void suffix_rows(unsigned stores, const float* in, float* const (&out)[4], ptrdiff_t count,
                                   const float (&h)[4]) {
  switch (stores) {
#define LGMD_MODEL_STORES(m) \
  case m: horizontal_row<0xFU & ~(((m) & (0U - (m))) - 1U), m>(in, out, count, h); break;
    LGMD_MODEL_STORES(1)
    LGMD_MODEL_STORES(2)
    LGMD_MODEL_STORES(3)
    LGMD_MODEL_STORES(4)
    LGMD_MODEL_STORES(5)
    LGMD_MODEL_STORES(6)
    LGMD_MODEL_STORES(7)
    LGMD_MODEL_STORES(8)
    LGMD_MODEL_STORES(9)
    LGMD_MODEL_STORES(10)
    LGMD_MODEL_STORES(11)
    LGMD_MODEL_STORES(12)
    LGMD_MODEL_STORES(13)
    LGMD_MODEL_STORES(14)
    LGMD_MODEL_STORES(15)
#undef LGMD_MODEL_STORES
    default: break;
  }
}

// One kernel's vertical sum over cells 0 to count - 1 (SeparableKernel): rows[0] is H_0 of the output row,
// rows[2d - 1] and rows[2d] H_d of the rows d above and below, for the d in kRows (the rows with taps), in order of
// d as the reference adds them. kKind 0 stores it to a; 1 to b; 2 adds it to b (I = near + far) and stores
// max(0, a - I) to a (S).
#define LGMD_DLGMD_ROW(d) \
  ((d) == 0 ? v0 * r0[x] : (d) == 1 ? v1 * (r1[x] + r2[x]) : (d) == 2 ? v2 * (r3[x] + r4[x]) : v3 * (r5[x] + r6[x]))
template <unsigned kRows, int kKind>
LGMD_MODEL_INLINE void vertical_row(const float* const (&rows)[7], const float (&v)[4], float* __restrict a,
                                    float* __restrict b, ptrdiff_t count) {
  constexpr int kFirst = kRows == 0 ? 4 : std::countr_zero(kRows);
  const float* __restrict r0 = rows[0];
  const float* __restrict r1 = rows[1];
  const float* __restrict r2 = rows[2];
  const float* __restrict r3 = rows[3];
  const float* __restrict r4 = rows[4];
  const float* __restrict r5 = rows[5];
  const float* __restrict r6 = rows[6];
  const float v0 = v[0];
  const float v1 = v[1];
  const float v2 = v[2];
  const float v3 = v[3];
  LGMD_MODEL_IVDEP
  for (ptrdiff_t x = 0; x < count; ++x) {
    float sum = kFirst == 0   ? LGMD_DLGMD_ROW(0)
                : kFirst == 1 ? LGMD_DLGMD_ROW(1)
                : kFirst == 2 ? LGMD_DLGMD_ROW(2)
                : kFirst == 3 ? LGMD_DLGMD_ROW(3)
                              : 0.0f;
    if constexpr (kFirst < 1 && (kRows & 2U) != 0) sum += LGMD_DLGMD_ROW(1);
    if constexpr (kFirst < 2 && (kRows & 4U) != 0) sum += LGMD_DLGMD_ROW(2);
    if constexpr (kFirst < 3 && (kRows & 8U) != 0) sum += LGMD_DLGMD_ROW(3);
    if constexpr (kKind == 0) {
      a[x] = sum;
    } else if constexpr (kKind == 1) {
      b[x] = sum;
    } else {
      const float inh = b[x] + sum;
      b[x] = inh;
      a[x] = std::max(0.0f, a[x] - inh);
    }
  }
}
#undef LGMD_DLGMD_ROW

template <int kKind>
LGMD_MODEL_INLINE void vertical_row(unsigned rows_with_taps, const float* const (&rows)[7], const float (&v)[4],
                                    float* a, float* b, ptrdiff_t count) {
  switch (rows_with_taps) {
#define LGMD_MODEL_ROWS(m) \
  case m: vertical_row<m, kKind>(rows, v, a, b, count); break;
    LGMD_MODEL_ROWS(0)
    LGMD_MODEL_ROWS(1)
    LGMD_MODEL_ROWS(2)
    LGMD_MODEL_ROWS(3)
    LGMD_MODEL_ROWS(4)
    LGMD_MODEL_ROWS(5)
    LGMD_MODEL_ROWS(6)
    LGMD_MODEL_ROWS(7)
    LGMD_MODEL_ROWS(8)
    LGMD_MODEL_ROWS(9)
    LGMD_MODEL_ROWS(10)
    LGMD_MODEL_ROWS(11)
    LGMD_MODEL_ROWS(12)
    LGMD_MODEL_ROWS(13)
    LGMD_MODEL_ROWS(14)
    LGMD_MODEL_ROWS(15)
#undef LGMD_MODEL_ROWS
    default: break;
  }
}

// The D-LGMD's row loops as functions of their own (one version per instruction set, as the entry points): inlined
// into dlgmd_body, GCC's register allocation over the whole pass kept their row pointers on the stack and reloaded
// them every vector.
LGMD_MODEL_VERSIONS(void, dlgmd_horizontal,
                    (unsigned mask, unsigned stores, const float* in, float* const (&out)[4], ptrdiff_t count,
                     const float (&h)[4]),
                    {
                      if (stores == (mask & (0U - mask))) {
                        horizontal_row(mask, in, out, count, h);
                      } else {
                        suffix_rows(stores, in, out, count, h);
                      }
                    })
LGMD_MODEL_VERSIONS(void, dlgmd_vertical,
                    (int kind, unsigned rows_with_taps, const float* const (&rows)[7], const float (&v)[4], float* a,
                     float* b, ptrdiff_t count),
                    {
                      if (kind == 0) {
                        vertical_row<0>(rows_with_taps, rows, v, a, b, count);
                      } else if (kind == 1) {
                        vertical_row<1>(rows_with_taps, rows, v, a, b, count);
                      } else {
                        vertical_row<2>(rows_with_taps, rows, v, a, b, count);
                      }
                    })

struct VerticalRows {
  const float* rows[7];
  float v[4];
};

LGMD_MODEL_INLINE void dlgmd_body(const PaddedLayout& layout, const DlgmdPass& in, double& k, double& left,
                                  double& right) {
  const int w = layout.width;
  const int h = layout.height;
  constexpr int kR = kDlgmdRadius;
  const ptrdiff_t count = layout.row_cells();
  // D1: |P_f| in 0-1 units, as the reference computes it.
  for (int y = 0; y < h; ++y) {
    const float* __restrict p = in.p + static_cast<ptrdiff_t>(y) * w;
    float* __restrict a = in.abs[0] + layout.row(y);
    for (int x = 0; x < w; ++x) a[x] = std::fabs(p[x]) * (1.0f / 255.0f);
  }
  // Each kernel's distinct row masks, one slot of horizontal sums each. A kernel's masks that are suffixes {lo..3}
  // (the excitation's one, the far ring's) are made in one pass; the others (the near ring's segments) one by one.
  int slot_of[3][4];
  int slots = 0;
  unsigned suffix_stores[3] = {};
  int suffix_slot[3][4] = {};
  unsigned other_mask[kDlgmdSlots] = {};
  int other_slot[kDlgmdSlots] = {};
  int other_kernel[kDlgmdSlots] = {};
  int others = 0;
  for (int q = 0; q < 3; ++q) {
    unsigned seen[4] = {};
    int seen_slot[4] = {};
    int distinct = 0;
    for (int d = 0; d <= kR; ++d) {
      const unsigned m = in.kernels[q].mask[d];
      slot_of[q][d] = -1;
      if (m == 0) continue;
      for (int s = 0; s < distinct; ++s) {
        if (seen[s] == m) slot_of[q][d] = seen_slot[s];
      }
      if (slot_of[q][d] < 0) {
        seen[distinct] = m;
        seen_slot[distinct++] = slot_of[q][d] = slots++;
      }
    }
    bool suffixes = true;
    for (int s = 0; s < distinct; ++s) suffixes = suffixes && (seen[s] | (seen[s] - 1U)) == 0xFU;
    for (int s = 0; s < distinct; ++s) {
      if (suffixes) {
        const int lo = std::countr_zero(seen[s]);
        suffix_stores[q] |= 1U << lo;
        suffix_slot[q][lo] = seen_slot[s];
      } else {
        other_mask[others] = seen[s];
        other_slot[others] = seen_slot[s];
        other_kernel[others++] = q;
      }
    }
  }
  unsigned with_taps[3] = {};
  for (int q = 0; q < 3; ++q) {
    for (int d = 0; d <= kR; ++d) with_taps[q] |= slot_of[q][d] >= 0 ? 1U << d : 0U;
  }
  // The frame in bands of rows (all of it at 99 x 72; dlgmd_band_rows): a slot's buffer holds H of the band's
  // input rows y0 - 3 to y1 + 2 as one run of the padded plane's layout (rows `stride` apart, the cells between
  // and past the rows computed from their own neighbourhoods as the planes' runs are), made in one pass per slot
  // group; then each kernel's vertical sums over the band's rows in one pass. S of a band's last row is final
  // only once the next band has run (its run past the end reads rows not yet made), so D5 trails by a row.
  const ptrdiff_t stride = layout.stride;
  const int band = dlgmd_band_rows(layout);
  const ptrdiff_t slot_floats = dlgmd_slot_floats(layout);
  const int half = w / 2;
  const bool odd = (w % 2) != 0;
  const float threshold = in.threshold;
  Lanes l;
  Lanes r;
  double mid = 0.0;
  int done = 0;  // rows of D5 made
  for (int y0 = 0; y0 < h; y0 += band) {
    const int y1 = std::min(y0 + band, h);
    const ptrdiff_t in_run = static_cast<ptrdiff_t>(y1 - y0 + 2 * kR - 1) * stride + count;
    const ptrdiff_t out_run = static_cast<ptrdiff_t>(y1 - y0 - 1) * stride + count;
    const ptrdiff_t first = layout.row(y0 - kR);
    for (int q = 0; q < 3; ++q) {
      if (suffix_stores[q] == 0) continue;
      float* out[4] = {};
      for (int lo = 0; lo <= kR; ++lo) {
        if (((suffix_stores[q] >> lo) & 1U) != 0) out[lo] = in.rings + suffix_slot[q][lo] * slot_floats;
      }
      dlgmd_horizontal_for_cpu(0xFU, suffix_stores[q], in.abs[q] + first, out, in_run, in.kernels[q].h);
    }
    for (int o = 0; o < others; ++o) {
      float* out[4] = {};
      out[std::countr_zero(other_mask[o])] = in.rings + other_slot[o] * slot_floats;
      dlgmd_horizontal_for_cpu(other_mask[o], other_mask[o] & (0U - other_mask[o]), in.abs[other_kernel[o]] + first,
                               out, in_run, in.kernels[other_kernel[o]].h);
    }
    // D2-D4 of the band's rows: E, the near and far sums, I = near + far and S = max(0, E - I), each kernel's sum
    // as the reference adds it. Output row y0 + k reads buffer rows k + 3 -+ d.
    VerticalRows vr[3];
    for (int q = 0; q < 3; ++q) {
      for (int d = 0; d <= kR; ++d) {
        const float* buffer = in.rings + std::max(slot_of[q][d], 0) * slot_floats;  // unread without taps
        vr[q].v[d] = in.kernels[q].v[d];
        if (d == 0) {
          vr[q].rows[0] = buffer + kR * stride;
        } else {
          vr[q].rows[2 * d - 1] = buffer + (kR - d) * stride;
          vr[q].rows[2 * d] = buffer + (kR + d) * stride;
        }
      }
    }
    float* s_run = in.s_plane + layout.row(y0);
    float* i_run = in.i_plane + layout.row(y0);
    dlgmd_vertical_for_cpu(0, with_taps[0], vr[0].rows, vr[0].v, s_run, i_run, out_run);
    dlgmd_vertical_for_cpu(1, with_taps[1], vr[1].rows, vr[1].v, s_run, i_run, out_run);
    dlgmd_vertical_for_cpu(2, with_taps[2], vr[2].rows, vr[2].v, s_run, i_run, out_run);
    // The cells between rows are Ce's zero padding (S there is not 0: E spreads into them).
    for (int y = y0; y < y1; ++y) std::fill(in.s_plane + layout.row(y) + w, in.s_plane + layout.row(y) + w + kR, 0.0f);
    if (y1 == h) {
      // The last row's run past its end wrote the margin rows below: zero again.
      std::fill(in.s_plane + layout.row(h - 1) + w, in.s_plane + layout.row(h - 1) + count, 0.0f);
    }
    const int ready = y1 == h ? h : y1 - 1;
    // D5 of the rows whose S neighbours are final: Ce (the paper's row sums), G = S * Ce and G~, with the maps; K
    // and its halves as threshold_latency_sums adds them.
    for (int y = done; y < ready; ++y) {
      const float* __restrict sp = in.s_plane + layout.row(y);
      const float* __restrict ip = in.i_plane + layout.row(y);
      float* __restrict s = in.s + static_cast<ptrdiff_t>(y) * w;
      float* __restrict inh = in.inh + static_cast<ptrdiff_t>(y) * w;
      float* __restrict ce = in.ce + static_cast<ptrdiff_t>(y) * w;
      float* __restrict g = in.g + static_cast<ptrdiff_t>(y) * w;
      LGMD_MODEL_IVDEP
      for (int x = 0; x < w; ++x) {
        const float value = padded_grouping_coefficient(sp + x, stride);
        const float v = sp[x] * value;
        s[x] = sp[x];
        inh[x] = ip[x];
        ce[x] = value;
        g[x] = v >= threshold && v > 0.0f ? std::min(v, 1.0f) : 0.0f;
      }
      l.add(g, 0, half);
      r.add(g, odd ? half + 1 : half, w);
      if (odd) {
        mid += static_cast<double>(std::fabs(g[half]));
      }
    }
    done = ready;
  }
  const double lt = l.total();
  const double rt = r.total();
  k = (lt + rt) + mid;
  left = lt + 0.5 * mid;
  right = rt + 0.5 * mid;
}

// sum_j of G E_t and G^2 in 16 partial sums each (cell x0 + 16 i + j into sum j), over the runs of every row.
struct HornLanes {
  static constexpr int kCount = 16;
  double ge[kCount] = {};
  double gg[kCount] = {};
  [[nodiscard]] static double total(const double* lanes) {
    double t[kCount];
    for (int j = 0; j < kCount; ++j) t[j] = lanes[j];
    for (int width = kCount / 2; width > 0; width /= 2) {
      for (int j = 0; j < width; ++j) t[j] += t[j + width];
    }
    return t[0];
  }
};

// H3 over cells [x0, x1) of one row: G = (x - cx) E_x + (y - cy) E_y in double, as the reference computes it, into
// the map and the sums.
LGMD_MODEL_INLINE void horn_run(const float* __restrict ex, const float* __restrict ey, const float* __restrict et,
                                float* __restrict radial, int x0, int x1, double cx, double dy, HornLanes& acc) {
  int x = x0;
  for (; x + HornLanes::kCount <= x1; x += HornLanes::kCount) {
    LGMD_MODEL_UNROLL
    for (int j = 0; j < HornLanes::kCount; ++j) {
      const double g = (x + j - cx) * static_cast<double>(ex[x + j]) + dy * static_cast<double>(ey[x + j]);
      radial[x + j] = static_cast<float>(g);
      acc.ge[j] += g * static_cast<double>(et[x + j]);
      acc.gg[j] += g * g;
    }
  }
  for (int j = 0; x < x1; ++x, ++j) {
    const double g = (x - cx) * static_cast<double>(ex[x]) + dy * static_cast<double>(ey[x]);
    radial[x] = static_cast<float>(g);
    acc.ge[j] += g * static_cast<double>(et[x]);
    acc.gg[j] += g * g;
  }
}

template <bool kAvx512>
LGMD_MODEL_INLINE HornSums horn_body(Size size, const HornPass& in) {
  const int w = size.width;
  const int h = size.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  {
    const float* __restrict l = in.luma;
    const float* __restrict lp = in.luma_prev;
    float* __restrict m = in.mean;
    for (std::size_t k = 0; k < n; ++k) m[k] = 0.5f * (l[k] + lp[k]);
  }
  const double cx = (w - 1) / 2.0;
  const double cy = (h - 1) / 2.0;
  const int half = w / 2;
  const bool odd = (w % 2) != 0;
  HornLanes left;
  HornLanes right;
  double mid_ge = 0.0;
  double mid_gg = 0.0;
  for (int y = 0; y < h; ++y) {
    // H2: central differences of the mean, one-sided at the border, as the reference divides them.
    const float* __restrict m = in.mean + static_cast<ptrdiff_t>(y) * w;
    const int y0 = std::max(y - 1, 0);
    const int y1 = std::min(y + 1, h - 1);
    const float* __restrict up = in.mean + static_cast<ptrdiff_t>(y0) * w;
    const float* __restrict down = in.mean + static_cast<ptrdiff_t>(y1) * w;
    const auto y_span = static_cast<float>(y1 - y0);
    float* __restrict ex = in.ex + static_cast<ptrdiff_t>(y) * w;
    float* __restrict ey = in.ey + static_cast<ptrdiff_t>(y) * w;
    ex[0] = (m[1] - m[0]) / 1.0f;
    for (int x = 1; x < w - 1; ++x) ex[x] = (m[x + 1] - m[x - 1]) / 2.0f;
    ex[w - 1] = (m[w - 1] - m[w - 2]) / 1.0f;
    for (int x = 0; x < w; ++x) ey[x] = (down[x] - up[x]) / y_span;
    // H3 and the sums per half.
    const double dy = y - cy;
    const float* et = in.et + static_cast<ptrdiff_t>(y) * w;
    float* radial = in.radial + static_cast<ptrdiff_t>(y) * w;
#if defined(LGMD_AVX512_KERNELS)
    if constexpr (kAvx512) {
      avx512::horn_row(ex, ey, et, radial, 0, half, cx, dy, left.ge, left.gg);
      avx512::horn_row(ex, ey, et, radial, odd ? half + 1 : half, w, cx, dy, right.ge, right.gg);
    } else
#endif
    {
      horn_run(ex, ey, et, radial, 0, half, cx, dy, left);
      horn_run(ex, ey, et, radial, odd ? half + 1 : half, w, cx, dy, right);
    }
    if (odd) {
      const double g = (half - cx) * static_cast<double>(ex[half]) + dy * static_cast<double>(ey[half]);
      radial[half] = static_cast<float>(g);
      mid_ge += 0.5 * g * static_cast<double>(et[half]);
      mid_gg += 0.5 * g * g;
    }
  }
  HornSums sums;
  sums.ge[0] = HornLanes::total(left.ge) + mid_ge;
  sums.gg[0] = HornLanes::total(left.gg) + mid_gg;
  sums.ge[1] = HornLanes::total(right.ge) + mid_ge;
  sums.gg[1] = HornLanes::total(right.gg) + mid_gg;
  return sums;
}

LGMD_MODEL_INLINE void horn_residual_body(const float* __restrict radial, const float* __restrict et, std::size_t cells,
                                          double c, float* __restrict g) {
  for (std::size_t k = 0; k < cells; ++k)
    g[k] = static_cast<float>(c * static_cast<double>(radial[k]) + static_cast<double>(et[k]));
}

}  // namespace

// onoff_pass1's AVX-512 version runs the hand-written row kernel (model_avx512.hpp), which gives the same bits.
#if defined(LGMD_X86_DISPATCH)
namespace {
__attribute__((target("arch=x86-64-v4"))) OnOffSums onoff_pass1_for_cpu(const FastLayout& layout, const OnOffPass& in) {
  return onoff_pass1_body<true>(layout, in);
}
__attribute__((target("arch=x86-64-v3"))) OnOffSums onoff_pass1_for_cpu(const FastLayout& layout, const OnOffPass& in) {
  return onoff_pass1_body<false>(layout, in);
}
__attribute__((target("default"))) OnOffSums onoff_pass1_for_cpu(const FastLayout& layout, const OnOffPass& in) {
  return onoff_pass1_body<false>(layout, in);
}
}  // namespace
#else
namespace {
#if defined(LGMD_AVX512_KERNELS)
constexpr bool kModelAvx512 = true;
#else
constexpr bool kModelAvx512 = false;
#endif
inline OnOffSums onoff_pass1_for_cpu(const FastLayout& layout, const OnOffPass& in) {
  return onoff_pass1_body<kModelAvx512>(layout, in);
}
}  // namespace
#endif
LGMD_MODEL_VERSIONS(void, threshold_products,
                    (const FastLayout& layout, const float* product, float inv_omega, float t_de, float* g),
                    { threshold_body(layout, product, inv_omega, t_de, g); })
LGMD_MODEL_VERSIONS(void, threshold_latency_sums,
                    (const FastLayout& layout, const float* product, float inv_omega, float t_de, float* g,
                     float* g_prev, float alpha, double& k, double& left, double& right),
                    { threshold_latency_body(layout, product, inv_omega, t_de, g, g_prev, alpha, k, left, right); })

// photoreceptor's AVX-512 version runs its rows through model_avx512.hpp's kernel where pixels are packed.
#if defined(LGMD_X86_DISPATCH)
namespace {
__attribute__((target("arch=x86-64-v4"))) std::uint64_t photoreceptor_for_cpu(const FrameView& frame, float* luma,
                                                                              const float* luma_prev, float* p,
                                                                              bool first) {
  if (frame.pixel_stride != 1) {
    return photoreceptor_body(frame, luma, luma_prev, p, first);
  }
  const int w = frame.size.width;
  std::uint64_t abs_sum = 0;
  for (int y = 0; y < frame.size.height; ++y) {
    const ptrdiff_t at = static_cast<ptrdiff_t>(y) * w;
    abs_sum += avx512::photoreceptor_row(frame.data + static_cast<ptrdiff_t>(y) * frame.row_pitch, luma + at,
                                         luma_prev + at, p + at, w, first);
  }
  return abs_sum;
}
__attribute__((target("arch=x86-64-v3"))) std::uint64_t photoreceptor_for_cpu(const FrameView& frame, float* luma,
                                                                              const float* luma_prev, float* p,
                                                                              bool first) {
  return photoreceptor_body(frame, luma, luma_prev, p, first);
}
__attribute__((target("default"))) std::uint64_t photoreceptor_for_cpu(const FrameView& frame, float* luma,
                                                                       const float* luma_prev, float* p, bool first) {
  return photoreceptor_body(frame, luma, luma_prev, p, first);
}
}  // namespace
#else
LGMD_MODEL_VERSIONS(std::uint64_t, photoreceptor,
                    (const FrameView& frame, float* luma, const float* luma_prev, float* p, bool first),
                    { return photoreceptor_body(frame, luma, luma_prev, p, first); })
#endif

std::uint64_t photoreceptor(const FrameView& frame, float* luma, const float* luma_prev, float* p, bool first) {
  return photoreceptor_for_cpu(frame, luma, luma_prev, p, first);
}

LGMD_MODEL_VERSIONS(void, dlgmd_pass,
                    (const PaddedLayout& layout, const DlgmdPass& in, double& k, double& left, double& right),
                    { dlgmd_body(layout, in, k, left, right); })

void dlgmd_pass(const PaddedLayout& layout, const DlgmdPass& in, double& k, double& left, double& right) {
  dlgmd_pass_for_cpu(layout, in, k, left, right);
}

int dlgmd_band_rows(const PaddedLayout& layout) {
  // A band's buffers (kDlgmdSlots of them) within 2^18 floats, 1 MB: the L2 cache of the machines measured.
  const auto rows = static_cast<int>((ptrdiff_t{1} << 18) / (kDlgmdSlots * layout.stride)) - 2 * kDlgmdRadius;
  return std::max(1, std::min(std::max(rows, 8), layout.height));
}

std::ptrdiff_t dlgmd_slot_floats(const PaddedLayout& layout) {
  return static_cast<ptrdiff_t>(dlgmd_band_rows(layout) + 2 * kDlgmdRadius) * layout.stride + layout.row_cells();
}

std::size_t dlgmd_ring_floats(const PaddedLayout& layout) {
  return static_cast<std::size_t>(kDlgmdSlots) * static_cast<std::size_t>(dlgmd_slot_floats(layout));
}

// horn_pass's AVX-512 version runs each row's H3 through model_avx512.hpp's kernel, which gives the same bits.
#if defined(LGMD_X86_DISPATCH)
namespace {
__attribute__((target("arch=x86-64-v4"))) HornSums horn_pass_for_cpu(Size size, const HornPass& in) {
  return horn_body<true>(size, in);
}
__attribute__((target("arch=x86-64-v3"))) HornSums horn_pass_for_cpu(Size size, const HornPass& in) {
  return horn_body<false>(size, in);
}
__attribute__((target("default"))) HornSums horn_pass_for_cpu(Size size, const HornPass& in) {
  return horn_body<false>(size, in);
}
}  // namespace
#else
namespace {
inline HornSums horn_pass_for_cpu(Size size, const HornPass& in) {
  return horn_body<kModelAvx512>(size, in);
}
}  // namespace
#endif
LGMD_MODEL_VERSIONS(void, horn_residual, (const float* radial, const float* et, std::size_t cells, double c, float* g),
                    { horn_residual_body(radial, et, cells, c, g); })

namespace {

// One blur pass with R taps a side known at compile time, so that each row is one vectorised loop over its cells.
template <int R>
LGMD_MODEL_INLINE void lplc2_blur_taps(const float* in, float* tmp, float* out, Size size, const float* weight) {
  const int w = size.width;
  const int h = size.height;
  const auto sw = static_cast<std::size_t>(w);
  // Horizontal: clamped columns near the border, plain loads inside.
  for (int y = 0; y < h; ++y) {
    const float* __restrict row = in + static_cast<std::size_t>(y) * sw;
    float* __restrict dst = tmp + static_cast<std::size_t>(y) * sw;
    const auto clamped = [&](int x) LGMD_MODEL_LAMBDA {
      float s = weight[0] * row[x];
      for (int k = 1; k <= R; ++k) s += weight[k] * (row[std::max(x - k, 0)] + row[std::min(x + k, w - 1)]);
      return s;
    };
    const int lo = std::min(R, w);
    const int hi = std::max(lo, w - R);
    for (int x = 0; x < lo; ++x) dst[x] = clamped(x);
    for (int x = lo; x < hi; ++x) {
      float s = weight[0] * row[x];
      LGMD_MODEL_UNROLL
      for (int k = 1; k <= R; ++k) s += weight[k] * (row[x - k] + row[x + k]);
      dst[x] = s;
    }
    for (int x = hi; x < w; ++x) dst[x] = clamped(x);
  }
  // Vertical: the clamped rows picked once per output row.
  for (int y = 0; y < h; ++y) {
    const float* rows[2 * R + 1];
    for (int k = -R; k <= R; ++k) rows[k + R] = tmp + static_cast<std::size_t>(std::clamp(y + k, 0, h - 1)) * sw;
    float* __restrict dst = out + static_cast<std::size_t>(y) * sw;
    LGMD_MODEL_IVDEP
    for (int x = 0; x < w; ++x) {
      float s = weight[0] * rows[R][x];
      LGMD_MODEL_UNROLL
      for (int k = 1; k <= R; ++k) s += weight[k] * (rows[R - k][x] + rows[R + k][x]);
      dst[x] = s;
    }
  }
}

LGMD_MODEL_INLINE void lplc2_blur_body(const float* in, float* tmp, float* out, Size size, const float* weight, int r) {
  switch (r) {
    case 1: lplc2_blur_taps<1>(in, tmp, out, size, weight); break;
    case 2: lplc2_blur_taps<2>(in, tmp, out, size, weight); break;
    case 3: lplc2_blur_taps<3>(in, tmp, out, size, weight); break;
    case 4: lplc2_blur_taps<4>(in, tmp, out, size, weight); break;
    case 5: lplc2_blur_taps<5>(in, tmp, out, size, weight); break;
    case 6: lplc2_blur_taps<6>(in, tmp, out, size, weight); break;
    case 7: lplc2_blur_taps<7>(in, tmp, out, size, weight); break;
    default: lplc2_blur_taps<8>(in, tmp, out, size, weight); break;
  }
}

LGMD_MODEL_INLINE void lplc2_correlators_body(const float* change, const float* change_prev, float* rx, float* ry,
                                              Size size, int d) {
  const int w = size.width;
  const int h = size.height;
  const auto sw = static_cast<std::size_t>(w);
  for (int y = 0; y < h; ++y) {
    const float* __restrict c = change + static_cast<std::size_t>(y) * sw;
    const float* __restrict p = change_prev + static_cast<std::size_t>(y) * sw;
    float* __restrict out_x = rx + static_cast<std::size_t>(y) * sw;
    float* __restrict out_y = ry + static_cast<std::size_t>(y) * sw;
    const int inner = std::max(0, w - d);
    for (int x = 0; x < inner; ++x) out_x[x] = c[x + d] * p[x] - c[x] * p[x + d];
    for (int x = inner; x < w; ++x) out_x[x] = 0.0f;
    if (y + d < h) {
      const float* __restrict c_below = c + static_cast<std::size_t>(d) * sw;
      const float* __restrict p_below = p + static_cast<std::size_t>(d) * sw;
      for (int x = 0; x < w; ++x) out_y[x] = c_below[x] * p[x] - c[x] * p_below[x];
    } else {
      for (int x = 0; x < w; ++x) out_y[x] = 0.0f;
    }
  }
}

LGMD_MODEL_INLINE void lplc2_table_body(const float* map, float* table, Size size) {
  const int w = size.width;
  const int h = size.height;
  const auto sw = static_cast<std::size_t>(w);
  const std::size_t stride = 2 * (sw + 1);  // floats per table row
  for (std::size_t k = 0; k < stride; ++k) table[k] = 0.0f;
  // Row y's running sums into table row y + 1, eight rows at a time (eight independent chains of additions).
  constexpr int kRows = 8;
  int y = 0;
  for (; y + kRows <= h; y += kRows) {
    const float* m = map + static_cast<std::size_t>(y) * sw;
    float* t = table + static_cast<std::size_t>(y + 1) * stride;
    double a[kRows] = {};
    for (std::size_t j = 0; j < kRows; ++j) store_double(t + j * stride, 0.0);
    for (std::size_t x = 0; x < sw; ++x) {
      LGMD_MODEL_UNROLL
      for (std::size_t j = 0; j < kRows; ++j) {
        a[j] += static_cast<double>(m[j * sw + x]);
        store_double(t + j * stride + 2 * (x + 1), a[j]);
      }
    }
  }
  for (; y < h; ++y) {
    const float* m = map + static_cast<std::size_t>(y) * sw;
    float* t = table + static_cast<std::size_t>(y + 1) * stride;
    double a = 0.0;
    store_double(t, 0.0);
    for (std::size_t x = 0; x < sw; ++x) {
      a += static_cast<double>(m[x]);
      store_double(t + 2 * (x + 1), a);
    }
  }
  // Then down the columns: T(y + 1, x) = T(y, x) + (the running sum in it).
  for (int yy = 1; yy <= h; ++yy) {
    const float* __restrict above = table + static_cast<std::size_t>(yy - 1) * stride;
    float* __restrict here = table + static_cast<std::size_t>(yy) * stride;
    for (std::size_t x = 1; x <= sw; ++x)
      store_double(here + 2 * x, load_double(above + 2 * x) + load_double(here + 2 * x));
  }
}

}  // namespace

LGMD_MODEL_VERSIONS(void, lplc2_blur, (const float* in, float* tmp, float* out, Size size, const float* weight, int r),
                    { lplc2_blur_body(in, tmp, out, size, weight, r); })
LGMD_MODEL_VERSIONS(void, lplc2_correlators,
                    (const float* change, const float* change_prev, float* rx, float* ry, Size size, int base),
                    { lplc2_correlators_body(change, change_prev, rx, ry, size, base); })
LGMD_MODEL_VERSIONS(void, lplc2_table, (const float* map, float* table, Size size),
                    { lplc2_table_body(map, table, size); })

void lplc2_blur(const float* in, float* tmp, float* out, Size size, const float* weight, int r) {
  lplc2_blur_for_cpu(in, tmp, out, size, weight, r);
}

void lplc2_correlators(const float* change, const float* change_prev, float* rx, float* ry, Size size, int base) {
  lplc2_correlators_for_cpu(change, change_prev, rx, ry, size, base);
}

void lplc2_table(const float* map, float* table, Size size) {
  lplc2_table_for_cpu(map, table, size);
}

HornSums horn_pass(Size size, const HornPass& in) {
  return horn_pass_for_cpu(size, in);
}

void horn_residual(const float* radial, const float* et, std::size_t cells, double c, float* g) {
  horn_residual_for_cpu(radial, et, cells, c, g);
}

OnOffSums onoff_pass1(const FastLayout& layout, const OnOffPass& in) {
  return onoff_pass1_for_cpu(layout, in);
}

void threshold_products(const FastLayout& layout, const float* product, float inv_omega, float t_de, float* g) {
  threshold_products_for_cpu(layout, product, inv_omega, t_de, g);
}

void threshold_latency_sums(const FastLayout& layout, const float* product, float inv_omega, float t_de, float* g,
                            float* g_prev, float alpha, double& k, double& left, double& right) {
  threshold_latency_sums_for_cpu(layout, product, inv_omega, t_de, g, g_prev, alpha, k, left, right);
}

}  // namespace lgmd::detail
