// The fast paths' row loops of the opt-in models (docs/models/). They run on the padded planes of the paper's fast
// path (fast_pass.hpp's FastLayout: rows `width + 2` apart, zero cells between rows and zero rows above and below),
// so that no loop needs a bounds check, and, on x86-64 Linux, are built for AVX-512, AVX2 and baseline x86-64 and
// picked when the program loads, as the paper's pass 1 is (model_passes.cpp). Every cell is computed with the
// reference loops' float operations in the same order, so the maps are the reference's bits; only the sums in
// sum_halves are added in another (fixed) order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "../fast_pass.hpp"
#include "lgmd/core/frame_view.hpp"
#include "lgmd/core/models/model_detector.hpp"

namespace lgmd::detail {

/// The models' photoreceptors (ModelBase::read_frame): L_f into `luma` and P_f = L_f - L_{f-1} into p (0 when
/// `first`), all packed; returns sum |P_f| (exact: integers, added per row in 32 bits).
std::uint64_t photoreceptor(const FrameView& frame, float* luma, const float* luma_prev, float* p, bool first);

/// Inputs of the ON/OFF model's first pass (docs/models/onoff.md O2-O6) for one frame.
struct OnOffPass {
  const float* p;         ///< P_f, packed
  float* on;              ///< receives ON_f (padded plane; ON_{f-1} is on_prev)
  const float* on_prev;   ///< ON_{f-1}, padded
  float* off;             ///< receives OFF_f, padded
  const float* off_prev;  ///< OFF_{f-1}, padded
  const float* now;       ///< O3's 9 weights on X_f, kernel order (dy outer, dx inner, -1 to 1)
  const float* before;    ///< O3's 9 weights on X_{f-1}, same order
  float dc;               ///< onoff_dc
  float w_on;             ///< O4's biases (adaptive: after A1)
  float w_off;
  float w_onoff;         ///< O5
  float* s_plane;        ///< receives S_f, padded (Ce reads it)
  float* inh_plane;      ///< receives I^ON + I^OFF, padded
  float* ce_plane;       ///< receives Ce_f, padded
  float* inh;            ///< receives the map i = I^ON + I^OFF, packed
  float* s;              ///< receives the map s, packed
  float* ce;             ///< receives the map ce, packed
  float* product;        ///< receives S_f * Ce_f, padded (fast_pass2 reads it)
  ProductRange* ranges;  ///< receives one range per 4 rows (FastLayout::ranges() entries at most)
};

/// What the first pass learns about the whole frame.
struct OnOffSums {
  float max_abs_ce = 0.0f;  ///< max |Ce_f|, for omega_f
  int ranges = 0;           ///< entries written to OnOffPass::ranges
};

/// O2-O6 up to S_f * Ce_f: ON and OFF, I, S, Ce and the product, as OnOffDetector's reference loops compute them.
OnOffSums onoff_pass1(const FastLayout& layout, const OnOffPass& in);

/// The map g = G~: G = product * inv_omega where G >= t_de, else 0 (packed), as the reference thresholds it.
void threshold_products(const FastLayout& layout, const float* product, float inv_omega, float t_de, float* g);

/// The adaptive model's G~ and latency (docs/models/adaptive.md A2) in one pass: g = product * inv_omega where
/// that is >= t_de, else 0 (packed, as threshold_products makes it), then g = alpha * g + (1 - alpha) * g_prev and
/// g_prev = g; and K = sum |g| with its halves (the middle column of an odd width half to each), added in a fixed
/// order that vectorises: 16 partial sums per half, cell x0 + 16 i + j of every row into sum j, then those in a
/// fixed tree. The reference's in-order sums differ by rounding only (docs/models/adaptive.md).
void threshold_latency_sums(const FastLayout& layout, const float* product, float inv_omega, float t_de, float* g,
                            float* g_prev, float alpha, double& k, double& left, double& right);

}  // namespace lgmd::detail

namespace lgmd::detail {

/// A padded plane layout with `radius` zero cells between rows (rows width + radius apart), `radius` zero rows above
/// and below and `radius` lead cells, as FastLayout's for radius 2: a row loop may read radius cells and rows
/// beyond the frame without bounds checks.
struct PaddedLayout {
  static constexpr std::ptrdiff_t kSlack = 64;  ///< cells after the last margin row, for runs past the row's end
  int width = 0;
  int height = 0;
  int radius = 0;
  std::ptrdiff_t stride = 0;

  PaddedLayout(Size size, int r) : width(size.width), height(size.height), radius(r), stride(size.width + r) {}
  /// Offset of cell (0, y) (y from -radius to height + radius - 1).
  [[nodiscard]] std::ptrdiff_t row(int y) const { return radius + static_cast<std::ptrdiff_t>(y + radius) * stride; }
  [[nodiscard]] std::size_t plane_cells() const {
    return static_cast<std::size_t>(row(height + radius)) + static_cast<std::size_t>(kSlack);
  }
  /// Cells of each row the loops walk: the width rounded up to whole 16-cell vectors.
  [[nodiscard]] std::ptrdiff_t row_cells() const { return (width + 15) / 16 * 16; }
};

inline constexpr int kDlgmdRadius = 3;
/// Buffers of horizontal sums, one per distinct row mask of a kernel (SeparableKernel): the excitation's rows are
/// all one mask, the near and far rings' at most four each.
inline constexpr int kDlgmdSlots = 9;

/// Inputs of the D-LGMD's fast pass (docs/models/dlgmd.md D1-D5) for one frame.
struct DlgmdPass {
  const float* p;                  ///< P_f, packed
  float* abs[3];                   ///< |P_f| / 255 (written), |P_{f-1}| / 255, |P_{f-2}| / 255: padded planes
  const SeparableKernel* kernels;  ///< the excitation (on abs[0]), near (abs[1]) and far (abs[2]) kernels
  float* rings;                    ///< dlgmd_ring_floats(layout) floats: the kernels' horizontal sums per band
  float* i_plane;                  ///< I_f, padded (scratch)
  float* s_plane;                  ///< S_f, padded (Ce reads it)
  float* inh;                      ///< receives the maps i, s, ce and g (packed)
  float* s;
  float* ce;
  float* g;
  float threshold;  ///< T_G,f
};

/// Rows per band of the fast pass, and the floats of one slot's buffer of horizontal sums (a band's rows and the
/// 3 above and below, as a run of `layout`).
int dlgmd_band_rows(const PaddedLayout& layout);
std::ptrdiff_t dlgmd_slot_floats(const PaddedLayout& layout);
/// Floats of DlgmdPass::rings for frames of `layout`: kDlgmdSlots slot buffers.
std::size_t dlgmd_ring_floats(const PaddedLayout& layout);

/// D1-D5: |P_f|, E, I, S, Ce and G~ as DlgmdDetector's reference loops compute them, and K = sum G~ with its halves
/// added as threshold_latency_sums adds them (the caller checks that this order gives the reference's bits).
void dlgmd_pass(const PaddedLayout& layout, const DlgmdPass& in, double& k, double& left, double& right);

}  // namespace lgmd::detail

namespace lgmd::detail {

/// Inputs of the time-to-contact model's fast pass (docs/models/horn.md H2-H3), all packed.
struct HornPass {
  const float* luma;       ///< L_f
  const float* luma_prev;  ///< L_{f-1}
  const float* et;         ///< E_t (the map p)
  float* mean;             ///< scratch: (L_f + L_{f-1}) / 2
  float* ex;               ///< receives the maps i (E_x), s (E_y) and ce (G)
  float* ey;
  float* radial;
};

/// The sums of G E_t and G^2 over each half ([0] left, [1] right; the middle column of an odd width half to each).
struct HornSums {
  double ge[2] = {0.0, 0.0};
  double gg[2] = {0.0, 0.0};
};

/// H2-H3 as HornDetector's reference loops compute each cell; the sums added in a fixed order that vectorises
/// (16 partial sums per half, as threshold_latency_sums adds), not the reference's.
HornSums horn_pass(Size size, const HornPass& in);

/// H4's residual map: g = float(c * G + E_t), as the reference computes it.
void horn_residual(const float* radial, const float* et, std::size_t cells, double c, float* g);

/// lplc2's L1 (docs/models/lplc2.md): `in` blurred into `out` through `tmp`, with the weights weight[0..r] of the
/// taps 0..r (r >= 1), the border replicated; each cell is w0 c + w1 (l1 + r1) + ... + wr (lr + rr), in that order.
void lplc2_blur(const float* in, float* tmp, float* out, Size size, const float* weight, int r);

/// lplc2's L3: R_x and R_y from H_f (`change`) and H_{f-1} (`change_prev`), inputs `base` cells apart (0 where the
/// partner cell is outside the frame).
void lplc2_correlators(const float* change, const float* change_prev, float* rx, float* ry, Size size, int base);

/// A double kept in float storage (lplc2's tables), read and written with memcpy so that no float is accessed as a
/// double.
inline double load_double(const float* at) {
  double v;
  std::memcpy(&v, at, sizeof v);
  return v;
}
inline void store_double(float* at, double v) {
  std::memcpy(at, &v, sizeof v);
}

/// lplc2's L4 summed-area table of `map`: T(y, x) = sum over rows < y and columns < x, (height + 1) x (width + 1)
/// doubles stored bytewise from `table`, each T(y + 1, x + 1) = T(y, x + 1) + (row y's running sum to column x).
void lplc2_table(const float* map, float* table, Size size);

}  // namespace lgmd::detail
