// Ipopt 3.11 times every task of every iteration (IpTimedTask: its
// CpuTime() and SysTime() call getrusage(RUSAGE_SELF) at each start and
// end), whether or not print_timing_statistics is on; 3.14 added the option
// `timing_statistics no`, 3.11 has none. On the default study that is about
// 57 000 system calls per run, and on this VM a system call is slow: 15 % of
// a run's CPU (docs/optimisation.md §9).
//
// So this file defines getrusage for the whole program (it is linked before
// libc, so libipopt's calls resolve here), and tells the callers apart by
// their return address: a call from libipopt's code gets the last value the
// kernel gave this thread, refreshed whenever CLOCK_MONOTONIC_COARSE (vDSO,
// no system call) has ticked since (a few ms at most: a stale but true and
// monotone reading). Every other caller, and every `who` but RUSAGE_SELF,
// goes to the kernel as before (syscall(SYS_getrusage), bypassing nothing
// but libc's wrapper). Our own CPU times use clock_gettime (cpu_time.hpp)
// and are unaffected either way.

#include "ipopt_clock.hpp"

#include <link.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <mutex>

#include <coin/IpUtils.hpp>

namespace landergait::optim::detail {

namespace {

// libipopt's executable segment, [begin, end); empty until armed, and left
// empty when Ipopt's code is part of the main program (a static libipopt:
// there the range would hold our own code too).
std::atomic<std::uintptr_t> g_text_begin{0}, g_text_end{0};
std::atomic<long> g_cached{0}, g_kernel{0};

struct Segment {
  std::uintptr_t address, begin = 0, end = 0;
};

int find_segment(dl_phdr_info* info, std::size_t, void* data) {
  Segment& s = *static_cast<Segment*>(data);
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_LOAD || (ph.p_flags & PF_X) == 0) continue;
    const std::uintptr_t begin = info->dlpi_addr + ph.p_vaddr, end = begin + ph.p_memsz;
    if (s.address < begin || s.address >= end) continue;
    const bool main_program = info->dlpi_name == nullptr || info->dlpi_name[0] == '\0';
    if (!main_program) {
      s.begin = begin;
      s.end = end;
    }
    return 1;
  }
  return 0;
}

bool from_ipopt(const void* return_address) {
  const auto a = reinterpret_cast<std::uintptr_t>(return_address);
  return a >= g_text_begin.load(std::memory_order_acquire) && a < g_text_end.load(std::memory_order_relaxed);
}

long coarse_ns() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC_COARSE, &t);
  return t.tv_sec * 1000000000L + t.tv_nsec;
}

int kernel_getrusage(int who, rusage* usage) { return static_cast<int>(syscall(SYS_getrusage, who, usage)); }

}  // namespace

void arm_ipopt_clock() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Ipopt's CpuTime() is the caller, so its address names the library.
    Segment s{reinterpret_cast<std::uintptr_t>(&Ipopt::CpuTime)};
    dl_iterate_phdr(find_segment, &s);
    g_text_end.store(s.end, std::memory_order_relaxed);
    g_text_begin.store(s.begin, std::memory_order_release);
  });
}

}  // namespace landergait::optim::detail

namespace landergait::optim {
IpoptClockCalls ipopt_clock_calls() { return {detail::g_cached.load(), detail::g_kernel.load()}; }
}  // namespace landergait::optim

extern "C" int getrusage(__rusage_who_t who, struct rusage* usage) noexcept {
  using namespace landergait::optim::detail;
  if (who != RUSAGE_SELF || usage == nullptr || !from_ipopt(__builtin_return_address(0)))
    return kernel_getrusage(who, usage);
  thread_local long stamp = -1;
  thread_local rusage last;
  const long now = coarse_ns();
  if (now != stamp) {
    if (kernel_getrusage(RUSAGE_SELF, &last) != 0) {
      stamp = -1;
      return -1;  // errno set by the kernel
    }
    stamp = now;
    g_kernel.fetch_add(1, std::memory_order_relaxed);
  } else {
    g_cached.fetch_add(1, std::memory_order_relaxed);
  }
  *usage = last;
  return 0;
}
