#include "harness/experiment_spec.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "harness/csv.hpp"
#include "harness/input_limits.hpp"
#include "scenarios/input_error.hpp"
#include "scenarios/input_file.hpp"
#include "scenarios/spec.hpp"

namespace tabv::harness {
namespace {

using scenarios::InputError;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  void reject_unknown(const toml::table& table, const std::string& prefix,
                      const std::set<std::string>& known) const {
    for (auto&& [k, v] : table) {
      const std::string key(k.str());
      if (!known.contains(key)) fail(prefix + key, "unknown key");
    }
  }

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw InputError(file_, key, problem);
  }

  // A list of values of one type; a lone value is read as a list of one.
  template <class T>
  std::vector<T> list(const toml::table& table, const std::string& prefix, const std::string& key,
                      bool required) const {
    const toml::node* node = table.get(key);
    if (!node) {
      if (required) fail(prefix + key, "missing (a non-empty list is required)");
      return {};
    }
    std::vector<T> out;
    auto take = [&](const toml::node& n, const std::string& where) {
      if constexpr (std::is_same_v<T, std::string>) {
        if (!n.is_string()) fail(where, "expected a string");
        out.push_back(*n.value<std::string>());
      } else if constexpr (std::is_same_v<T, double>) {
        if (!n.is_number()) fail(where, "expected a number");
        out.push_back(*n.value<double>());
      } else {
        if (!n.is_integer()) fail(where, "expected an integer");
        out.push_back(static_cast<T>(*n.value<std::int64_t>()));
      }
    };
    if (const auto* arr = node->as_array()) {
      if (arr->empty()) fail(prefix + key, "empty list: the grid would have no runs");
      for (std::size_t i = 0; i < arr->size(); ++i)
        take(*arr->get(i), prefix + key + "[" + std::to_string(i) + "]");
    } else {
      take(*node, prefix + key);
    }
    return out;
  }

 private:
  std::string file_;
};

// A TOML scalar as the text `--set` would give (numbers in their shortest round-trip form).
std::optional<std::string> option_text(const toml::node& n) {
  if (n.is_boolean()) return *n.value<bool>() ? "true" : "false";
  if (n.is_integer()) return std::to_string(*n.value<std::int64_t>());
  if (n.is_floating_point()) return option_number_text(*n.value<double>());
  if (n.is_string()) return *n.value<std::string>();
  return std::nullopt;
}

// [options]: dotted keys, quoted ("bm_mcts.gamma_ig" = 0.8) or as nested tables.
void flatten_options(const Reader& r, const toml::table& table, const std::string& prefix,
                     OptionOverrides& out) {
  for (auto&& [k, v] : table) {
    const std::string key = prefix + std::string(k.str());
    if (const auto* sub = v.as_table()) {
      flatten_options(r, *sub, key + ".", out);
      continue;
    }
    if (!is_option(key)) r.fail("options." + key, "unknown option (tabvbench options lists them)");
    const auto text = option_text(v);
    if (!text) r.fail("options." + key, "expected a number, a boolean or a string");
    out.emplace_back(key, *text);
  }
}

template <class T>
void check_unique(const Reader& r, const std::vector<T>& values, const std::string& key) {
  std::set<T> seen(values.begin(), values.end());
  if (seen.size() != values.size()) r.fail(key, "lists a value twice");
}

}  // namespace

std::vector<BudgetCase> ExperimentSpec::cells() const {
  if (!budget_cases.empty()) return budget_cases;
  std::vector<BudgetCase> out;
  for (double energy : energies)
    for (double time : times) out.push_back({energy, time, ""});
  return out;
}

std::vector<std::pair<double, double>> ExperimentSpec::budgets() const {
  std::vector<std::pair<double, double>> out;
  for (const BudgetCase& c : cells()) out.emplace_back(c.energy, c.time);
  return out;
}

std::vector<RunParams> ExperimentSpec::expand() const {
  std::vector<RunParams> runs;
  const auto dir = file.parent_path();
  const auto budget_cells = cells();
  for (const auto& scene : scenes)
    for (long long scene_seed : scene_seeds)
      for (const auto& planner : planners)
        for (const auto& [energy, time, only_on] : budget_cells) {
          if (!only_on.empty() && only_on != scene) continue;  // a case for another scene
          for (int iters : iterations)
            for (const auto& sensor : sensors)
              for (const auto& engine : sensor_engines)
                for (const auto& cell_options : option_cells)
                  for (long long seed : seeds) {
                    RunParams p;
                    p.scene = scene;
                    const bool is_path = scene.ends_with(".toml") || scene.ends_with(".obj");
                    p.scene_path = is_path ? (dir / scene).lexically_normal().string() : scene;
                    p.scene_seed = scene_seed;
                    p.planner = planner;
                    p.energy = energy;
                    p.time = time;
                    p.iterations = iters;
                    p.sensor = sensor;
                    p.sensor_engine = engine;
                    p.seed = seed;
                    p.options = cell_options;
                    runs.push_back(std::move(p));
                  }
        }
  return runs;
}

ExperimentSpec load_experiment_spec(const std::filesystem::path& file,
                                    const ExperimentVocabulary& vocabulary) {
  return parse_experiment_spec(scenarios::read_input_file(file, "(file)", scenarios::kMaxSpecBytes),
                               file, vocabulary);
}

ExperimentSpec parse_experiment_spec(std::string text, const std::filesystem::path& file,
                                     const ExperimentVocabulary& vocabulary) {
  const std::string fname = file.string();
  scenarios::check_toml_nesting(text, fname);
  toml::table root;
  try {
    root = toml::parse(text, fname);
  } catch (const toml::parse_error& e) {
    throw InputError(
        fname, "(syntax)",
        std::string(e.description()) + " at line " + std::to_string(e.source().begin.line));
  }
  Reader r(fname);
  r.reject_unknown(root, "", {"name", "description", "grid", "limits", "options", "cases"});
  ExperimentSpec spec;
  spec.file = file;
  spec.text = text;
  const auto* name = root.get("name");
  if (!name || !name->is_string() || name->value<std::string>()->empty())
    r.fail("name", "required: a non-empty string");
  spec.name = *name->value<std::string>();

  const auto* grid = root.get_as<toml::table>("grid");
  if (!grid) r.fail("grid", "required: a table of lists");
  // Every other [grid] key must be an option: an axis over its values.
  const std::set<std::string> params = {"scene", "scene_seed", "planner", "energy",       "time",
                                        "seeds", "iterations", "sensor",  "sensor_engine"};
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;
  for (auto&& [k, v] : *grid) {
    const std::string key(k.str());
    if (params.contains(key)) continue;
    if (!is_option(key))
      r.fail("grid." + key, "unknown key (a run parameter or an option: tabvbench options)");
    std::vector<std::string> values;
    const auto* arr = v.as_array();
    if (arr && arr->empty()) r.fail("grid." + key, "empty list: the grid would have no runs");
    auto take = [&](const toml::node& n, const std::string& where) {
      const auto text = option_text(n);
      if (!text) r.fail(where, "expected a number, a boolean or a string");
      values.push_back(*text);
    };
    if (arr) {
      for (std::size_t i = 0; i < arr->size(); ++i)
        take(*arr->get(i), "grid." + key + "[" + std::to_string(i) + "]");
    } else {
      take(v, "grid." + key);
    }
    if (std::set<std::string>(values.begin(), values.end()).size() != values.size())
      r.fail("grid." + key, "lists a value twice");
    axes.emplace_back(key, std::move(values));
    spec.swept_options.push_back(key);
  }
  OptionOverrides base;
  if (const auto* options = root.get_as<toml::table>("options")) {
    flatten_options(r, *options, "", base);
  } else if (root.get("options")) {
    r.fail("options", "expected a table of option = value");
  }
  for (const auto& [key, values] : axes)
    for (const auto& [bkey, bvalue] : base)
      if (bkey == key) r.fail("options." + key, "is also a [grid] axis");
  // Every cell of the option axes, applied and validated now: a bad value fails before any
  // run starts. A cell keeps the options that differ from their defaults (the run id's).
  std::vector<std::size_t> at(axes.size(), 0);
  while (true) {
    OptionOverrides given = base;
    for (std::size_t a = 0; a < axes.size(); ++a)
      given.emplace_back(axes[a].first, axes[a].second[at[a]]);
    RunOptions o;
    spec.option_cells.push_back(apply_options(o, given, fname));
    std::size_t a = axes.size();
    while (a > 0 && ++at[a - 1] == axes[a - 1].second.size()) at[--a] = 0;
    if (a == 0) break;
  }
  spec.scenes = r.list<std::string>(*grid, "grid.", "scene", true);
  spec.planners = r.list<std::string>(*grid, "grid.", "planner", true);
  // [[cases]]: budget pairs instead of the energy x time product (issue 13).
  if (const auto* cases = root.get("cases")) {
    const auto* arr = cases->as_array();
    if (!arr || arr->empty() || !arr->is_array_of_tables())
      r.fail("cases", "expected [[cases]] tables, each with energy and time");
    for (const char* k : {"energy", "time"})
      if (grid->get(k))
        r.fail(std::string("grid.") + k,
               "is given by [[cases]] too: list the budgets in one place");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const auto& c = *arr->get(i)->as_table();
      const std::string at = "cases[" + std::to_string(i) + "].";
      r.reject_unknown(c, at, {"energy", "time", "scene"});
      double value[2] = {0, 0};
      int k = 0;
      for (const char* key : {"energy", "time"}) {
        const toml::node* n = c.get(key);
        if (!n || !n->is_number()) r.fail(at + key, "required: a number");
        value[k] = *n->value<double>();
        require_positive_at_most(value[k++], kMaxBudget, fname, at + key);
      }
      std::string scene;
      if (const toml::node* n = c.get("scene")) {
        if (!n->is_string() || n->value<std::string>()->empty())
          r.fail(at + "scene", "expected the name of a scene of grid.scene");
        scene = *n->value<std::string>();
        if (std::find(spec.scenes.begin(), spec.scenes.end(), scene) == spec.scenes.end())
          r.fail(at + "scene", "'" + scene + "' is not in grid.scene");
      }
      spec.budget_cases.push_back({value[0], value[1], std::move(scene)});
    }
    // A pair twice on one scene: twice for that scene, or for every scene and for one of them.
    std::set<std::pair<double, double>> everywhere, somewhere;
    std::set<std::tuple<std::string, double, double>> on_one;
    for (const BudgetCase& c : spec.budget_cases) {
      const std::pair<double, double> pair{c.energy, c.time};
      const bool twice = c.scene.empty()
                             ? !everywhere.insert(pair).second || somewhere.contains(pair)
                             : !on_one.emplace(c.scene, c.energy, c.time).second ||
                                   everywhere.contains(pair);
      if (twice) r.fail("cases", "lists a budget pair twice");
      if (!c.scene.empty()) somewhere.insert(pair);
    }
    for (std::size_t i = 0; i < spec.scenes.size(); ++i)
      if (std::none_of(spec.budget_cases.begin(), spec.budget_cases.end(),
                       [&](const BudgetCase& c) { return c.scene.empty() || c.scene == spec.scenes[i]; }))
        r.fail("grid.scene[" + std::to_string(i) + "]",
               "'" + spec.scenes[i] + "' has no [[cases]] entry to run");
  } else {
    spec.energies = r.list<double>(*grid, "grid.", "energy", true);
    spec.times = r.list<double>(*grid, "grid.", "time", true);
  }
  if (auto v = r.list<long long>(*grid, "grid.", "scene_seed", false); !v.empty())
    spec.scene_seeds = v;
  if (auto v = r.list<int>(*grid, "grid.", "iterations", false); !v.empty()) spec.iterations = v;
  if (auto v = r.list<std::string>(*grid, "grid.", "sensor", false); !v.empty()) spec.sensors = v;
  if (auto v = r.list<std::string>(*grid, "grid.", "sensor_engine", false); !v.empty())
    spec.sensor_engines = v;

  // seeds: a count (seeds 1..N) or a list.
  const toml::node* seeds = grid->get("seeds");
  if (!seeds) r.fail("grid.seeds", "missing (a count or a list of seeds)");
  if (seeds->is_integer()) {
    const auto n = *seeds->value<std::int64_t>();
    if (n < 1) r.fail("grid.seeds", "count must be at least 1, got " + std::to_string(n));
    if (n > kMaxGridRuns)
      r.fail("grid.seeds", "count must be at most " + std::to_string(kMaxGridRuns) + ", got " +
                               std::to_string(n));
    for (long long s = 1; s <= n; ++s) spec.seeds.push_back(s);
  } else {
    spec.seeds = r.list<long long>(*grid, "grid.", "seeds", true);
  }

  auto in_vocab = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (std::size_t i = 0; i < spec.scenes.size(); ++i) {
    const auto& s = spec.scenes[i];
    const std::string key = "grid.scene[" + std::to_string(i) + "]";
    if (s.ends_with(".toml")) {
      if (!std::filesystem::exists(file.parent_path() / s)) r.fail(key, "no such scene spec: " + s);
    } else if (s.ends_with(".obj")) {
      r.fail(key, "'" + s +
                      "' is a mesh: a scene is a built-in name or a .toml spec (which may "
                      "import a mesh with mesh = \"...\")");
    } else if (!in_vocab(vocabulary.builtin_scenes, s)) {
      r.fail(key, "unknown scene '" + s + "' (a built-in name or a .toml path)");
    }
  }
  for (std::size_t i = 0; i < spec.planners.size(); ++i)
    if (!in_vocab(vocabulary.planners, spec.planners[i]))
      r.fail("grid.planner[" + std::to_string(i) + "]",
             "unknown planner '" + spec.planners[i] + "'");
  for (std::size_t i = 0; i < spec.energies.size(); ++i)
    require_positive_at_most(spec.energies[i], kMaxBudget, fname,
                             "grid.energy[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < spec.times.size(); ++i)
    require_positive_at_most(spec.times[i], kMaxBudget, fname,
                             "grid.time[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < spec.scene_seeds.size(); ++i)
    require_seed(spec.scene_seeds[i], fname, "grid.scene_seed[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < spec.iterations.size(); ++i) {
    if (spec.iterations[i] < 1 && !(spec.iterations.size() == 1 && spec.iterations[0] == 0))
      r.fail("grid.iterations[" + std::to_string(i) + "]", "must be at least 1");
    if (spec.iterations[i] > kMaxIterations)
      r.fail("grid.iterations[" + std::to_string(i) + "]",
             "must be at most " + std::to_string(kMaxIterations));
  }
  for (std::size_t i = 0; i < spec.sensors.size(); ++i)
    if (!spec.sensors[i].empty() && !in_vocab(vocabulary.sensors, spec.sensors[i]))
      r.fail("grid.sensor[" + std::to_string(i) + "]", "unknown sensor '" + spec.sensors[i] + "'");
  for (std::size_t i = 0; i < spec.sensor_engines.size(); ++i)
    if (!spec.sensor_engines[i].empty() &&
        !in_vocab(vocabulary.sensor_engines, spec.sensor_engines[i]))
      r.fail("grid.sensor_engine[" + std::to_string(i) + "]",
             "unknown engine '" + spec.sensor_engines[i] + "'");
  for (std::size_t i = 0; i < spec.seeds.size(); ++i)
    require_seed(spec.seeds[i], fname, "grid.seeds[" + std::to_string(i) + "]");
  // The grid's size, before any list is multiplied out (each factor is at least 1 here).
  {
    long double runs = 1;
    for (std::size_t n : {spec.scenes.size(), spec.planners.size(), spec.energies.size(),
                          spec.times.size(), spec.budget_cases.size(), spec.scene_seeds.size(),
                          spec.iterations.size(), spec.sensors.size(), spec.sensor_engines.size(),
                          spec.seeds.size(), spec.option_cells.size()})
      runs *= static_cast<long double>(std::max<std::size_t>(n, 1));
    if (runs > static_cast<long double>(kMaxGridRuns))
      r.fail("grid", "the grid has " + std::to_string(static_cast<double>(runs)) +
                         " runs, over the limit of " + std::to_string(kMaxGridRuns));
  }
  // Every scene spec read once, with every scene seed, before anything is written: an
  // unknown key or a bad value in it is this spec's bad input too.
  for (const auto& s : spec.scenes) {
    if (!s.ends_with(".toml")) continue;
    for (const long long k : spec.scene_seeds) {
      const scenarios::SceneSpec scene =
          scenarios::read_scene_spec(file.parent_path() / s, static_cast<std::uint64_t>(k));
      if (!scene.mesh) continue;
      try {
        (void)scenarios::check_input_file(*scene.mesh, "mesh", scenarios::kMaxMeshBytes);
      } catch (const scenarios::InputError& e) {
        throw scenarios::InputError((file.parent_path() / s).string(), "mesh",
                                    scene.mesh->string() + " " + e.problem());
      }
    }
  }
  check_unique(r, spec.scenes, "grid.scene");
  check_unique(r, spec.planners, "grid.planner");
  check_unique(r, spec.energies, "grid.energy");
  check_unique(r, spec.times, "grid.time");
  check_unique(r, spec.seeds, "grid.seeds");

  if (const auto* limits = root.get_as<toml::table>("limits")) {
    r.reject_unknown(*limits, "limits.", {"run_wall_s", "run_memory_mb"});
    if (const auto* w = limits->get("run_wall_s")) {
      if (!w->is_number()) r.fail("limits.run_wall_s", "must be a positive number");
      require_positive_at_most(*w->value<double>(), kMaxRunWallS, fname, "limits.run_wall_s");
      spec.limits.run_wall_s = *w->value<double>();
    }
    if (const auto* m = limits->get("run_memory_mb")) {
      if (!m->is_integer() || *m->value<std::int64_t>() < 64 ||
          *m->value<std::int64_t>() > kMaxRunMemoryMb)
        r.fail("limits.run_memory_mb",
               "must be an integer in [64, " + std::to_string(kMaxRunMemoryMb) + "]");
      spec.limits.run_memory_mb = *m->value<std::int64_t>();
    }
  } else if (root.get("limits")) {
    r.fail("limits", "expected a table");
  }
  return spec;
}

std::vector<RunParams> shard(const std::vector<RunParams>& runs, int k, int n) {
  if (n < 1 || k < 1 || k > n)
    throw scenarios::InputError(
        "command line", "--shard",
        "expected K/N with 1 <= K <= N, got " + std::to_string(k) + "/" + std::to_string(n));
  std::vector<RunParams> out;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (static_cast<int>(i % n) == k - 1) out.push_back(runs[i]);
  return out;
}

bool same_spec_content(const std::string& a, const std::string& b) {
  if (a == b) return true;
  // A folder's manifest is input too: the reader's own limits first (size, nesting).
  if (a.size() > scenarios::kMaxSpecBytes || b.size() > scenarios::kMaxSpecBytes) return false;
  try {
    scenarios::check_toml_nesting(a, "(spec)");
    scenarios::check_toml_nesting(b, "(spec)");
    return toml::parse(a) == toml::parse(b);
  } catch (const toml::parse_error&) {
    return false;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace tabv::harness
