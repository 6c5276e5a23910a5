// The fast float path's two passes over a frame (fast_pass.cpp). They give the same numbers as the reference
// layers, operation for operation (see fast_pass.cpp), but stream rows through small ring buffers instead of
// writing seven whole-frame maps, and their loops are written for the vectoriser.
#pragma once

#include <cstddef>
#include <cstdint>

#include "lgmd/core/frame_view.hpp"
#include "lgmd/core/params.hpp"

namespace lgmd::detail {

/// Inputs of pass 1 for one frame f. Luma planes are packed width * height bytes.
struct FastFrame {
  FrameView frame;            ///< L_f as given by the caller
  const std::uint8_t* prev;   ///< L_{f-1}
  const std::uint8_t* prev2;  ///< L_{f-2}
  std::uint8_t* copy;         ///< receives L_f, packed (must not alias prev or prev2)
  float* product;             ///< receives S_f * Ce_f per cell, width * height floats
  float* row_max;             ///< receives the largest S_f * Ce_f of each row, height floats
  float* scratch;             ///< fast_scratch_floats(size) floats of ring buffers
  float w_i;                  ///< W_I
  SRule rule;
};

/// What pass 1 learns about the whole frame.
struct FastSums {
  float max_abs_ce = 0.0f;       ///< max |Ce_f|, for omega_f
  std::uint64_t abs_p_prev = 0;  ///< sum |P_{f-1}| (exact: P is integral)
};

/// Floats of ring-buffer scratch pass 1 needs for frames of `size`.
std::size_t fast_scratch_floats(Size size);

/// Pass 1: P_{f-1}, P_f (= E_f), I_f, S_f, Ce_f row by row; stores S_f * Ce_f and copies L_f.
FastSums fast_pass1(const FastFrame& in);

/// Pass 2: K_f = sum |G~_f| with G = (S * Ce) * inv_omega, summed in cell order like the reference.
double fast_pass2(const float* product, const float* row_max, Size size, float inv_omega, float t_de);

/// sum of G = product * inv_omega over G >= t_de > 0, added in whatever order vectorises (fast_k.cpp). Equal to
/// the in-order sum only while that is exact; fast_pass2 checks the condition.
double fast_k_reassociated(const float* product, const float* row_max, Size size, float inv_omega, float t_de);

/// Copies a frame's luminance into a packed plane.
void copy_luma(const FrameView& frame, std::uint8_t* out);

}  // namespace lgmd::detail
