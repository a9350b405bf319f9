// SLEEF's AVX2 functions over arrays, for simd_math_test.cpp's SleefMath
// measurement. Built with -mavx2 -mfma (sleef.h declares them only then);
// the test calls these only when the CPU has AVX2 and FMA.
#include <immintrin.h>
#include <sleef.h>

#include <cstddef>

#ifndef __AVX2__
#error "sleef_avx2.cpp must be built with -mavx2 -mfma"
#endif

namespace landergait::sleef_avx2 {

// n a multiple of 4; y unused by the one-argument functions. (Macros, not
// templates on a function pointer: sleef.h declares const return types.)
#define LANDERGAIT_SLEEF_AVX2_1(name, fn)                                               \
  void name(const double* x, const double*, double* r, std::size_t n) {                \
    for (std::size_t i = 0; i < n; i += 4) _mm256_storeu_pd(r + i, fn(_mm256_loadu_pd(x + i))); \
  }
#define LANDERGAIT_SLEEF_AVX2_2(name, fn)                                                                     \
  void name(const double* x, const double* y, double* r, std::size_t n) {                                   \
    for (std::size_t i = 0; i < n; i += 4) _mm256_storeu_pd(r + i, fn(_mm256_loadu_pd(x + i), _mm256_loadu_pd(y + i))); \
  }
LANDERGAIT_SLEEF_AVX2_1(exp, Sleef_expd4_u10avx2)
LANDERGAIT_SLEEF_AVX2_1(log, Sleef_logd4_u10avx2)
LANDERGAIT_SLEEF_AVX2_1(tanh, Sleef_tanhd4_u10avx2)
LANDERGAIT_SLEEF_AVX2_1(sqrt, Sleef_sqrtd4_u05avx2)
LANDERGAIT_SLEEF_AVX2_2(atan2, Sleef_atan2d4_u10avx2)
LANDERGAIT_SLEEF_AVX2_2(pow, Sleef_powd4_u10avx2)

}  // namespace landergait::sleef_avx2
