// This machine's limits, to set the detector's speed against: memory bandwidth (a STREAM-like copy and a
// read-only sum over buffers of growing size, one core) and the peak single-precision add/mul rate of one core
// with independent AVX-512, AVX2 and SSE chains (no FMA: the core builds with -ffp-contract=off).
#include <immintrin.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <vector>

namespace {

double now() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// Best of `reps` timings of f().
template <typename F>
double best_seconds(int reps, F&& f) {
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    const double t0 = now();
    f();
    best = std::min(best, now() - t0);
  }
  return best;
}

float g_sink = 0.0f;
// Opaque to the optimiser, so x * 1 and x + 0 are not folded away.
volatile float g_one = 1.0f;
volatile float g_zero = 0.0f;

__attribute__((target("avx512f"))) double peak_avx512(long n) {
  __m512 a[12];
  for (int i = 0; i < 12; ++i) a[i] = _mm512_set1_ps(1.0f + static_cast<float>(i));
  const __m512 one = _mm512_set1_ps(g_one);
  const __m512 zero = _mm512_set1_ps(g_zero);
  double t = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    const double t0 = now();
    for (long k = 0; k < n; ++k) {
      for (int i = 0; i < 6; ++i) a[i] = _mm512_mul_ps(a[i], one);
      for (int i = 6; i < 12; ++i) a[i] = _mm512_add_ps(a[i], zero);
    }
    t = std::min(t, now() - t0);
  }
  float out[16];
  for (auto& v : a) {
    _mm512_storeu_ps(out, v);
    g_sink += out[0];
  }
  return static_cast<double>(n) * 12 * 16 / t;
}

__attribute__((target("avx2"))) double peak_avx2(long n) {
  __m256 a[12];
  for (int i = 0; i < 12; ++i) a[i] = _mm256_set1_ps(1.0f + static_cast<float>(i));
  const __m256 one = _mm256_set1_ps(g_one);
  const __m256 zero = _mm256_set1_ps(g_zero);
  double t = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    const double t0 = now();
    for (long k = 0; k < n; ++k) {
      for (int i = 0; i < 6; ++i) a[i] = _mm256_mul_ps(a[i], one);
      for (int i = 6; i < 12; ++i) a[i] = _mm256_add_ps(a[i], zero);
    }
    t = std::min(t, now() - t0);
  }
  float out[8];
  for (auto& v : a) {
    _mm256_storeu_ps(out, v);
    g_sink += out[0];
  }
  return static_cast<double>(n) * 12 * 8 / t;
}

double peak_sse(long n) {
  __m128 a[12];
  for (int i = 0; i < 12; ++i) a[i] = _mm_set1_ps(1.0f + static_cast<float>(i));
  const __m128 one = _mm_set1_ps(g_one);
  const __m128 zero = _mm_set1_ps(g_zero);
  double t = 1e30;
  for (int rep = 0; rep < 3; ++rep) {
    const double t0 = now();
    for (long k = 0; k < n; ++k) {
      for (int i = 0; i < 6; ++i) a[i] = _mm_mul_ps(a[i], one);
      for (int i = 6; i < 12; ++i) a[i] = _mm_add_ps(a[i], zero);
    }
    t = std::min(t, now() - t0);
  }
  for (auto& v : a) g_sink += _mm_cvtss_f32(v);
  return static_cast<double>(n) * 12 * 4 / t;
}

}  // namespace

int main() {
  std::printf("# one core; best of several runs (CPU time)\n");
  std::printf("peak SP add/mul (no FMA): AVX-512 %.1f GFLOP/s",
              __builtin_cpu_supports("avx512f") ? peak_avx512(50000000) / 1e9 : 0.0);
  std::printf(", AVX2 %.1f GFLOP/s", __builtin_cpu_supports("avx2") ? peak_avx2(50000000) / 1e9 : 0.0);
  std::printf(", SSE %.1f GFLOP/s\n", peak_sse(50000000) / 1e9);
  std::printf("%12s %14s %14s\n", "buffer", "copy GB/s", "read GB/s");
  for (const std::size_t kib : {16UL, 256UL, 1024UL, 4096UL, 16384UL, 262144UL}) {
    const std::size_t n = kib * 1024 / sizeof(float);
    std::vector<float> a(n, 1.0f);
    std::vector<float> b(n, 2.0f);
    const int reps = static_cast<int>(std::max<std::size_t>(5, (1UL << 31) / (kib * 1024)));
    // copy counts bytes read + bytes written, as STREAM does.
    const double copy = best_seconds(reps, [&] {
      std::memcpy(b.data(), a.data(), n * sizeof(float));
      g_sink += b[n / 2];
    });
    const double read = best_seconds(reps, [&] {
      float s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, s5 = 0, s6 = 0, s7 = 0;
      for (std::size_t i = 0; i + 8 <= n; i += 8) {
        s0 += a[i];
        s1 += a[i + 1];
        s2 += a[i + 2];
        s3 += a[i + 3];
        s4 += a[i + 4];
        s5 += a[i + 5];
        s6 += a[i + 6];
        s7 += a[i + 7];
      }
      g_sink += s0 + s1 + s2 + s3 + s4 + s5 + s6 + s7;
    });
    const double bytes = static_cast<double>(n * sizeof(float));
    std::printf("%9zu KiB %14.1f %14.1f\n", kib, 2 * bytes / copy / 1e9, bytes / read / 1e9);
  }
  return g_sink == 12345.0f ? 1 : 0;
}
