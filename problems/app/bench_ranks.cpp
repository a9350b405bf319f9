#include "bench_ranks.hpp"

#include <algorithm>
#include <cstdlib>

#include "landergait/common/input_error.hpp"

#ifdef LANDERGAIT_WITH_MPI
#include <dlfcn.h>
#define OMPI_SKIP_MPICXX 1  // the C API only (the C++ bindings would link libmpi)
#include <mpi.h>
#endif

namespace landergait::app {

namespace {
/// The job size mpirun announces (OpenMPI, MPICH/Slurm PMI); 1 when not under mpirun.
int launcher_size() {
  for (const char* key : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* v = std::getenv(key)) return std::max(1, std::atoi(v));
  return 1;
}
}  // namespace

#ifdef LANDERGAIT_WITH_MPI

namespace {

// Debian's Ipopt brings the sequential MUMPS, whose libraries define fake
// MPI_* functions (MPI_Comm_rank always 0). Linked normally, one of the two
// MPIs wins every call: ours would reach the fake one, or MUMPS the real
// one. So OpenMPI is loaded privately (RTLD_LOCAL) and called through
// pointers; MUMPS keeps its own. Only Open MPI's ABI is assumed (its
// predefined handles are the ompi_mpi_* objects).
struct OpenMpi {
  void* lib = nullptr;
  int (*init_thread)(int*, char***, int, int*) = nullptr;
  int (*comm_rank)(MPI_Comm, int*) = nullptr;
  int (*comm_size)(MPI_Comm, int*) = nullptr;
  int (*gather)(const void*, int, MPI_Datatype, void*, int, MPI_Datatype, int, MPI_Comm) = nullptr;
  int (*gatherv)(const void*, int, MPI_Datatype, void*, const int*, const int*, MPI_Datatype, int, MPI_Comm) = nullptr;
  int (*barrier)(MPI_Comm) = nullptr;
  int (*abort)(MPI_Comm, int) = nullptr;
  int (*finalize)() = nullptr;
  MPI_Comm world = nullptr;
  MPI_Datatype int_type = nullptr, char_type = nullptr;

  template <class F>
  void bind(F& f, const char* name) {
    f = reinterpret_cast<F>(::dlsym(lib, name));
    if (!f) throw InputError(std::string("MPI: ") + LANDERGAIT_MPI_LIBRARY + " has no " + name + ": not Open MPI?");
  }
  OpenMpi() {
    lib = ::dlopen(LANDERGAIT_MPI_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (!lib) throw InputError(std::string("MPI: cannot load ") + LANDERGAIT_MPI_LIBRARY + ": " + ::dlerror());
    bind(init_thread, "MPI_Init_thread");
    bind(comm_rank, "MPI_Comm_rank");
    bind(comm_size, "MPI_Comm_size");
    bind(gather, "MPI_Gather");
    bind(gatherv, "MPI_Gatherv");
    bind(barrier, "MPI_Barrier");
    bind(abort, "MPI_Abort");
    bind(finalize, "MPI_Finalize");
    bind(world, "ompi_mpi_comm_world");
    bind(int_type, "ompi_mpi_int");
    bind(char_type, "ompi_mpi_char");
  }
};

OpenMpi& mpi() {
  static OpenMpi* m = new OpenMpi;  // kept: MPI_Finalize runs in ~BenchRanks
  return *m;
}

}  // namespace

BenchRanks::BenchRanks() {
  if (launcher_size() <= 1) return;
  // Runs go to forked worker processes that never touch MPI and end with
  // _exit; OpenMPI's warning about fork() does not apply to them.
  ::setenv("OMPI_MCA_mpi_warn_on_fork", "0", 0);
  int provided = 0;
  mpi().init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  mpi_ = true;
  mpi().comm_rank(mpi().world, &rank_);
  mpi().comm_size(mpi().world, &size_);
}

BenchRanks::~BenchRanks() {
  if (mpi_) mpi().finalize();
}

std::vector<std::string> BenchRanks::gather(const std::string& payload) const {
  if (!mpi_) return {payload};
  const int length = static_cast<int>(payload.size());
  std::vector<int> lengths(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
  mpi().gather(&length, 1, mpi().int_type, lengths.data(), 1, mpi().int_type, 0, mpi().world);
  long total = 0;
  for (int r = 0; r < size_; ++r) {
    offsets[static_cast<std::size_t>(r)] = static_cast<int>(total);
    total += lengths[static_cast<std::size_t>(r)];
  }
  std::string all(rank_ == 0 ? static_cast<std::size_t>(total) : 0, '\0');
  mpi().gatherv(payload.data(), length, mpi().char_type, all.data(), lengths.data(), offsets.data(), mpi().char_type, 0, mpi().world);
  std::vector<std::string> out;
  if (rank_ == 0)
    for (int r = 0; r < size_; ++r) out.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                                                             static_cast<std::size_t>(lengths[static_cast<std::size_t>(r)])));
  return out;
}

void BenchRanks::barrier() const {
  if (mpi_) mpi().barrier(mpi().world);
}

void BenchRanks::abort(int code) const {
  if (mpi_) mpi().abort(mpi().world, code);
  std::exit(code);
}

std::string bench_mpi_description() { return std::string("built with Open MPI (") + LANDERGAIT_MPI_LIBRARY + ")"; }

#else

BenchRanks::BenchRanks() {
  const int size = launcher_size();
  if (size > 1)
    throw InputError("started by mpirun with " + std::to_string(size) +
                     " ranks, but this lander-gait was built without MPI: each rank would run the whole campaign "
                     "(install libopenmpi-dev and rebuild, or run one process with --jobs)");
}

BenchRanks::~BenchRanks() = default;

std::vector<std::string> BenchRanks::gather(const std::string& payload) const { return {payload}; }

void BenchRanks::barrier() const {}

void BenchRanks::abort(int code) const { std::exit(code); }

std::string bench_mpi_description() { return "built without MPI"; }

#endif

}  // namespace landergait::app
