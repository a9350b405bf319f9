#pragma once
// The processes of one `lander-gait bench` campaign: one, or the ranks of an
// MPI job (mpirun -np K lander-gait bench ...) when built with OpenMPI.
#include <memory>
#include <string>
#include <vector>

namespace landergait::app {

class BenchRanks {
 public:
  /// Joins the MPI job when the process was started by mpirun with more than
  /// one rank; throws InputError when it was, but MPI is not built in (each
  /// process would run the whole campaign).
  BenchRanks();
  ~BenchRanks();
  BenchRanks(const BenchRanks&) = delete;
  BenchRanks& operator=(const BenchRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Every rank's payload on rank 0 (in rank order); elsewhere empty. Collective.
  std::vector<std::string> gather(const std::string& payload) const;
  /// Waits for every rank. Collective.
  void barrier() const;
  /// Ends the whole job (a rank that failed must not leave the others waiting).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
  bool mpi_ = false;
};

/// "built with OpenMPI 4.1" or "built without MPI".
std::string bench_mpi_description();

}  // namespace landergait::app
