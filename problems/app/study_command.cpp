// lander-gait study FILE [--output DIR] [--jobs N] [--no-plots] [--resume]
// [--check] [--quiet]: run a study file (docs/studies.md) with a progress
// line, write the results folder; --check validates it and runs nothing.
// Ctrl-C or SIGTERM stops cleanly (exit code 130 or 143); a second one exits at once.
#include <sys/ioctl.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "landergait/energy/friction_label.hpp"
#include "exit_codes.hpp"
#include "landergait/common/input_error.hpp"
#include "landergait/problems/study.hpp"

namespace landergait::app {

namespace {

namespace lp = landergait::problems;

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
pid_t g_main_pid = 0;

extern "C" void on_stop_signal(int signal) {
  // Forked Ipopt workers inherit this handler: they ignore the signal and
  // stop through the shared flag their parent mirrors (and die with the
  // parent if it exits at once: PR_SET_PDEATHSIG in optim's workers).
  if (::getpid() != g_main_pid) return;
  int none = 0;
  g_signal.compare_exchange_strong(none, signal);
  if (g_stop.exchange(true)) {
    static const char msg[] = "\nlander-gait: second interrupt: exiting now (runs.csv/runs.json hold the finished runs)\n";
    const ssize_t ignored = ::write(STDERR_FILENO, msg, sizeof msg - 1);
    (void)ignored;
    ::_exit(signal == SIGTERM ? kExitTerminated : kExitInterrupted);
  }
}

/// Installs the SIGINT and SIGTERM handler for its lifetime: both stop the
/// study cleanly, a second one exits at once.
class InterruptGuard {
 public:
  InterruptGuard() {
    g_stop = false;
    g_signal = 0;
    g_main_pid = ::getpid();
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    ::sigaction(SIGINT, &sa, &previous_int_);
    ::sigaction(SIGTERM, &sa, &previous_term_);
  }
  ~InterruptGuard() {
    ::sigaction(SIGINT, &previous_int_, nullptr);
    ::sigaction(SIGTERM, &previous_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

/// One line updated in place on a terminal (redrawn twice a second so the
/// clock moves); on a pipe or file, one plain line per event.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool tty) : tty_(tty) {
    if (tty_) ticker_ = std::thread([this] { tick_loop(); });
  }
  ~ProgressPrinter() { finish(); }
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

  void update(const lp::StudyProgress& p) {
    std::lock_guard<std::mutex> lock(mutex_);
    last_ = p;
    at_ = std::chrono::steady_clock::now();
    have_ = true;
    if (tty_) {
      if (p.event == lp::StudyProgress::Event::RunFinished && !p.last_run.empty()) {
        clear_line();
        print("  " + p.last_run + "\n");
      }
      draw(p);
    } else if (p.event == lp::StudyProgress::Event::BatchStarted) {
      print("start " + p.solver + (p.points > 1 ? " at point " + std::to_string(p.point + 1) + " (" + p.point_label + ")" : "") + "\n");
    } else if (p.event != lp::StudyProgress::Event::Started) {
      print(lp::format_progress(p) + (p.last_run.empty() || p.event != lp::StudyProgress::Event::RunFinished ? "" : " | " + p.last_run) + "\n");
    }
  }

  void finish() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (done_) return;
      done_ = true;
    }
    wake_.notify_all();
    if (ticker_.joinable()) ticker_.join();
    if (tty_ && drawn_) print("\n");
  }

 private:
  static void print(const std::string& s) {
    std::fputs(s.c_str(), stdout);
    std::fflush(stdout);
  }
  void clear_line() {
    if (drawn_) print("\r\033[K");
  }
  void draw(const lp::StudyProgress& p) {
    std::string line = lp::format_progress(p);
    winsize w{};
    if (::ioctl(STDOUT_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col > 10 && line.size() >= w.ws_col) line.resize(w.ws_col - 1);
    print("\r" + line + "\033[K");
    drawn_ = true;
  }
  void tick_loop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!done_) {
      wake_.wait_for(lock, std::chrono::milliseconds(500));
      if (done_ || !have_ || last_.event == lp::StudyProgress::Event::Finished) continue;
      lp::StudyProgress p = last_;
      const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - at_).count();
      p.elapsed_s += since;
      if (p.remaining_s >= 0.0) p.remaining_s = std::max(0.0, p.remaining_s - since);
      draw(p);
    }
  }

  bool tty_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread ticker_;
  lp::StudyProgress last_;
  std::chrono::steady_clock::time_point at_;
  bool have_ = false, done_ = false, drawn_ = false;
};

struct StudyOptions {
  std::string file;
  std::string output;
  int jobs = 0;
  bool jobs_given = false;
  bool no_plots = false;
  bool force = false;
  bool resume = false;
  bool check = false;
  bool quiet = false;
};

void run_study_command(const StudyOptions& o) {
  if (o.jobs_given && o.jobs < 1) throw InputError("--jobs: must be at least 1, got " + std::to_string(o.jobs));
  const lp::Study study = lp::load_study(o.file);
  lp::validate_study(study);  // every error before anything is written
  if (o.check) {
    // With --resume, also whether the folder's recorded inputs are these (as the resume would check).
    const std::string folder = o.output.empty() ? "results/" + study.name : o.output;
    const std::string changed = o.resume ? lp::check_resume(study, folder, o.force) : std::string();
    if (!o.quiet)
      std::cout << lp::describe_study(study)
                << (!o.resume ? "" : changed.empty() ? " " + folder + " can be resumed: its recorded inputs are these." : " --force resumes " + folder + " although: " + changed)
                << "\n";
    return;
  }
  const std::vector<lp::SweepPoint> points = lp::expand_sweeps(study);
  int starts = 0;
  for (const lp::StudySolver& s : study.solvers) starts += s.starts;
  lp::StudyRunOptions ro;
  ro.output_dir = o.output.empty() ? "results/" + study.name : o.output;
  ro.jobs = o.jobs;
  ro.stop = &g_stop;
  if (o.no_plots) ro.plots = 0;
  ro.force = o.force;
  ro.resume = o.resume;
  ro.command_line = command_line();
  // --quiet: nothing on stdout (errors and warnings still go to stderr).
  std::ostream null_stream(nullptr);
  std::ostream& out = o.quiet ? null_stream : std::cout;
  out << "study " << study.name << " (" << study.source << "): " << points.size() << " sweep point"
            << (points.size() == 1 ? "" : "s") << " x " << starts << " runs = " << points.size() * static_cast<std::size_t>(starts)
            << " runs, jobs " << (o.jobs > 0 ? o.jobs : study.jobs) << ", results in " << ro.output_dir << "/ (Ctrl-C stops cleanly"
            << (o.resume ? "; resuming: finished runs there are kept" : "; --resume continues") << ")\n";
  out.flush();

  const InterruptGuard guard;
  lp::StudyResult result;
  if (o.quiet) {
    result = lp::run_study(study, ro);
  } else {
    ProgressPrinter printer(::isatty(STDOUT_FILENO) != 0);
    ro.progress = [&printer](const lp::StudyProgress& p) { printer.update(p); };
    result = lp::run_study(study, ro);
    printer.finish();
  }
  for (const std::string& w : result.warnings) std::cerr << "warning: " << w << "\n";

  out << "\nfriction included: " << friction_label(study.lander) << "\n";
  const std::string unit = study.problem->objective_unit();
  for (const lp::StudyBatch& b : result.batches) {
    const lp::ReferenceRun* reference = nullptr;
    for (const auto& s : result.references)
      if (s.point == b.point) reference = &s;
    std::ostringstream line;
    if (points.size() > 1) line << "point " << b.point + 1 << " (" << points[static_cast<std::size_t>(b.point)].label << ") ";
    line << study.solvers[static_cast<std::size_t>(b.solver)].label << ": ";
    const optim::RunRecord* r = b.best >= 0 ? &result.runs[static_cast<std::size_t>(b.best)].record : nullptr;
    if (r && r->feasible) {
      // Exact (unsmoothed) energies, after the smoothing continuation.
      line << std::setprecision(6) << b.best_exact << " " << unit << " exact (" << optim::to_string(r->status) << ", run " << r->run_index << ")";
      if (reference && reference->exact_energy > 0.0)
        line << ", " << study.problem->reference_name() << " " << reference->exact_energy << " " << unit << ", saving " << std::fixed << std::setprecision(2)
             << 100.0 * (reference->exact_energy - b.best_exact) / reference->exact_energy << " %";
    } else {
      line << "no feasible result";
    }
    out << "  " << line.str() << "\n";
  }
  if (result.resumed > 0)
    out << "resumed: " << result.resumed << " finished runs kept, " << result.runs.size() - static_cast<std::size_t>(result.resumed) << " run now\n";
  out << "wrote " << ro.output_dir << "/summary.md, summary.json, provenance.json, runs.csv, runs.json, " << result.files.size() - 5
      << " more files (" << std::fixed << std::setprecision(1) << result.wall_time_s << " s)\n";
  if (result.interrupted) {
    out << "interrupted: " << result.runs.size() << " of " << result.runs_total
        << " runs finished; they and the summary (marked interrupted) are written; --resume continues\n";
    out.flush();
    throw Interrupted{g_signal == SIGTERM ? kExitTerminated : kExitInterrupted};
  }
}

}  // namespace

void add_study_command(CLI::App& app) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* c = app.add_subcommand("study", "Run a study file: solvers x starts x sweep points, results folder with summary and plots");
  c->add_option("file", o->file, "Study file (YAML, docs/studies.md)")->required();
  c->add_option("-o,--output", o->output, "Results folder (default: results/<study name>)");
  c->add_option("-j,--jobs", o->jobs, "Parallel runs (overrides the file's 'jobs'; results do not depend on it)");
  c->add_flag("--no-plots", o->no_plots, "Do not run gnuplot");
  c->add_flag("--force", o->force,
              "Write into a folder holding another study's results or other files (lander-gait's earlier files there are cleared)");
  c->add_flag("--resume", o->resume,
              "Continue an interrupted study in its folder: finished runs are kept, only the others run (refused if an input changed, unless --force)");
  c->add_flag("--check", o->check,
              "Validate the study (files, keys, sweeps, the problem at every point, solver options; with --resume, the folder's inputs); run and write nothing");
  c->add_flag("-q,--quiet", o->quiet, "Print nothing on stdout (errors and warnings still go to stderr)");
  c->callback([o, c] {
    o->jobs_given = c->count("--jobs") > 0;
    run_study_command(*o);
  });
}

}  // namespace landergait::app
