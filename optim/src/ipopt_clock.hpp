#pragma once
// Cheap CPU clocks for Ipopt 3.11's timing statistics (ipopt_clock.cpp).

#include "landergait/optim/ipopt_solver.hpp"

namespace landergait::optim::detail {

// Finds libipopt's code once (later calls are free). Until then, and if
// Ipopt is not a shared library of its own, getrusage is the system's for
// every caller. solve_ipopt calls it before each solve.
void arm_ipopt_clock();

}  // namespace landergait::optim::detail
