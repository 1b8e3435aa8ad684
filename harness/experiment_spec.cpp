#include "harness/experiment_spec.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "harness/csv.hpp"
#include "scenarios/input_error.hpp"

namespace tabv::harness {
namespace {

using scenarios::InputError;

// FNV-1a, 64 bit: a stable hash that does not change with the standard library.
std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string slug(std::string_view s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return out;
}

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

template <class T>
void check_unique(const Reader& r, const std::vector<T>& values, const std::string& key) {
  std::set<T> seen(values.begin(), values.end());
  if (seen.size() != values.size()) r.fail(key, "lists a value twice");
}

}  // namespace

std::string RunParams::canonical() const {
  std::ostringstream s;
  s << "scene=" << scene << ";scene_seed=" << scene_seed << ";planner=" << planner
    << ";energy=" << csv_number(energy) << ";time=" << csv_number(time)
    << ";iterations=" << iterations << ";sensor=" << sensor << ";sensor_engine=" << sensor_engine
    << ";seed=" << seed;
  return s.str();
}

std::string RunParams::run_id() const {
  const std::string stem = std::filesystem::path(scene).stem().string();
  char hash[17];
  std::snprintf(hash, sizeof(hash), "%016llx", static_cast<unsigned long long>(fnv1a(canonical())));
  return slug(stem) + "_" + slug(planner) + "_e" + slug(csv_number(energy)) + "_t" +
         slug(csv_number(time)) + "_s" + std::to_string(seed) + "_" + std::string(hash, 8);
}

std::vector<std::string> RunParams::run_arguments() const {
  std::vector<std::string> a = {"run",        "--scene",  scene_path,
                                "--scene-seed", std::to_string(scene_seed),
                                "--planner",  planner,    "--energy", csv_number(energy),
                                "--time",     csv_number(time), "--seed", std::to_string(seed)};
  if (iterations > 0) a.insert(a.end(), {"--iterations", std::to_string(iterations)});
  if (!sensor.empty()) a.insert(a.end(), {"--sensor", sensor});
  if (!sensor_engine.empty()) a.insert(a.end(), {"--sensor-engine", sensor_engine});
  return a;
}

std::vector<RunParams> ExperimentSpec::expand() const {
  std::vector<RunParams> runs;
  const auto dir = file.parent_path();
  for (const auto& scene : scenes)
    for (long long scene_seed : scene_seeds)
      for (const auto& planner : planners)
        for (double energy : energies)
          for (double time : times)
            for (int iters : iterations)
              for (const auto& sensor : sensors)
                for (const auto& engine : sensor_engines)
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
                    runs.push_back(std::move(p));
                  }
  return runs;
}

ExperimentSpec load_experiment_spec(const std::filesystem::path& file,
                                    const ExperimentVocabulary& vocabulary) {
  const std::string fname = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fname, "(file)", "cannot be read");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  toml::table root;
  try {
    root = toml::parse(text, fname);
  } catch (const toml::parse_error& e) {
    throw InputError(fname, "(syntax)",
                     std::string(e.description()) + " at line " +
                         std::to_string(e.source().begin.line));
  }
  Reader r(fname);
  r.reject_unknown(root, "", {"name", "description", "grid", "limits"});
  ExperimentSpec spec;
  spec.file = file;
  spec.text = text;
  const auto* name = root.get("name");
  if (!name || !name->is_string() || name->value<std::string>()->empty())
    r.fail("name", "required: a non-empty string");
  spec.name = *name->value<std::string>();

  const auto* grid = root.get_as<toml::table>("grid");
  if (!grid) r.fail("grid", "required: a table of lists");
  r.reject_unknown(*grid, "grid.",
                   {"scene", "scene_seed", "planner", "energy", "time", "seeds", "iterations",
                    "sensor", "sensor_engine"});
  spec.scenes = r.list<std::string>(*grid, "grid.", "scene", true);
  spec.planners = r.list<std::string>(*grid, "grid.", "planner", true);
  spec.energies = r.list<double>(*grid, "grid.", "energy", true);
  spec.times = r.list<double>(*grid, "grid.", "time", true);
  if (auto v = r.list<long long>(*grid, "grid.", "scene_seed", false); !v.empty()) spec.scene_seeds = v;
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
    if (s.ends_with(".toml") || s.ends_with(".obj")) {
      if (!std::filesystem::exists(file.parent_path() / s)) r.fail(key, "no such scene spec: " + s);
    } else if (!in_vocab(vocabulary.builtin_scenes, s)) {
      r.fail(key, "unknown scene '" + s + "' (a built-in name or a .toml path)");
    }
  }
  for (std::size_t i = 0; i < spec.planners.size(); ++i)
    if (!in_vocab(vocabulary.planners, spec.planners[i]))
      r.fail("grid.planner[" + std::to_string(i) + "]", "unknown planner '" + spec.planners[i] + "'");
  for (std::size_t i = 0; i < spec.energies.size(); ++i)
    if (!(spec.energies[i] > 0))
      r.fail("grid.energy[" + std::to_string(i) + "]", "budget must be positive");
  for (std::size_t i = 0; i < spec.times.size(); ++i)
    if (!(spec.times[i] > 0)) r.fail("grid.time[" + std::to_string(i) + "]", "budget must be positive");
  for (std::size_t i = 0; i < spec.iterations.size(); ++i)
    if (spec.iterations[i] < 1 && !(spec.iterations.size() == 1 && spec.iterations[0] == 0))
      r.fail("grid.iterations[" + std::to_string(i) + "]", "must be at least 1");
  for (std::size_t i = 0; i < spec.sensors.size(); ++i)
    if (!spec.sensors[i].empty() && !in_vocab(vocabulary.sensors, spec.sensors[i]))
      r.fail("grid.sensor[" + std::to_string(i) + "]", "unknown sensor '" + spec.sensors[i] + "'");
  for (std::size_t i = 0; i < spec.sensor_engines.size(); ++i)
    if (!spec.sensor_engines[i].empty() && !in_vocab(vocabulary.sensor_engines, spec.sensor_engines[i]))
      r.fail("grid.sensor_engine[" + std::to_string(i) + "]",
             "unknown engine '" + spec.sensor_engines[i] + "'");
  for (std::size_t i = 0; i < spec.seeds.size(); ++i)
    if (spec.seeds[i] < 0) r.fail("grid.seeds[" + std::to_string(i) + "]", "must not be negative");
  check_unique(r, spec.scenes, "grid.scene");
  check_unique(r, spec.planners, "grid.planner");
  check_unique(r, spec.energies, "grid.energy");
  check_unique(r, spec.times, "grid.time");
  check_unique(r, spec.seeds, "grid.seeds");

  if (const auto* limits = root.get_as<toml::table>("limits")) {
    r.reject_unknown(*limits, "limits.", {"run_wall_s", "run_memory_mb"});
    if (const auto* w = limits->get("run_wall_s")) {
      if (!w->is_number() || !(*w->value<double>() > 0)) r.fail("limits.run_wall_s", "must be a positive number");
      spec.limits.run_wall_s = *w->value<double>();
    }
    if (const auto* m = limits->get("run_memory_mb")) {
      if (!m->is_integer() || *m->value<std::int64_t>() < 64)
        r.fail("limits.run_memory_mb", "must be an integer >= 64");
      spec.limits.run_memory_mb = *m->value<std::int64_t>();
    }
  } else if (root.get("limits")) {
    r.fail("limits", "expected a table");
  }
  return spec;
}

std::vector<RunParams> shard(const std::vector<RunParams>& runs, int k, int n) {
  if (n < 1 || k < 1 || k > n)
    throw scenarios::InputError("command line", "--shard",
                                "expected K/N with 1 <= K <= N, got " + std::to_string(k) + "/" +
                                    std::to_string(n));
  std::vector<RunParams> out;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (static_cast<int>(i % n) == k - 1) out.push_back(runs[i]);
  return out;
}

}  // namespace tabv::harness
