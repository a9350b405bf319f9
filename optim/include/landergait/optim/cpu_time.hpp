#pragma once
// CPU time of the calling thread: a run's own cost, whatever else the
// machine (or the process's other threads) is doing at the time.

namespace landergait::optim {

// Seconds of CPU (user + system) the calling thread has used so far.
double thread_cpu_seconds();

}  // namespace landergait::optim
