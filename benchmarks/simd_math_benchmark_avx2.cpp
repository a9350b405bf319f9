// simd_math.hpp against SLEEF, AVX2 + FMA (4 lanes): the AVX2 kernel's
// instruction set; built with -mavx2 -mfma, so its benchmarks skip
// themselves on a CPU without them (simd_math_benchmark.hpp).
#include "simd_math_benchmark.hpp"

#ifndef __AVX2__
#error "simd_math_benchmark_avx2.cpp must be built with -mavx2 -mfma"
#endif

// The CPU check runs before any AVX2 instruction of the benchmark body.
#define LANDERGAIT_SIMD_MATH_GUARD(s)                                      \
  if (!(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))) { \
    s.SkipWithError("this CPU has no AVX2 + FMA");                       \
    return;                                                              \
  }
typedef double v4d __attribute__((vector_size(32)));
LANDERGAIT_SIMD_MATH_BENCHMARKS(avx2, v4d, 4, avx2);
