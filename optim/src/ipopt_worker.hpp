#pragma once
// Hook for worker processes into the Ipopt backend.

namespace landergait::optim::detail {

// Called first thing in a forked, single-threaded worker: in-process Ipopt
// solves there skip the process-wide lock (see ipopt_solver.cpp).
void mark_single_threaded_worker();

}  // namespace landergait::optim::detail
