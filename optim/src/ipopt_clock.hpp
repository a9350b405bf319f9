#pragma once
// Cheap CPU clocks for Ipopt 3.11's timing statistics (ipopt_clock.cpp).

namespace landergait::optim::detail {

// Finds libipopt's code once (later calls are free). Until then, and if
// Ipopt is not a shared library of its own, getrusage is the system's for
// every caller. solve_ipopt calls it before each solve.
void arm_ipopt_clock();

// getrusage calls made from libipopt's code since the process started:
// answered from the per-thread cache, and passed on to the kernel.
struct IpoptClockCalls {
  long cached = 0;
  long kernel = 0;
};
IpoptClockCalls ipopt_clock_calls();

}  // namespace landergait::optim::detail
