#include "worker_processes.hpp"

#include "ipopt_worker.hpp"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

namespace landergait::optim::detail {

namespace {

static_assert(std::atomic<bool>::is_always_lock_free, "the shared stop flag must be lock-free to work across processes");

struct Worker {
  int run_index;
  pid_t pid;
  int fd;
  std::string output;
};

void write_all(int fd, const std::string& data) {
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t w = ::write(fd, data.data() + done, data.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return;  // parent gone: nothing useful left to do
    done += static_cast<std::size_t>(w);
  }
}

[[noreturn]] void child_main(const RunTask& task, int run_index, const std::atomic<bool>* stop, int fd) {
  std::signal(SIGPIPE, SIG_IGN);
  mark_single_threaded_worker();
  RunRecord r;
  try {
    r = task(run_index, stop);
  } catch (const std::exception& e) {
    r.run_index = run_index;
    r.status = Status::Failed;
    r.message = std::string("worker process: ") + e.what();
  } catch (...) {
    r.run_index = run_index;
    r.status = Status::Failed;
    r.message = "worker process: unknown exception";
  }
  try {
    write_all(fd, to_json(r).dump());
  } catch (...) {
  }
  ::close(fd);
  // _exit: no atexit handlers or static destructors of the parent's copy
  // (test frameworks, loggers) may run twice.
  ::_exit(0);
}

RunRecord failed_record(int run_index, const std::string& message) {
  RunRecord r;
  r.run_index = run_index;
  r.status = Status::Failed;
  r.message = message;
  return r;
}

RunRecord collect(Worker& w) {
  int wstatus = 0;
  while (::waitpid(w.pid, &wstatus, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(wstatus))
    return failed_record(w.run_index, "worker process for run " + std::to_string(w.run_index) +
                                          " was killed by signal " + std::to_string(WTERMSIG(wstatus)));
  try {
    RunRecord r = nlohmann::json::parse(w.output).get<RunRecord>();
    return r;
  } catch (const std::exception& e) {
    return failed_record(w.run_index, "worker process for run " + std::to_string(w.run_index) +
                                          " returned no usable result (exit status " +
                                          std::to_string(WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1) +
                                          "): " + e.what());
  }
}

}  // namespace

std::vector<RunRecord> run_in_worker_processes(int count, int jobs, const RunTask& task,
                                               const std::atomic<bool>* user_stop,
                                               const std::function<void(int, const RunRecord&)>& on_finished) {
  std::vector<RunRecord> results(static_cast<std::size_t>(count));
  if (count <= 0) return results;

  void* mem = ::mmap(nullptr, sizeof(std::atomic<bool>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (mem == MAP_FAILED) throw std::runtime_error(std::string("mmap for the shared stop flag failed: ") + std::strerror(errno));
  auto* shared_stop = new (mem) std::atomic<bool>(false);

  std::vector<Worker> active;
  int next = 0;
  while (next < count || !active.empty()) {
    if (user_stop && user_stop->load()) shared_stop->store(true);
    while (next < count && static_cast<int>(active.size()) < jobs) {
      const int k = next++;
      int fds[2];
      if (::pipe(fds) != 0) {
        results[static_cast<std::size_t>(k)] = failed_record(k, std::string("pipe failed: ") + std::strerror(errno));
        continue;
      }
      std::fflush(nullptr);  // or buffered output would be written twice
      const pid_t parent = ::getpid();
      const pid_t pid = ::fork();
      if (pid == 0) {
        // A worker dies with its parent, however the parent ends (SIGKILL,
        // a second Ctrl-C): the kernel sends SIGKILL when the forking
        // thread exits, which this function outlives until it has reaped
        // the worker. The getppid check closes the race with a parent that
        // died before prctl.
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(0);
        ::close(fds[0]);
        for (const Worker& w : active) ::close(w.fd);
        child_main(task, k, user_stop ? shared_stop : nullptr, fds[1]);  // same options as in-process
      }
      ::close(fds[1]);
      if (pid < 0) {
        ::close(fds[0]);
        results[static_cast<std::size_t>(k)] = failed_record(k, std::string("fork failed: ") + std::strerror(errno));
        continue;
      }
      active.push_back({k, pid, fds[0], {}});
    }
    if (active.empty()) continue;

    std::vector<pollfd> pfds;
    for (const Worker& w : active) pfds.push_back({w.fd, POLLIN, 0});
    const int ready = ::poll(pfds.data(), pfds.size(), 50);  // wake up to mirror the stop flag
    if (ready < 0 && errno != EINTR) throw std::runtime_error(std::string("poll failed: ") + std::strerror(errno));
    if (ready <= 0) continue;

    for (std::size_t i = pfds.size(); i-- > 0;) {
      if ((pfds[i].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      Worker& w = active[i];
      char buf[65536];
      const ssize_t n = ::read(w.fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        w.output.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      ::close(w.fd);  // EOF (or error): the child is done
      results[static_cast<std::size_t>(w.run_index)] = collect(w);
      if (on_finished) on_finished(w.run_index, results[static_cast<std::size_t>(w.run_index)]);
      active.erase(active.begin() + static_cast<std::ptrdiff_t>(i));
    }
  }

  shared_stop->~atomic();
  ::munmap(mem, sizeof(std::atomic<bool>));
  return results;
}

}  // namespace landergait::optim::detail
