#include <string>

#include "landergait/energy/energy_evaluator.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/simd/sample_block.hpp"

namespace landergait::detail {

namespace {
bool cpu_has_avx2_fma() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}
}  // namespace

const std::vector<SampleKernelInfo>& sample_kernels() {
  static const std::vector<SampleKernelInfo> kernels = [] {
    std::vector<SampleKernelInfo> k;
    k.push_back({"baseline", 2, &sample_block_baseline, true});
    if (sample_block_avx2_built()) k.push_back({"avx2", 4, &sample_block_avx2, cpu_has_avx2_fma()});
    return k;
  }();
  return kernels;
}

const SampleKernelInfo& sample_kernel(const std::string& name) {
  const std::vector<SampleKernelInfo>& all = sample_kernels();
  if (name == "auto") {
    for (auto it = all.rbegin(); it != all.rend(); ++it)
      if (it->supported) return *it;
  }
  std::string known;
  for (const SampleKernelInfo& k : all) {
    if (k.name == name) {
      if (!k.supported) throw InputError("instruction set '" + name + "': this CPU does not support it");
      return k;
    }
    known += (known.empty() ? "" : ", ") + k.name;
  }
  throw InputError("unknown instruction set '" + name + "' (auto, " + known + ")");
}

}  // namespace landergait::detail

namespace landergait {

std::string sample_kernel_in_use() { return detail::sample_kernel("auto").name; }

std::vector<std::string> sample_kernels_built() {
  std::vector<std::string> names;
  for (const detail::SampleKernelInfo& k : detail::sample_kernels()) names.push_back(k.name);
  return names;
}

}  // namespace landergait
