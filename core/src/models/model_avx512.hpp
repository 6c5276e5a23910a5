// The opt-in models' hottest row loop written by hand for AVX-512 (x86-64-v4), as avx512_kernels.hpp is for the
// paper's: the same float operations per cell, in the same order, as the portable loop it stands for
// (model_passes.cpp), so the same bits; what it saves is GCC's code around them (see model_avx512.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "../avx512_kernels.hpp"

#if defined(LGMD_AVX512_KERNELS)
namespace lgmd::detail::avx512 {

/// The ON/OFF model's O3-O5 (onoff_row in model_passes.cpp) for `rows` consecutive rows (1 to 4), `count` cells
/// (a multiple of 16) from each row's first. on, on_prev, off and off_prev point at the first row's first cell of
/// padded planes, rows `stride` apart; s_plane and inh_plane receive S and I^ON + I^OFF there. now and before are
/// the 3 x 3 weights in kernel order.
void onoff_rows(const float* on, const float* on_prev, const float* off, const float* off_prev, std::ptrdiff_t stride,
                std::ptrdiff_t count, int rows, const float* now, const float* before, float w_on, float w_off,
                float w_onoff, float* s_plane, float* inh_plane);

/// The models' photoreceptors for one row of `width` cells (photoreceptor_body in model_passes.cpp): L = the
/// bytes at `in` (pixel stride 1) into `luma`, P = L - L_prev into p unless `first` (then 0); returns sum |P| (an
/// exact integer). Reads and writes nothing past the row.
std::uint32_t photoreceptor_row(const std::uint8_t* in, float* luma, const float* luma_prev, float* p,
                                std::ptrdiff_t width, bool first);

/// Horn's H3 over cells [x0, x1) of one row (horn_run in model_passes.cpp): G = (x - cx) E_x + dy E_y in double
/// into radial (as float), and G E_t, G^2 added to the 16 lanes of ge and gg in the portable loop's lane order.
void horn_row(const float* ex, const float* ey, const float* et, float* radial, int x0, int x1, double cx, double dy,
              double* ge, double* gg);

}  // namespace lgmd::detail::avx512
#endif
