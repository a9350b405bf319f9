// The block kernel for the compiler's default target (x86-64: SSE2, 2 lanes).
#include "simd/sample_block_impl.hpp"

namespace landergait::detail {

void sample_block_baseline(const SampleBlockRequest& rq, const SampleBlockInput& in, SampleBlockOutput& out) {
  run_block<kDefaultBatchLanes>(rq, in, out);
}

}  // namespace landergait::detail
