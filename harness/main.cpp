// tabvbench: the command line (CONTRACTS.md "Program"). Each subcommand parses its options
// here and hands a plain options struct to its command function in harness/.
//
// Exit status: 0 success; 1 the work ran but failed; 2 bad input, with one line on stderr
// naming the file, the key and what is wrong (nothing is written in that case).

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <tuple>

#include "harness/ceiling.hpp"
#include "harness/regress.hpp"
#include "harness/report.hpp"
#include "harness/reproduce.hpp"
#include "harness/run_command.hpp"
#include "harness/scene_command.hpp"
#include "harness/sweep.hpp"
#include "scenarios/input_error.hpp"

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

void add_ceiling_command(CLI::App& app, tabv::harness::CeilingCommandOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "ceiling", "A scene's ceiling for a budget: the best preset route's coverage, home to home");
  cmd->add_option("--scene", o.scene, "Built-in scene name or path to a scene spec (.toml)")
      ->required();
  cmd->add_option("--scene-seed", o.scene_seed, "Seed for the spec's variable parts")
      ->capture_default_str();
  cmd->add_option("--energy", o.energy, "Energy budget E")->capture_default_str();
  cmd->add_option("--time", o.time, "Time budget T, s")->capture_default_str();
  cmd->add_option("--sensor", o.sensor, "depth, lidar or livox (default: the scene's)");
}

void add_scene_command(CLI::App& app, tabv::harness::SceneCommandOptions& o) {
  CLI::App* cmd = app.add_subcommand("scene", "Generate a scene: scene.obj, scene.json, scene.png");
  cmd->add_option("--scene", o.scene, "Built-in scene name or path to a scene spec (.toml)")
      ->required();
  cmd->add_option("--seed", o.seed, "Seed for the spec's variable parts")->capture_default_str();
  cmd->add_option("--out", o.out, "Output folder")->required();
  cmd->add_option("--resolution", o.resolution_m, "Ground-truth voxel size in metres")
      ->capture_default_str();
  cmd->add_flag("!--no-render", o.render, "Skip scene.png");
}

void add_run_command(CLI::App& app, tabv::harness::RunCommandOptions& o) {
  CLI::App* cmd = app.add_subcommand("run",
                                     "One seeded episode: summary.csv, trajectory.csv, "
                                     "decisions.csv, final.png, map.bt, options.json");
  // The flags are RunParams' visit list (one source with the run id and a sweep's arguments).
  o.params.visit([&](const char* name, auto& field, const char* flag, const char* help) {
    CLI::Option* opt = cmd->add_option(flag, field, help);
    const std::string_view n(name);
    if (n == "scene" || n == "energy" || n == "time") opt->required();
    if (n == "scene_seed" || n == "planner" || n == "seed") opt->capture_default_str();
  });
  cmd->add_option("--set", o.sets,
                  "Set an option, KEY=VALUE (repeatable; `tabvbench options` lists them)");
  cmd->add_option("--run-id", o.params.given_run_id,
                  "The run's id (a sweep gives its folder's; default: derived)");
  cmd->add_option("--out", o.out, "Output folder")->required();
  cmd->add_flag("!--no-render", o.render, "Skip final.png");
}

void add_options_command(CLI::App& app, bool& as_json) {
  CLI::App* cmd = app.add_subcommand(
      "options", "List every option: key, type, default and its source in the paper");
  cmd->add_flag("--json", as_json, "Print the defaults as options.json does");
}

void add_sweep_command(CLI::App& app, tabv::harness::SweepOptions& o, std::string& shard) {
  CLI::App* cmd =
      app.add_subcommand("sweep", "Run an experiment grid in parallel; resumes by default");
  cmd->add_option("spec", o.spec, "Experiment spec (.toml)")->required();
  cmd->add_option("--jobs", o.jobs, "Parallel runs (default: the number of cores)");
  cmd->add_option("--shard", shard, "Run only shard K of N (K/N, 1-based)");
  cmd->add_option("--out", o.out, "Output folder")->required();
  cmd->add_flag("--dry-run", o.dry_run, "List the runs and their commands; run nothing");
  cmd->add_flag("--allow-mixed-builds", o.allow_mixed_builds,
                "Resume into a folder made by another build");
}

void add_report_command(CLI::App& app, tabv::harness::ReportOptions& o) {
  CLI::App* cmd =
      app.add_subcommand("report", "Aggregate sweep folders (shards merged) into tables and plots");
  cmd->add_option("dirs", o.folders, "Sweep folder(s)")->required();
  cmd->add_option("--out", o.out, "Report folder (default: <first DIR>/report)");
  cmd->add_flag("--ceiling", o.ceiling,
                "Also each cell's ceiling (the best preset route within its budget; 30-60 s per "
                "large-house cell) beside its coverage");
  cmd->add_option("--jobs", o.jobs, "Ceilings computed at once (default: the number of cores)");
}

void add_reproduce_command(CLI::App& app, tabv::harness::ReproduceOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "reproduce",
      "Run one experiment of the paper (or all): sweep, report and paper.md side by side");
  cmd->add_option(
         "target", o.target,
         "fig7-house, fig8-budgets, fig8-iterations, s6-extreme, s7-large-house, table1-2, "
         "s8.3-decision, s8.3-compute or all")
      ->required();
  cmd->add_flag("--quick", o.quick,
                "The small variants (<id>.quick.toml): all of them in ~10 min on 2 cores");
  cmd->add_option("--jobs", o.jobs, "Parallel runs per sweep (default: the number of cores)");
  cmd->add_option("--out", o.out, "Output folder: DIR/<id>/ per experiment")->required();
  cmd->add_flag("--allow-mixed-builds", o.allow_mixed_builds,
                "Resume into folders made by another build");
}

void add_regress_command(CLI::App& app, tabv::harness::RegressOptions& o) {
  CLI::App* cmd =
      app.add_subcommand("regress", "Compare two sweeps; exit 1 when a metric regressed");
  cmd->add_option("--baseline", o.baseline, "Baseline sweep folder")->required();
  cmd->add_option("--current", o.current, "Current sweep folder")->required();
  cmd->add_option("--out", o.out, "Markdown report (default: <current>/regress.md)");
  cmd->add_flag("--across-options", o.across_options,
                "Pair runs that differ only in their [options] (a variant sweep against its "
                "baseline), seed by seed");
}

// "K/N" -> (K, N); throws InputError on anything else.
std::pair<int, int> parse_shard(const std::string& s) {
  const auto slash = s.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t a = 0, b = 0;
      const int k = std::stoi(s.substr(0, slash), &a);
      const int n = std::stoi(s.substr(slash + 1), &b);
      if (a == slash && b == s.size() - slash - 1) return {k, n};
    }
  } catch (const std::exception&) {
  }
  throw tabv::scenarios::InputError("command line", "--shard", "expected K/N, got '" + s + "'");
}

}  // namespace

int tabvbench_main(int argc, char** argv);

// A sweep's run in a worker process (SweepOptions::run_in_fork, harness/run_worker.hpp): the
// same command line an exec'd child would get, parsed afresh for every run.
int run_forked(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  spdlog::drop_all();  // the parent's logger (its sink is this child's stderr all the same)
  return tabvbench_main(static_cast<int>(args.size()), argv.data());
}

int tabvbench_main(int argc, char** argv) {
  // Logs go to stderr; stdout carries only what the user asked for (STYLE.md 12).
  spdlog::set_default_logger(spdlog::stderr_color_mt("tabvbench"));
  spdlog::set_pattern("[%l] %v");

  CLI::App app{
      "tabvbench: benchmark harness for terrestrial-aerial bimodal exploration (Gao et al., RA-L "
      "2025)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("tabvbench ") + TABV_GIT_COMMIT);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off")
      ->capture_default_str()
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));

  tabv::harness::SceneCommandOptions scene_options;
  add_scene_command(app, scene_options);
  tabv::harness::RunCommandOptions run_options;
  add_run_command(app, run_options);
  bool options_json = false;
  add_options_command(app, options_json);
  tabv::harness::SweepOptions sweep_options;
  std::string shard;
  add_sweep_command(app, sweep_options, shard);
  tabv::harness::ReportOptions report_options;
  add_report_command(app, report_options);
  tabv::harness::ReproduceOptions reproduce_options;
  add_reproduce_command(app, reproduce_options);
  tabv::harness::RegressOptions regress_options;
  add_regress_command(app, regress_options);
  tabv::harness::CeilingCommandOptions ceiling_options;
  add_ceiling_command(app, ceiling_options);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // No subcommand recognised: name the word the user gave instead of CLI11's "A subcommand is
    // required" (the first argument that is neither an option nor --log-level's value).
    if (app.get_subcommands().empty()) {
      for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--log-level") {
          ++i;
          continue;
        }
        if (a.starts_with("-")) continue;
        std::string names;
        for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
          names += (names.empty() ? "" : ", ") + sub->get_name();
        std::fprintf(stderr, "command line: unknown command '%s' (one of %s)\n", a.c_str(),
                     names.c_str());
        return kExitBadInput;
      }
    }
    std::fprintf(stderr, "command line: %s\n", e.what());
    return kExitBadInput;
  }
  spdlog::set_level(spdlog::level::from_str(log_level));

  try {
    if (app.got_subcommand("scene")) return tabv::harness::run_scene_command(scene_options);
    if (app.got_subcommand("run")) return tabv::harness::run_run_command(run_options);
    if (app.got_subcommand("options")) return tabv::harness::print_options(options_json);
    if (app.got_subcommand("sweep")) {
      if (!shard.empty())
        std::tie(sweep_options.shard_k, sweep_options.shard_n) = parse_shard(shard);
      sweep_options.executable = std::filesystem::read_symlink("/proc/self/exe");
      sweep_options.run_in_fork = run_forked;
      return tabv::harness::run_sweep(sweep_options);
    }
    if (app.got_subcommand("report")) return tabv::harness::run_report(report_options);
    if (app.got_subcommand("reproduce")) {
      reproduce_options.executable = std::filesystem::read_symlink("/proc/self/exe");
      reproduce_options.run_in_fork = run_forked;
      return tabv::harness::run_reproduce(reproduce_options);
    }
    if (app.got_subcommand("regress")) return tabv::harness::run_regress(regress_options);
    if (app.got_subcommand("ceiling")) return tabv::harness::run_ceiling_command(ceiling_options);
  } catch (const tabv::scenarios::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitFailure;
  }
  return kExitFailure;
}

int main(int argc, char** argv) { return tabvbench_main(argc, argv); }
