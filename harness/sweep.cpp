#include "harness/sweep.hpp"

#include <poll.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <deque>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "algorithms/planner/planner_registry.hpp"
#include "harness/atomic_file.hpp"
#include "harness/child_process.hpp"
#include "harness/csv.hpp"
#include "harness/manifest.hpp"
#include "harness/run_folder.hpp"
#include "harness/run_worker.hpp"
#include "scenarios/input_error.hpp"
#include "scenarios/scene_loader.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;

SummaryRow failed_row(const RunParams& p, const std::string& status, const std::string& error,
                      double wall_s) {
  SummaryRow r;
  r.run_id = p.run_id();
  r.scene = p.scene;
  r.scene_seed = p.scene_seed;
  r.planner = p.planner;
  r.seed = p.seed;
  r.sensor = p.sensor;
  r.iterations = p.iterations;
  r.energy_budget = p.energy;
  r.time_budget = p.time;
  r.exit_reason = "error";
  r.wall_s = wall_s;
  r.status = status;
  r.error = error;
  return r;
}

// Moves a finished temp folder into place: the marker is written before the rename, so the
// final name only ever holds a complete run.
void publish(const fs::path& temp, const fs::path& final_dir, const std::string& status) {
  write_file_atomically(temp / kRunMarker, status + "\n");
  std::error_code ec;
  fs::remove_all(final_dir, ec);  // an earlier failed attempt
  fs::rename(temp, final_dir);
}

struct Running {
  RunParams params;
  fs::path temp;
  std::unique_ptr<ChildProcess> child;  // exec mode: a process per run
  RunWorker* worker = nullptr;          // fork mode: the worker running it

  std::optional<ChildOutcome> poll() { return worker ? worker->poll() : child->poll(); }
};

/// Waits up to 2 ms for a run to end: on the workers' answers when every run has one
/// (fork mode), otherwise a plain sleep (an exec'd child can only be polled).
void wait_for_runs(const std::vector<Running>& running) {
  std::vector<pollfd> fds;
  for (const auto& r : running) {
    if (!r.worker) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      return;
    }
    fds.push_back({r.worker->wait_fd(), POLLIN, 0});
  }
  ::poll(fds.data(), fds.size(), /*timeout_ms=*/2);
}

/// An available worker, or a new one in place of a dead or retired one.
RunWorker& worker_for_next_run(std::vector<std::unique_ptr<RunWorker>>& workers, int jobs,
                               const SweepOptions& options, const ChildLimits& limits) {
  for (auto& w : workers)
    if (w->available()) return *w;
  for (auto& w : workers)
    if (!w->busy()) {
      w.reset();  // reaped before its successor forks
      w = std::make_unique<RunWorker>(options.run_in_fork, limits);
      return *w;
    }
  if (static_cast<int>(workers.size()) >= jobs)
    throw std::logic_error("sweep: every worker is busy");
  workers.push_back(std::make_unique<RunWorker>(options.run_in_fork, limits));
  return *workers.back();
}

class Progress {
 public:
  Progress(std::size_t total, std::size_t skipped)
      : total_(total),
        done_(skipped),
        skipped_(skipped),
        tty_(::isatty(STDERR_FILENO)),
        start_(clock::now()) {}

  void finished(const std::string& run_id, const std::string& status, double wall_s) {
    ++done_;
    if (status != "ok") ++failures_;
    const double elapsed = std::chrono::duration<double>(clock::now() - start_).count();
    const std::size_t ran = done_ - skipped_;
    const double eta = ran ? elapsed / ran * (total_ - done_) : 0.0;
    if (tty_) {
      std::fprintf(stderr, "\r[%zu/%zu] failures %zu  elapsed %.0f s  ETA %.0f s   ", done_, total_,
                   failures_, elapsed, eta);
      if (done_ == total_) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "[%zu/%zu] %s %s %.2f s\n", done_, total_, run_id.c_str(),
                   status.c_str(), wall_s);
    }
    std::fflush(stderr);
  }
  [[nodiscard]] std::size_t failures() const { return failures_; }

 private:
  using clock = std::chrono::steady_clock;
  std::size_t total_;
  std::size_t done_;
  std::size_t skipped_;
  std::size_t failures_ = 0;
  bool tty_;
  clock::time_point start_;
};

}  // namespace

ExperimentVocabulary default_vocabulary() {
  ExperimentVocabulary v;
  v.planners = algorithms::planner_names();
  v.builtin_scenes = scenarios::builtin_scene_names();
  return v;
}


// The sweep's summary.csv: every finished run's row, plus one column per swept option.
std::string sweep_summary(const fs::path& out, const std::vector<RunParams>& runs,
                          const std::vector<std::string>& swept_options) {
  std::vector<SummaryRow> rows;
  std::vector<std::vector<std::string>> option_values;
  const auto defaults = list_options();
  auto value_of = [&](const RunParams& p, const std::string& key) {
    for (const auto& [k, v] : p.options)
      if (k == key) return v;
    for (const auto& o : defaults)
      if (o.key == key) return o.value;
    return std::string();
  };
  for (const auto& p : runs) {
    const auto dir = out / "runs" / p.run_id();
    const RunFolder f = read_run_folder(dir, p.run_id());
    if (!f.row) continue;
    rows.push_back(*f.row);
    std::vector<std::string> values;
    for (const auto& key : swept_options) values.push_back(value_of(p, key));
    option_values.push_back(std::move(values));
  }
  return summary_csv(rows, swept_options, option_values);
}

int run_sweep(const SweepOptions& options) {
  const ExperimentSpec spec = load_experiment_spec(options.spec, default_vocabulary());
  const auto all_runs = spec.expand();
  const auto runs = shard(all_runs, options.shard_k, options.shard_n);
  const int jobs =
      options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  if (options.jobs < 0) throw scenarios::InputError("command line", "--jobs", "must be positive");

  if (options.dry_run) {
    for (const auto& p : runs) {
      std::printf("%s", p.run_id().c_str());
      for (const auto& a : p.run_arguments()) std::printf(" %s", a.c_str());
      std::printf("\n");
    }
    return 0;
  }

  // Refuse a folder holding another experiment or another build's results (exit 2).
  const BuildInfo build = this_build();
  check_resumable(options.out, spec, build, options.allow_mixed_builds, options.shard_k,
                  options.shard_n);
  fs::create_directories(options.out / "runs");
  Manifest manifest = make_manifest(spec, build, runs, options.shard_k, options.shard_n);
  write_manifest(options.out, manifest);

  std::deque<RunParams> pending;
  std::size_t skipped = 0;
  for (const auto& p : runs) {
    // Complete means finished ok with a readable summary: a damaged one is run again.
    const RunFolder f = read_run_folder(options.out / "runs" / p.run_id(), p.run_id());
    if (f.row && f.status == "ok") {
      ++skipped;
      continue;
    }
    if (f.damaged())
      spdlog::warn("sweep: run {}: summary.csv {}: running it again", p.run_id(), f.damage);
    pending.push_back(p);
  }
  if (skipped) spdlog::info("sweep: {} of {} runs already complete", skipped, runs.size());
  Progress progress(runs.size(), skipped);
  const ChildLimits limits{
      .wall_s = spec.limits.run_wall_s, .kill_grace_s = 5, .memory_mb = spec.limits.run_memory_mb};

  // A worker whose sweep stopped reading gets EPIPE from its answer, not a SIGPIPE death.
  if (options.run_in_fork) ::signal(SIGPIPE, SIG_IGN);
  std::vector<std::unique_ptr<RunWorker>> workers;  // fork mode (harness/run_worker.hpp)
  std::vector<Running> running;
  while (!pending.empty() || !running.empty()) {
    while (!pending.empty() && static_cast<int>(running.size()) < jobs) {
      Running r;
      r.params = pending.front();
      pending.pop_front();
      r.temp = options.out / "runs" / (r.params.run_id() + ".partial");
      std::error_code ec;
      fs::remove_all(r.temp, ec);  // left by a killed sweep
      fs::create_directories(r.temp);
      std::vector<std::string> argv = {options.executable.string()};
      // The runs log at the sweep's level (--log-level debug shows their file stages).
      if (const auto level = spdlog::get_level(); level != spdlog::level::info) {
        const auto name = spdlog::level::to_string_view(level);
        argv.insert(argv.end(), {"--log-level", std::string(name.data(), name.size())});
      }
      for (const auto& a : r.params.run_arguments()) argv.push_back(a);
      argv.insert(argv.end(), {"--out", r.temp.string()});
      if (options.run_in_fork) {
        r.worker = &worker_for_next_run(workers, jobs, options, limits);
        r.worker->start(argv, r.temp / "run.log");
      } else {
        r.child = std::make_unique<ChildProcess>(argv, r.temp / "run.log", limits);
      }
      running.push_back(std::move(r));
    }
    bool any = false;
    for (auto it = running.begin(); it != running.end();) {
      const auto outcome = it->poll();
      if (!outcome) {
        ++it;
        continue;
      }
      any = true;
      const auto final_dir = options.out / "runs" / it->params.run_id();
      std::string status = "ok";
      if (!outcome->ok() || !fs::exists(it->temp / "summary.csv")) {
        status = outcome->kind == ChildOutcome::Kind::kTimedOut ? "timeout" : "failed";
        std::string error = outcome->describe();
        if (const auto tail = tail_of_file(it->temp / "run.log"); !tail.empty())
          error += ": " + tail;
        write_file_atomically(
            it->temp / "summary.csv",
            summary_csv({failed_row(it->params, status, error, outcome->wall_s)}));
      }
      publish(it->temp, final_dir, status);
      progress.finished(it->params.run_id(), status, outcome->wall_s);
      it = running.erase(it);
    }
    if (!any) wait_for_runs(running);
  }
  workers.clear();  // idle: killed and reaped

  write_file_atomically(options.out / "summary.csv",
                        sweep_summary(options.out, runs, spec.swept_options));
  finish_manifest(options.out, manifest);
  return progress.failures() ? 1 : 0;
}

}  // namespace tabv::harness
