#include "harness/reproduce.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "harness/atomic_file.hpp"
#include "harness/child_process.hpp"
#include "harness/csv.hpp"
#include "harness/gallery.hpp"
#include "harness/manifest.hpp"
#include "harness/paper_comparison.hpp"
#include "harness/paper_figures.hpp"
#include "harness/report.hpp"
#include "harness/sweep.hpp"
#include "scenarios/input_error.hpp"
#include "scenarios/scene_loader.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;
constexpr const char* kCompute = "s8.3-compute";

std::string known_ids() {
  std::string s;
  for (const auto& id : reproduce_ids()) s += id + ", ";
  return s + "all";
}

// What happened to one experiment, for the summary lines and index.md.
struct Outcome {
  std::string id;
  bool could_run = true;
  bool skipped = false;
  std::string detail;  ///< "3 of 3 runs ok" or why it could not run
};

std::string count_runs(const fs::path& dir) {
  auto expected = expected_runs({dir});
  const auto rows = read_rows(expected);
  int ok = 0;
  for (const auto& [id, row] : rows) ok += row.status == "ok";
  std::string s = std::to_string(ok) + " of " + std::to_string(expected.size()) + " runs ok";
  if (ok < static_cast<int>(expected.size())) s += " (failures listed in report/report.md)";
  return s;
}

fs::path bench_binary(const fs::path& executable) {
  return executable.parent_path() / "bench_planner";
}

Outcome run_compute(const ReproduceOptions& o) {
  Outcome r{.id = kCompute};
  const fs::path bench = bench_binary(o.executable);
  std::fprintf(stderr, "reproduce: %s runs no episodes: it is the decision-time benchmark %s\n",
               kCompute, bench.string().c_str());
  const fs::path dir = o.out / kCompute;
  fs::create_directories(dir);
  const fs::path json = dir / "bench_planner.json";
  std::vector<std::string> argv = {bench.string(), "--benchmark_out=" + json.string(),
                                   "--benchmark_out_format=json"};
  if (o.quick) argv.emplace_back("--benchmark_filter=BM_(BmMcts10|Nbv|Fuel|Tsp|BmMcts10Map|FuelMap)/");
  ChildProcess child(argv, dir / "bench_planner.log", {.wall_s = 3600, .memory_mb = 0});
  const auto outcome = child.wait();
  if (!outcome.ok() || !fs::exists(json)) {
    r.could_run = false;
    r.detail =
        "bench_planner " + outcome.describe() + ": " + tail_of_file(dir / "bench_planner.log");
    return r;
  }
  write_file_atomically(dir / "paper.md", compute_markdown(json));
  r.detail = "decision-time benchmark (bench_planner), no episodes";
  return r;
}

/// Experiments whose comparison shows the scene's ceiling beside the table (issue 12).
bool shows_ceiling(const std::string& id) {
  return id == "table1-2" || id == "fig7-house" || id == "s7-large-house";
}

Outcome run_experiment(const ReproduceOptions& o, const fs::path& spec, const std::string& id) {
  Outcome r{.id = id};
  const fs::path dir = o.out / id;
  std::fprintf(stderr, "reproduce: %s: %s -> %s\n", id.c_str(), spec.string().c_str(),
               dir.string().c_str());
  SweepOptions sweep;
  sweep.spec = spec;
  sweep.out = dir;
  sweep.jobs = o.jobs;
  sweep.executable = o.executable;
  sweep.run_in_fork = o.run_in_fork;
  sweep.allow_mixed_builds = o.allow_mixed_builds;
  run_sweep(sweep);  // 1 = some runs failed: they are reported, the sweep still completed
  ReportOptions report;
  report.folders = {dir};
  report.out = dir / "report";
  report.ceiling = shows_ceiling(id);
  report.jobs = o.jobs;
  run_report(report);  // 1 = some runs missing or failed: the same
  write_file_atomically(dir / "paper.md", paper_markdown(id, report.out, spec.string()));
  r.detail = count_runs(dir);
  return r;
}

std::string index_markdown(const std::vector<Outcome>& outcomes, bool quick) {
  std::ostringstream md;
  md << "# Reproduced experiments" << (quick ? " (quick variants)" : "") << "\n\n"
     << "Gao et al., RA-L 2025; experiment ids of PARAMETERS.md. Each folder holds the sweep "
        "(`runs/`, `summary.csv`, `manifest.json`), its report and `paper.md`.\n\n"
     << "| experiment | what the paper reports | result | paper vs. ours | report "
        "|\n|---|---|---|---|---|\n";
  for (const auto& r : outcomes) {
    const bool has_report = r.could_run && !r.skipped && r.id != kCompute;
    md << "| " << r.id << " | " << paper_claim(r.id) << " | "
       << (r.skipped     ? "skipped: "
           : r.could_run ? ""
                         : "could not run: ")
       << r.detail << " | "
       << (r.could_run && !r.skipped ? "[paper.md](" + r.id + "/paper.md)" : std::string("–"))
       << " | " << (has_report ? "[report.md](" + r.id + "/report/report.md)" : std::string("–"))
       << " |\n";
  }
  return md.str();
}

}  // namespace

const std::vector<std::string>& reproduce_ids() {
  static const std::vector<std::string> kIds = {
      "fig7-house",     "fig8-budgets", "fig8-iterations", "s6-extreme",
      "s7-large-house", "table1-2",     "s8.3-decision",   kCompute};
  return kIds;
}

fs::path experiments_dir_for(const fs::path& executable) {
  if (const char* env = std::getenv("TABV_EXPERIMENTS_DIR"); env != nullptr && *env != '\0')
    return env;
  const std::vector<fs::path> candidates = {
      executable.parent_path() / ".." / "harness" / "experiments",
      scenarios::builtin_spec_dir() / ".." / ".." / "harness" / "experiments"};
  std::string tried;
  for (const auto& c : candidates) {
    if (fs::is_directory(c / "reproduce")) return c.lexically_normal();
    tried.push_back(' ');
    tried.append(c.lexically_normal().string());
  }
  throw std::runtime_error("no harness/experiments/reproduce folder (tried" + tried +
                           "); set TABV_EXPERIMENTS_DIR to the source tree's harness/experiments");
}

fs::path reproduce_spec(const fs::path& experiments_dir, const std::string& id, bool quick) {
  return experiments_dir / "reproduce" / (id + (quick ? ".quick.toml" : ".toml"));
}

int run_reproduce(const ReproduceOptions& o) {
  // Everything that can be checked is checked before anything is written.
  const auto& ids = reproduce_ids();
  if (o.target != "all" && std::find(ids.begin(), ids.end(), o.target) == ids.end())
    throw scenarios::InputError(
        "command line", "TARGET",
        "unknown experiment '" + o.target + "' (known: " + known_ids() + ")");
  if (o.jobs < 0) throw scenarios::InputError("command line", "--jobs", "must be positive");
  const std::vector<std::string> targets =
      o.target == "all" ? ids : std::vector<std::string>{o.target};
  const fs::path dir =
      o.experiments_dir.empty() ? experiments_dir_for(o.executable) : o.experiments_dir;
  std::vector<std::pair<std::string, fs::path>> specs;
  for (const auto& id : targets) {
    if (id == kCompute) continue;
    const fs::path spec = reproduce_spec(dir, id, o.quick);
    const ExperimentSpec loaded = load_experiment_spec(spec, default_vocabulary());
    check_resumable(o.out / id, loaded, this_build(), o.allow_mixed_builds, 1, 1);
    specs.emplace_back(id, spec);
  }
  const bool want_compute = std::find(targets.begin(), targets.end(), kCompute) != targets.end();
  const bool have_bench = fs::exists(bench_binary(o.executable));
  if (want_compute && !have_bench && o.target == kCompute) {
    std::fprintf(
        stderr,
        "reproduce: %s is a compute-time experiment without episodes, mapped to the benchmark "
        "%s, which is not built (cmake --build BUILD --target bench_planner)\n",
        kCompute, bench_binary(o.executable).string().c_str());
    return 1;
  }

  std::vector<Outcome> outcomes;
  for (const auto& [id, spec] : specs) {
    try {
      outcomes.push_back(run_experiment(o, spec, id));
    } catch (const scenarios::InputError&) {
      throw;  // checked above; a spec changed under us
    } catch (const std::exception& e) {
      std::fprintf(stderr, "reproduce: %s could not run: %s\n", id.c_str(), e.what());
      outcomes.push_back(Outcome{.id = id, .could_run = false, .detail = e.what()});
    }
  }
  if (want_compute) {
    if (have_bench) {
      try {
        outcomes.push_back(run_compute(o));
      } catch (const std::exception& e) {
        outcomes.push_back(Outcome{.id = kCompute, .could_run = false, .detail = e.what()});
      }
    } else {
      const std::string why = "compute-time experiment without episodes; its benchmark " +
                              bench_binary(o.executable).string() +
                              " is not built (cmake --build BUILD --target bench_planner)";
      std::fprintf(stderr, "reproduce: %s skipped: %s\n", kCompute, why.c_str());
      outcomes.push_back(Outcome{.id = kCompute, .skipped = true, .detail = why});
    }
  }
  if (o.target == "all") {
    fs::create_directories(o.out);
    write_file_atomically(o.out / "index.md", index_markdown(outcomes, o.quick));
    write_file_atomically(o.out / "gallery.md", gallery_markdown(o.out, reproduce_ids()));
  }

  bool all_ran = true;
  for (const auto& r : outcomes) {
    all_ran &= r.could_run;
    if (r.skipped)
      std::printf("%s: skipped (%s)\n", r.id.c_str(), r.detail.c_str());
    else if (!r.could_run)
      std::printf("%s: could not run (%s)\n", r.id.c_str(), r.detail.c_str());
    else
      std::printf("%s: %s: %s\n", r.id.c_str(), r.detail.c_str(),
                  (o.out / r.id / "paper.md").c_str());
  }
  if (o.target == "all") std::printf("index: %s\n", (o.out / "index.md").c_str());
  return all_ran ? 0 : 1;
}

}  // namespace tabv::harness
