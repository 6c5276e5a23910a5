// The ray caster across rays: AVX-512 (8 lanes) or AVX2 (4 lanes), chosen at run time, the same kernel
// (camera_simd_kernel.inc) compiled for each. Without GCC on x86-64 only the scalar path exists.
#include <cstddef>
#include <cstdint>

#include "camera_trace.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define LGMD_SIM_SIMD 1
#include <immintrin.h>
#endif

namespace lgmd::sim::detail {

#if defined(LGMD_SIM_SIMD)

#pragma GCC push_options
#pragma GCC target("arch=x86-64-v4")
namespace v4 {
#define LGMD_LANES 8
// The maskz form: _mm512_sqrt_pd starts from _mm512_undefined_pd, which GCC 12 takes for uninitialised.
#define LGMD_SQRT(x) static_cast<vd>(_mm512_maskz_sqrt_pd(0xFF, static_cast<__m512d>(x)))
#define LGMD_SQRTF(x) static_cast<vf>(_mm256_sqrt_ps(static_cast<__m256>(x)))
#define LGMD_GATHERF(base, at) static_cast<vf>(_mm256_i32gather_ps((base), __builtin_bit_cast(__m256i, at), 4))
// The masked forms: the plain ones start from an undefined vector, which GCC 12 takes for uninitialised.
#define LGMD_GATHERD(base, at) \
  static_cast<vd>(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xFF, __builtin_bit_cast(__m256i, at), (base), 8))
#define LGMD_ANY(m) (_mm512_test_epi64_mask(__builtin_bit_cast(__m512i, m), __builtin_bit_cast(__m512i, m)) != 0)
#include "camera_simd_kernel.inc"
#undef LGMD_SQRT
#undef LGMD_SQRTF
#undef LGMD_GATHERF
#undef LGMD_GATHERD
#undef LGMD_ANY
#undef LGMD_LANES
}  // namespace v4
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("arch=x86-64-v3")
namespace v3 {
#define LGMD_LANES 4
#define LGMD_SQRT(x) static_cast<vd>(_mm256_sqrt_pd(static_cast<__m256d>(x)))
#define LGMD_SQRTF(x) static_cast<vf>(_mm_sqrt_ps(static_cast<__m128>(x)))
#define LGMD_GATHERF(base, at) static_cast<vf>(_mm_i32gather_ps((base), __builtin_bit_cast(__m128i, at), 4))
#define LGMD_GATHERD(base, at)                                                                           \
  static_cast<vd>(_mm256_mask_i32gather_pd(_mm256_setzero_pd(), (base), __builtin_bit_cast(__m128i, at), \
                                           _mm256_castsi256_pd(_mm256_set1_epi64x(-1)), 8))
#define LGMD_ANY(m) (_mm256_movemask_pd(__builtin_bit_cast(__m256d, m)) != 0)
#include "camera_simd_kernel.inc"
#undef LGMD_SQRT
#undef LGMD_SQRTF
#undef LGMD_GATHERF
#undef LGMD_GATHERD
#undef LGMD_ANY
#undef LGMD_LANES
}  // namespace v3
#pragma GCC pop_options

bool simd_available(int path) {
  __builtin_cpu_init();
  if (path == 2) return __builtin_cpu_supports("x86-64-v4") != 0;
  if (path == 1) return __builtin_cpu_supports("x86-64-v3") != 0;
  return simd_available(2) || simd_available(1);
}

bool trace_rays_simd(const TraceFrame& f, const double* rx, const double* ry, const double* rz, std::size_t n,
                     double* out, int path) {
  // Resolved once: the CPU does not change.
  static const bool has_v4 = simd_available(2);
  static const bool has_v3 = simd_available(1);
  if ((path == 0 || path == 2) && has_v4) {
    v4::trace(f, rx, ry, rz, n, out);
    return true;
  }
  if ((path == 0 || path == 1) && has_v3) {
    v3::trace(f, rx, ry, rz, n, out);
    return true;
  }
  return false;
}

std::size_t finish_simd(const FinishArgs& a, int path) {
  static const bool has_v4 = simd_available(2);
  static const bool has_v3 = simd_available(1);
  if ((path == 0 || path == 2) && has_v4) return v4::finish(a);
  if ((path == 0 || path == 1) && has_v3) return v3::finish(a);
  return 0;
}

bool smear_simd(const SmearArgs& a, int path) {
  static const bool has_v4 = simd_available(2);
  static const bool has_v3 = simd_available(1);
  if ((path == 0 || path == 2) && has_v4) {
    v4::smear(a);
    return true;
  }
  if ((path == 0 || path == 1) && has_v3) {
    v3::smear(a);
    return true;
  }
  return false;
}

#else

bool smear_simd(const SmearArgs& /*a*/, int /*path*/) {
  return false;
}

std::size_t finish_simd(const FinishArgs& /*a*/, int /*path*/) {
  return 0;
}

bool simd_available(int /*path*/) {
  return false;
}

bool trace_rays_simd(const TraceFrame& /*f*/, const double* /*rx*/, const double* /*ry*/, const double* /*rz*/,
                     std::size_t /*n*/, double* /*out*/, int /*path*/) {
  return false;
}

#endif

}  // namespace lgmd::sim::detail
