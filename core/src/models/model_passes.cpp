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
#define LGMD_MODEL_UNROLL _Pragma("GCC unroll 16")
// The row loops read many rows of the same planes and write others; without this GCC gives up on the run-time
// alias checks it would need (more than its limit of 10) and leaves them scalar.
#define LGMD_MODEL_IVDEP _Pragma("GCC ivdep")
#else
#define LGMD_MODEL_INLINE inline
#define LGMD_MODEL_UNROLL
#define LGMD_MODEL_IVDEP
#endif

namespace lgmd::detail {

namespace {

using std::ptrdiff_t;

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
  // O2 for the whole frame first: I of row y reads ON_f and OFF_f of row y + 1.
  for (int y = 0; y < h; ++y) {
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
  // O3-O5 row by row, each to whole vectors past its end (FastLayout::row_cells), as the paper's fast path runs
  // its rows: a cell there is the next row's (or a padding cell's) computed from its own neighbourhood, since the
  // taps are the same offsets in the padded planes, so it is right, and rewritten with the same value when its row
  // comes. Where ON and OFF are 0 (the cells between rows, the rows below the frame), S = max(0, 0 - w I) = +0:
  // the planes' zero padding for Ce stays zero.
  const ptrdiff_t count = layout.row_cells();
  const float w_on = in.w_on;
  const float w_off = in.w_off;
  const float w_onoff = in.w_onoff;
#if defined(LGMD_AVX512_KERNELS)
  if constexpr (kAvx512) {
    for (int y = 0; y < h; y += 4) {
      const ptrdiff_t r = layout.row(y);
      avx512::onoff_rows(in.on + r, in.on_prev + r, in.off + r, in.off_prev + r, stride, count, std::min(4, h - y),
                         in.now, in.before, w_on, w_off, w_onoff, in.s_plane + r, in.inh_plane + r);
    }
  }
#endif
  if constexpr (!kAvx512) {
    for (int y = 0; y < h; ++y) {
      const ptrdiff_t r = layout.row(y);
      onoff_row(in.on + r, in.on_prev + r, in.off + r, in.off_prev + r, stride, count, now, before, w_on, w_off,
                w_onoff, in.s_plane + r, in.inh_plane + r);
    }
  }
  // O6 up to the product: Ce from S's row sums (zero padding) and S * Ce, to whole vectors past each row's end as
  // above (the cells between rows get S = 0, so their products are 0, as fast_pass2 needs), with the largest
  // product of each 4-row block (over the cells past the rows too: still an upper bound). S, Ce and the products
  // are never negative, so their bits order like their values and the maxima are integer maxima, which vectorise.
  int ranges = 0;
  for (int y0 = 0; y0 < h; y0 += 4) {
    const int y1 = std::min(y0 + 4, h);
    std::int32_t max_product_bits = 0;
    for (int y = y0; y < y1; ++y) {
      const float* __restrict s = in.s_plane + layout.row(y);
      float* __restrict ce = in.ce_plane + layout.row(y);
      float* __restrict product = in.product + layout.row(y);
      std::int32_t product_bits = 0;
      LGMD_MODEL_IVDEP
      for (ptrdiff_t x = 0; x < count; ++x) {
        const float above = (s[x - stride - 1] + s[x - stride]) + s[x - stride + 1];
        const float at = (s[x - 1] + s[x]) + s[x + 1];
        const float below = (s[x + stride - 1] + s[x + stride]) + s[x + stride + 1];
        const float value = grouping_coefficient_of(above, at, below);
        const float g = s[x] * value;
        ce[x] = value;
        product[x] = g;
        product_bits = std::max(product_bits, std::bit_cast<std::int32_t>(g));
      }
      max_product_bits = std::max(max_product_bits, product_bits);
    }
    in.ranges[ranges++] = ProductRange{y0, y1, max_product_bits};
  }
  // The maps s, i and ce (packed), and max |Ce| over the frame's own cells.
  std::int32_t max_ce_bits = 0;
  for (int y = 0; y < h; ++y) {
    const ptrdiff_t r = layout.row(y);
    const float* __restrict s_row = in.s_plane + r;
    const float* __restrict i_row = in.inh_plane + r;
    const float* __restrict ce_row = in.ce_plane + r;
    float* __restrict s = in.s + static_cast<ptrdiff_t>(y) * w;
    float* __restrict inh = in.inh + static_cast<ptrdiff_t>(y) * w;
    float* __restrict ce = in.ce + static_cast<ptrdiff_t>(y) * w;
    std::int32_t ce_bits = 0;
    LGMD_MODEL_IVDEP
    for (int x = 0; x < w; ++x) {
      s[x] = s_row[x];
      inh[x] = i_row[x];
      ce[x] = ce_row[x];
      ce_bits = std::max(ce_bits, std::bit_cast<std::int32_t>(ce_row[x]));
    }
    max_ce_bits = std::max(max_ce_bits, ce_bits);
  }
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

LGMD_MODEL_INLINE void latency_sums_body(float* g, float* g_prev, Size size, float alpha, double& k, double& left,
                                         double& right) {
  const int w = size.width;
  const int half = w / 2;
  const bool odd = (w % 2) != 0;
  const float rest = 1.0f - alpha;
  Lanes l;
  Lanes r;
  double mid = 0.0;
  for (int y = 0; y < size.height; ++y) {
    float* __restrict row = g + static_cast<ptrdiff_t>(y) * w;
    float* __restrict prev = g_prev + static_cast<ptrdiff_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      const float v = alpha * row[x] + rest * prev[x];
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

// H_d of one row (SeparableKernel) for the taps j in kMask, cells 0 to count - 1 of a padded row: the terms in
// the order of j from the first, as the reference adds them (it starts from +0, which adds nothing here: every
// term is a product of non-negative floats, so none is -0).
template <unsigned kMask>
LGMD_MODEL_INLINE void horizontal_row(const float* __restrict in, float* __restrict out, ptrdiff_t count,
                                      const float (&h)[4]) {
  constexpr int kFirst = std::countr_zero(kMask);
  const float h0 = h[0];
  const float h1 = h[1];
  const float h2 = h[2];
  const float h3 = h[3];
  LGMD_MODEL_IVDEP
  for (ptrdiff_t x = 0; x < count; ++x) {
    float sum = kFirst == 0   ? h0 * in[x]
                : kFirst == 1 ? h1 * (in[x - 1] + in[x + 1])
                : kFirst == 2 ? h2 * (in[x - 2] + in[x + 2])
                              : h3 * (in[x - 3] + in[x + 3]);
    if constexpr (kFirst < 1 && (kMask & 2U) != 0) sum += h1 * (in[x - 1] + in[x + 1]);
    if constexpr (kFirst < 2 && (kMask & 4U) != 0) sum += h2 * (in[x - 2] + in[x + 2]);
    if constexpr (kFirst < 3 && (kMask & 8U) != 0) sum += h3 * (in[x - 3] + in[x + 3]);
    out[x] = sum;
  }
}

LGMD_MODEL_INLINE void horizontal_row(unsigned mask, const float* in, float* out, ptrdiff_t count,
                                      const float (&h)[4]) {
  switch (mask) {
#define LGMD_MODEL_MASK(m) \
  case m: horizontal_row<m>(in, out, count, h); break;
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

// One kernel's vertical sum at cell x: rows[0] is H_0 of the output row, rows[2d - 1] and rows[2d] H_d of the rows
// d above and below. A row d without taps points at a zero row with v[d] = 0: its term is +0 and changes nothing,
// as the reference's skipping it does.
LGMD_MODEL_INLINE float vertical_at(const float* const (&rows)[7], const float (&v)[4], ptrdiff_t x) {
  float sum = v[0] * rows[0][x];
  sum += v[1] * (rows[1][x] + rows[2][x]);
  sum += v[2] * (rows[3][x] + rows[4][x]);
  sum += v[3] * (rows[5][x] + rows[6][x]);
  return sum;
}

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
  // Each kernel's distinct row masks, one slot of horizontal sums each: ring row r % 7 of a slot holds H of row r
  // over cells 0 to count - 1 (a run of the padded plane, so the cells past the row are the next row's, as the
  // planes' own runs are). After the slots, a zero row for the rows without taps.
  int slot_of[3][4];
  unsigned slot_mask[kDlgmdSlots] = {};
  int slot_kernel[kDlgmdSlots] = {};
  int slots = 0;
  for (int q = 0; q < 3; ++q) {
    const int first = slots;
    for (int d = 0; d <= kR; ++d) {
      const unsigned m = in.kernels[q].mask[d];
      slot_of[q][d] = -1;
      if (m == 0) continue;
      for (int s = first; s < slots; ++s) {
        if (slot_mask[s] == m) slot_of[q][d] = s;
      }
      if (slot_of[q][d] < 0) {
        slot_mask[slots] = m;
        slot_kernel[slots] = q;
        slot_of[q][d] = slots++;
      }
    }
  }
  const auto ring = [&](int slot, int r) {
    return in.rings + (static_cast<ptrdiff_t>(slot) * kDlgmdRingRows + (r + kDlgmdRingRows) % kDlgmdRingRows) * count;
  };
  const float* zero = in.rings + static_cast<ptrdiff_t>(kDlgmdSlots) * kDlgmdRingRows * count;
  // (A loop, not a lambda: a lambda does not inherit its function's target and would run baseline code.)
  for (int r = -kR; r < kR; ++r) {
    for (int s = 0; s < slots; ++s) {
      const int q = slot_kernel[s];
      horizontal_row(slot_mask[s], in.abs[q] + layout.row(r), ring(s, r), count, in.kernels[q].h);
    }
  }
  // D2-D4 row by row, to whole vectors past each row's end: E, the near and far sums, I = near + far and
  // S = max(0, E - I), each kernel's sum as the reference adds it.
  for (int y = 0; y < h; ++y) {
    for (int s = 0; s < slots; ++s) {
      const int q = slot_kernel[s];
      horizontal_row(slot_mask[s], in.abs[q] + layout.row(y + kR), ring(s, y + kR), count, in.kernels[q].h);
    }
    VerticalRows vr[3];
    for (int q = 0; q < 3; ++q) {
      for (int d = 0; d <= kR; ++d) {
        const int slot = slot_of[q][d];
        vr[q].v[d] = slot < 0 ? 0.0f : in.kernels[q].v[d];
        if (d == 0) {
          vr[q].rows[0] = slot < 0 ? zero : ring(slot, y);
        } else {
          vr[q].rows[2 * d - 1] = slot < 0 ? zero : ring(slot, y - d);
          vr[q].rows[2 * d] = slot < 0 ? zero : ring(slot, y + d);
        }
      }
    }
    float* __restrict s_row = in.s_plane + layout.row(y);
    float* __restrict i_row = in.i_plane + layout.row(y);
    LGMD_MODEL_IVDEP
    for (ptrdiff_t x = 0; x < count; ++x) s_row[x] = vertical_at(vr[0].rows, vr[0].v, x);
    LGMD_MODEL_IVDEP
    for (ptrdiff_t x = 0; x < count; ++x) i_row[x] = vertical_at(vr[1].rows, vr[1].v, x);
    LGMD_MODEL_IVDEP
    for (ptrdiff_t x = 0; x < count; ++x) {
      const float inh = i_row[x] + vertical_at(vr[2].rows, vr[2].v, x);
      i_row[x] = inh;
      s_row[x] = std::max(0.0f, s_row[x] - inh);
    }
    // The cells between this row and the next are Ce's zero padding (S there is not 0: E spreads into them).
    std::fill(s_row + w, s_row + w + kR, 0.0f);
  }
  // The last row's run past its end wrote the margin rows below: zero again.
  std::fill(in.s_plane + layout.row(h - 1) + w, in.s_plane + layout.row(h - 1) + count, 0.0f);
  // D5: Ce (the paper's row sums), G = S * Ce and G~, with the maps; K and its halves as latency_sums adds them.
  const int half = w / 2;
  const bool odd = (w % 2) != 0;
  const float threshold = in.threshold;
  const ptrdiff_t stride = layout.stride;
  Lanes l;
  Lanes r;
  double mid = 0.0;
  for (int y = 0; y < h; ++y) {
    const float* __restrict sp = in.s_plane + layout.row(y);
    const float* __restrict ip = in.i_plane + layout.row(y);
    float* __restrict s = in.s + static_cast<ptrdiff_t>(y) * w;
    float* __restrict inh = in.inh + static_cast<ptrdiff_t>(y) * w;
    float* __restrict ce = in.ce + static_cast<ptrdiff_t>(y) * w;
    float* __restrict g = in.g + static_cast<ptrdiff_t>(y) * w;
    LGMD_MODEL_IVDEP
    for (int x = 0; x < w; ++x) {
      const float above = (sp[x - stride - 1] + sp[x - stride]) + sp[x - stride + 1];
      const float at = (sp[x - 1] + sp[x]) + sp[x + 1];
      const float below = (sp[x + stride - 1] + sp[x + stride]) + sp[x + stride + 1];
      const float value = grouping_coefficient_of(above, at, below);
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
    horn_run(ex, ey, et, radial, 0, half, cx, dy, left);
    horn_run(ex, ey, et, radial, odd ? half + 1 : half, w, cx, dy, right);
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

// onoff_pass1's AVX-512 version runs the hand-written row kernel (model_avx512.hpp), which gives the same bits.
#if defined(LGMD_X86_DISPATCH)
namespace {
__attribute__((target("arch=x86-64-v4"))) OnOffSums onoff_pass1_for_cpu(const FastLayout& layout,
                                                                         const OnOffPass& in) {
  return onoff_pass1_body<true>(layout, in);
}
__attribute__((target("arch=x86-64-v3"))) OnOffSums onoff_pass1_for_cpu(const FastLayout& layout,
                                                                         const OnOffPass& in) {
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
LGMD_MODEL_VERSIONS(void, latency_sums,
                    (float* g, float* g_prev, Size size, float alpha, double& k, double& left, double& right),
                    { latency_sums_body(g, g_prev, size, alpha, k, left, right); })

LGMD_MODEL_VERSIONS(std::uint64_t, photoreceptor,
                    (const FrameView& frame, float* luma, const float* luma_prev, float* p, bool first),
                    { return photoreceptor_body(frame, luma, luma_prev, p, first); })

std::uint64_t photoreceptor(const FrameView& frame, float* luma, const float* luma_prev, float* p, bool first) {
  return photoreceptor_for_cpu(frame, luma, luma_prev, p, first);
}

LGMD_MODEL_VERSIONS(void, dlgmd_pass,
                    (const PaddedLayout& layout, const DlgmdPass& in, double& k, double& left, double& right),
                    { dlgmd_body(layout, in, k, left, right); })

void dlgmd_pass(const PaddedLayout& layout, const DlgmdPass& in, double& k, double& left, double& right) {
  dlgmd_pass_for_cpu(layout, in, k, left, right);
}

std::size_t dlgmd_ring_floats(const PaddedLayout& layout) {
  return static_cast<std::size_t>(kDlgmdSlots * kDlgmdRingRows + 1) * static_cast<std::size_t>(layout.row_cells());
}

LGMD_MODEL_VERSIONS(HornSums, horn_pass, (Size size, const HornPass& in), { return horn_body(size, in); })
LGMD_MODEL_VERSIONS(void, horn_residual, (const float* radial, const float* et, std::size_t cells, double c, float* g),
                    { horn_residual_body(radial, et, cells, c, g); })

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

void latency_sums(float* g, float* g_prev, Size size, float alpha, double& k, double& left, double& right) {
  latency_sums_for_cpu(g, g_prev, size, alpha, k, left, right);
}

}  // namespace lgmd::detail
