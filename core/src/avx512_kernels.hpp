// The fast path's hottest loops, written by hand for AVX-512 (x86-64-v4: F, BW, DQ, VL). Each gives the same bits
// as the portable loop it stands for (fast_pass.cpp, fast_k.cpp), operation for operation; what it saves is what
// GCC's vectoriser spends around that arithmetic (see avx512_kernels.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "lgmd/core/params.hpp"

// LGMD_X86_DISPATCH: the fast path carries versions for x86-64-v4, x86-64-v3 and baseline x86-64 and picks one
// when the program loads (GCC function multiversioning, x86-64 Linux). LGMD_AVX512_KERNELS: these kernels exist,
// either for that x86-64-v4 version or because the whole build targets AVX-512.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#if defined(__linux__) && !defined(LGMD_NO_DISPATCH)
#define LGMD_X86_DISPATCH 1
#define LGMD_AVX512_KERNELS 1
#elif defined(__AVX512F__) && defined(__AVX512BW__) && defined(__AVX512DQ__) && defined(__AVX512VL__)
#define LGMD_AVX512_KERNELS 1
#endif
#endif

#if defined(LGMD_AVX512_KERNELS)
namespace lgmd::detail::avx512 {

/// summation_rows<rule, 4>: I_f and S_f of four consecutive rows, `count` cells (a multiple of 16) from each
/// row's first; p, e and s point at the first row's first cell in P_{f-1}, E_f and S, rows `stride` cells apart.
void summation_rows4(const std::int16_t* p, const std::int16_t* e, float* s, std::ptrdiff_t count,
                     std::ptrdiff_t stride, float w_i, SRule rule);

/// products_rows<4, masked>: Ce_f and S_f * Ce_f of four rows, `count` cells (a multiple of 16) from each row's
/// first, with max |Ce_f| over the cells x < width and an upper bound of the largest product (see
/// products_rows). column_mask[x] is all ones for x < width, else 0.
void products_rows4(const float* s, float* product, const std::uint32_t* column_mask, std::ptrdiff_t count,
                    std::ptrdiff_t width, std::ptrdiff_t stride, std::uint32_t& max_abs_ce, std::int32_t& max_product);

/// Sum of G = p[i] * inv_omega over the `cells` cells where G >= t_de > 0, in an order of its own: the caller
/// uses it only where every order gives the same bits (fast_pass2).
double kept_sum(const float* p, std::ptrdiff_t cells, float inv_omega, float t_de);

/// kept_sum in fixed point: the cells' G = p[i] * inv_omega (rounded, as in kept_sum) that are >= t_de, as
/// integers. The caller scales inv_omega and t_de by 2^s so that every kept G is an integer below 2^29 (G >= T_de
/// makes G a multiple of ulp(T_de) = 2^-s); groups of 64 cells add into 32-bit lanes, which go to 64-bit sums
/// every `flush_every` groups (so at most 2^31 - 1 / (4 * largest G)). Returns the exact sum.
std::int64_t kept_sum_fixed(const float* p, std::ptrdiff_t cells, float inv_omega, float t_de, int flush_every);

/// E = now - before of `rows` rows of `width` cells (rows now_pitch, before_pitch and stride apart), stored as
/// 16-bit integers with the two padding cells after each row 0; copies the `now` rows to `copy` (rows stride apart)
/// unless it is null. Reads and writes nothing past the rows. Returns sum |E|.
std::uint64_t difference_rows(const std::uint8_t* now, std::ptrdiff_t now_pitch, const std::uint8_t* before,
                              std::ptrdiff_t before_pitch, std::uint8_t* copy, std::int16_t* e, std::ptrdiff_t stride,
                              int rows, std::ptrdiff_t width);

}  // namespace lgmd::detail::avx512
#endif
