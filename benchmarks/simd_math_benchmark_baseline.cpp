// simd_math.hpp against SLEEF, plain x86-64 (SSE2, 2 lanes): the baseline
// kernel's instruction set (simd_math_benchmark.hpp).
#include "simd_math_benchmark.hpp"

#define LANDERGAIT_SIMD_MATH_GUARD(s) (void)0
typedef double v2d __attribute__((vector_size(16)));
LANDERGAIT_SIMD_MATH_BENCHMARKS(baseline, v2d, 2, sse2);

BENCHMARK_MAIN();
