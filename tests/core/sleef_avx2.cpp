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

namespace {
template <__m256d (*F)(__m256d)> void map1(const double* x, double* r, std::size_t n) {
  for (std::size_t i = 0; i < n; i += 4) _mm256_storeu_pd(r + i, F(_mm256_loadu_pd(x + i)));
}
template <__m256d (*F)(__m256d, __m256d)> void map2(const double* x, const double* y, double* r, std::size_t n) {
  for (std::size_t i = 0; i < n; i += 4) _mm256_storeu_pd(r + i, F(_mm256_loadu_pd(x + i), _mm256_loadu_pd(y + i)));
}
}  // namespace

// n a multiple of 4; y unused by the one-argument functions.
void exp(const double* x, const double*, double* r, std::size_t n) { map1<Sleef_expd4_u10avx2>(x, r, n); }
void log(const double* x, const double*, double* r, std::size_t n) { map1<Sleef_logd4_u10avx2>(x, r, n); }
void tanh(const double* x, const double*, double* r, std::size_t n) { map1<Sleef_tanhd4_u10avx2>(x, r, n); }
void sqrt(const double* x, const double*, double* r, std::size_t n) { map1<Sleef_sqrtd4_u05avx2>(x, r, n); }
void atan2(const double* y, const double* x, double* r, std::size_t n) { map2<Sleef_atan2d4_u10avx2>(y, x, r, n); }
void pow(const double* x, const double* y, double* r, std::size_t n) { map2<Sleef_powd4_u10avx2>(x, y, r, n); }

}  // namespace landergait::sleef_avx2
