#pragma once
// A sweep's worker process (issue 6, "Harness overhead per run under 20 ms"): one forked
// child that runs the sweep's runs one after another, each with its own log file, instead of
// one fresh process per run. A fresh process touches all its memory for the first time, and
// on this kind of virtual machine every first touch of a page is a fault of ~10 us: a
// two-room run forked afresh spent ~60 ms in faults on its final picture alone and its
// episode ran 30% slower than in a warm process (README, Performance). A worker keeps its
// heap, its picture GL context (harness/render) and its thread pools from run to run.
//
// Crash isolation stays per run: a run that crashes, hangs past the wall-time limit or is
// killed for memory ends its worker, that run alone is reported (ChildOutcome, as a
// per-run child would give), and the sweep starts a new worker for the next run. A run
// that returns non-zero also ends its worker (it may have left the process in a bad
// state), and a worker retires after `max_runs` runs, bounding what a slow leak can do.
// Runs do not depend on what ran before them in the same worker: tests/harness/
// sweep_cli_test.cpp checks --jobs 1 (one worker, every run) against --jobs 2.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "harness/child_process.hpp"

namespace tabv::harness {

class RunWorker {
 public:
  /// What the worker calls for each run, with the run's command line (argv[0] included);
  /// its return value is the run's exit code.
  using Body = std::function<int(const std::vector<std::string>&)>;

  /// Forks the worker. `limits` apply per run (wall time) and to the worker (address space).
  RunWorker(Body body, const ChildLimits& limits, int max_runs = 50);
  /// Kills the worker (an idle worker has nothing to lose) and reaps it.
  ~RunWorker();
  RunWorker(const RunWorker&) = delete;
  RunWorker& operator=(const RunWorker&) = delete;

  /// Whether it can take a run: alive, not busy, under max_runs.
  [[nodiscard]] bool available() const { return !dead_ && !busy_ && runs_ < max_runs_; }
  /// Whether a run is in progress.
  [[nodiscard]] bool busy() const { return busy_; }

  /// Hands the worker a run; its stdout and stderr go to `log_file` (created or truncated).
  /// Throws std::logic_error unless available().
  void start(const std::vector<std::string>& argv, const std::filesystem::path& log_file);

  /// Non-blocking: the current run's outcome once it has ended (enforcing its time limit).
  std::optional<ChildOutcome> poll();

  [[nodiscard]] pid_t pid() const { return child_->pid(); }
  /// Readable once the current run has answered or the worker has died: for poll(2), so a
  /// sweep waits for its runs without sleeping in steps.
  [[nodiscard]] int wait_fd() const { return response_fd_; }

 private:
  std::unique_ptr<ChildProcess> child_;
  int request_fd_ = -1;   // parent -> worker: the runs
  int response_fd_ = -1;  // worker -> parent: their exit codes (non-blocking here)
  int max_runs_;
  int runs_ = 0;
  bool busy_ = false;
  bool dead_ = false;
  std::chrono::steady_clock::time_point run_start_;
};

}  // namespace tabv::harness
