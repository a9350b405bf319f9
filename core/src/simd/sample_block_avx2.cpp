// The block kernel for AVX2 + FMA (4 lanes). CMake compiles this file with
// -mavx2 -mfma when the compiler targets x86-64; sample_kernel() runs it only
// on a CPU that has both.
#include "simd/sample_block_impl.hpp"

namespace landergait::detail {

#if defined(__AVX2__) && defined(__FMA__)
static_assert(kDefaultBatchLanes == 4, "AVX2 holds 4 doubles per register");
void sample_block_avx2(const SampleBlockRequest& rq, const SampleBlockInput& in, SampleBlockOutput& out) {
  run_block<4>(rq, in, out);
}
bool sample_block_avx2_built() { return true; }
#else
void sample_block_avx2(const SampleBlockRequest& rq, const SampleBlockInput& in, SampleBlockOutput& out) {
  sample_block_baseline(rq, in, out);
}
bool sample_block_avx2_built() { return false; }
#endif

}  // namespace landergait::detail
