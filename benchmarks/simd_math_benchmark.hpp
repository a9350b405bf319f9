#pragma once
// simd_math.hpp against SLEEF 3.5.1's 1-ulp vector functions, compiled once
// per kernel instruction set (simd_math_benchmark_baseline.cpp: SSE2, 2 lanes;
// simd_math_benchmark_avx2.cpp: AVX2 + FMA, 4 lanes) the way the sample
// kernel is. Each benchmark maps 1024 arguments in the ranges the kernel
// sees; items are function values. benchmarks/README.md has the figures.
//   build/benchmarks/bench_simd_math --benchmark_min_time=1
#include <benchmark/benchmark.h>
#include <sleef.h>

#include <cstddef>
#include <random>
#include <vector>

#include "landergait/simd/simd_math.hpp"

namespace landergait::simd_math_bench {

inline constexpr std::size_t kArguments = 1024;

/// kArguments values uniform in [lo, hi] (fixed seed).
inline std::vector<double> arguments(double lo, double hi, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> v(kArguments);
  for (double& x : v) x = u(rng);
  return v;
}

/// Arguments of each function: exp of the smoothing's -v^2 / v_b^2 and
/// friction terms, log / pow of the Stribeck term, tanh of the smoothed
/// signs, atan2 of the Hooke angles, sqrt of lengths and smoothed |x|.
struct Arguments {
  std::vector<double> exp = arguments(-30.0, 5.0, 1), log = arguments(1e-6, 1e3, 2), tanh = arguments(-8.0, 8.0, 3),
                      atan2_y = arguments(-1.0, 1.0, 4), atan2_x = arguments(-1.0, 1.0, 5),
                      pow_x = arguments(1e-6, 1e2, 6), pow_y = arguments(0.2, 3.0, 7), sqrt = arguments(1e-6, 1e3, 8);
};
inline const Arguments& args() {
  static const Arguments a;
  return a;
}

/// Times out = f(x) over the arguments, W lanes a step; V the vector type.
template <class V, class F> void run1(benchmark::State& state, const std::vector<double>& x, F f) {
  constexpr std::size_t W = sizeof(V) / sizeof(double);
  std::vector<double> out(x.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < x.size(); i += W) {
      V v;
      __builtin_memcpy(&v, x.data() + i, sizeof v);
      const V r = f(v);
      __builtin_memcpy(out.data() + i, &r, sizeof r);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * x.size()));
}
template <class V, class F>
void run2(benchmark::State& state, const std::vector<double>& x, const std::vector<double>& y, F f) {
  constexpr std::size_t W = sizeof(V) / sizeof(double);
  std::vector<double> out(x.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < x.size(); i += W) {
      V a, b;
      __builtin_memcpy(&a, x.data() + i, sizeof a);
      __builtin_memcpy(&b, y.data() + i, sizeof b);
      const V r = f(a, b);
      __builtin_memcpy(out.data() + i, &r, sizeof r);
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * x.size()));
}

}  // namespace landergait::simd_math_bench

/// Registers the twelve benchmarks of one instruction set ISA (name suffix):
/// V the GCC vector type, N its lanes, SSUF SLEEF's instruction-set suffix
/// (Sleef_expd2_u10sse2, Sleef_expd4_u10avx2, ...). The including file
/// defines LANDERGAIT_SIMD_MATH_GUARD(state), the CPU check.
#define LANDERGAIT_SIMD_MATH_BENCHMARKS(ISA, V, N, SSUF)                                                           \
  namespace {                                                                                                       \
  namespace smb = landergait::simd_math_bench;                                                                      \
  namespace lsimd = landergait::simd;                                                                               \
  void BM_exp_simd_math_##ISA(benchmark::State& s) { LANDERGAIT_SIMD_MATH_GUARD(s); smb::run1<V>(s, smb::args().exp, [](V x) { return lsimd::exp(x); }); } \
  void BM_exp_sleef_##ISA(benchmark::State& s) { LANDERGAIT_SIMD_MATH_GUARD(s); smb::run1<V>(s, smb::args().exp, [](V x) { return V(Sleef_expd##N##_u10##SSUF(x)); }); } \
  void BM_log_simd_math_##ISA(benchmark::State& s) { LANDERGAIT_SIMD_MATH_GUARD(s); smb::run1<V>(s, smb::args().log, [](V x) { return lsimd::log(x); }); } \
  void BM_log_sleef_##ISA(benchmark::State& s) { LANDERGAIT_SIMD_MATH_GUARD(s); smb::run1<V>(s, smb::args().log, [](V x) { return V(Sleef_logd##N##_u10##SSUF(x)); }); } \
  void BM_tanh_simd_math_##ISA(benchmark::State& s) { LANDERGAIT_SIMD_MATH_GUARD(s); smb::run1<V>(s, smb::args().tanh, [](V x) { return lsimd::tanh(x); }); } \
  void BM_tanh_sleef_##ISA(benchmark::State& s) { LANDERGAIT_SIMD_MATH_GUARD(s); smb::run1<V>(s, smb::args().tanh, [](V x) { return V(Sleef_tanhd##N##_u10##SSUF(x)); }); } \
  void BM_atan2_simd_math_##ISA(benchmark::State& s) { LANDERGAIT_SIMD_MATH_GUARD(s); \
    smb::run2<V>(s, smb::args().atan2_y, smb::args().atan2_x, [](V y, V x) { return lsimd::atan2(y, x); });        \
  }                                                                                                                 \
  void BM_atan2_sleef_##ISA(benchmark::State& s) { LANDERGAIT_SIMD_MATH_GUARD(s); \
    smb::run2<V>(s, smb::args().atan2_y, smb::args().atan2_x, [](V y, V x) { return V(Sleef_atan2d##N##_u10##SSUF(y, x)); }); \
  }                                                                                                                 \
  void BM_pow_simd_math_##ISA(benchmark::State& s) { LANDERGAIT_SIMD_MATH_GUARD(s); \
    smb::run2<V>(s, smb::args().pow_x, smb::args().pow_y, [](V x, V y) { return lsimd::pow(x, y); });              \
  }                                                                                                                 \
  void BM_pow_sleef_##ISA(benchmark::State& s) { LANDERGAIT_SIMD_MATH_GUARD(s); \
    smb::run2<V>(s, smb::args().pow_x, smb::args().pow_y, [](V x, V y) { return V(Sleef_powd##N##_u10##SSUF(x, y)); }); \
  }                                                                                                                 \
  void BM_sqrt_simd_math_##ISA(benchmark::State& s) { LANDERGAIT_SIMD_MATH_GUARD(s); smb::run1<V>(s, smb::args().sqrt, [](V x) { return lsimd::sqrt(x); }); } \
  void BM_sqrt_sleef_##ISA(benchmark::State& s) { LANDERGAIT_SIMD_MATH_GUARD(s); smb::run1<V>(s, smb::args().sqrt, [](V x) { return V(Sleef_sqrtd##N##_u05##SSUF(x)); }); } \
  }                                                                                                                 \
  BENCHMARK(BM_exp_simd_math_##ISA);                                                                                \
  BENCHMARK(BM_exp_sleef_##ISA);                                                                                    \
  BENCHMARK(BM_log_simd_math_##ISA);                                                                                \
  BENCHMARK(BM_log_sleef_##ISA);                                                                                    \
  BENCHMARK(BM_tanh_simd_math_##ISA);                                                                               \
  BENCHMARK(BM_tanh_sleef_##ISA);                                                                                   \
  BENCHMARK(BM_atan2_simd_math_##ISA);                                                                              \
  BENCHMARK(BM_atan2_sleef_##ISA);                                                                                  \
  BENCHMARK(BM_pow_simd_math_##ISA);                                                                                \
  BENCHMARK(BM_pow_sleef_##ISA);                                                                                    \
  BENCHMARK(BM_sqrt_simd_math_##ISA);                                                                               \
  BENCHMARK(BM_sqrt_sleef_##ISA)
