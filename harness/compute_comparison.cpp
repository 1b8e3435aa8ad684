// s8.3-compute's paper.md (issue 13): decision CPU time against the number of clusters from
// bench_planner's Google Benchmark JSON, the paper's claims judged by growth (the ratio and a
// log-log exponent), so that the verdict does not depend on the machine's speed.

#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "harness/claim_table.hpp"
#include "harness/markdown_text.hpp"
#include "harness/paper_comparison.hpp"
#include "harness/paper_figures.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string f(double v, int decimals = 1) { return fixed(v, decimals); }
std::string slurp(const fs::path& p) { return read_text(p); }

}  // namespace

std::string compute_markdown(const fs::path& bench_json) {
  const auto j = nlohmann::json::parse(slurp(bench_json));
  // family -> clusters -> CPU ms
  std::map<std::string, std::map<int, double>> t;
  std::set<int> clusters;
  for (const auto& b : j.at("benchmarks")) {
    if (b.value("run_type", "iteration") != "iteration") continue;
    const std::string name = b.at("name").get<std::string>();
    const auto slash = name.find('/');
    if (slash == std::string::npos) continue;
    const std::string family = name.substr(0, slash);
    const int n = std::stoi(name.substr(slash + 1));
    const std::string unit = b.value("time_unit", "ns");
    const double scale = unit == "ms" ? 1.0 : unit == "us" ? 1e-3 : unit == "s" ? 1e3 : 1e-6;
    t[family][n] = b.at("cpu_time").get<double>() * scale;  // repetitions: the last one
    clusters.insert(n);
  }
  static const std::vector<std::pair<std::string, std::string>> kFamilies = {
      {"BM_BmMcts10", "bm-mcts 10 it"},
      {"BM_BmMcts100", "bm-mcts 100 it"},
      {"BM_BmMcts1000", "bm-mcts 1000 it"},
      {"BM_Nbv", "nbv"},
      {"BM_Fuel", "fuel"},
      {"BM_Tsp", "tsp (2^n)"},
      {"BM_BmMcts10Map", "bm-mcts 10 it, house map"},
      {"BM_FuelMap", "fuel (FUEL's pairwise search), house map"}};
  std::ostringstream md;
  md << "# s8.3-compute: the paper's figures next to ours\n\n"
     << "**Paper** (PARAMETERS.md): " << paper_claim("s8.3-compute") << "\n\n"
     << "Ours: no episodes; this is the decision-time benchmark `bench_planner` "
        "(tests/bench/bench_planner.cpp: synthetic instances, one core), raw output in "
        "`bench_planner.json`. CPU ms per decision against the number of frontier clusters:\n\n"
     << "| planner |";
  for (int n : clusters) md << " " << n << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < clusters.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& [family, label] : kFamilies) {
    if (!t.contains(family)) continue;
    md << "| " << label << " |";
    for (int n : clusters) md << " " << (t[family].contains(n) ? f(t[family][n], 3) : "") << " |";
    md << "\n";
  }
  Checks checks(/*over_runs=*/false);
  {  // TSP-2^n: every 2 more clusters multiply the time by at least 4 (exponential growth).
    const auto& tsp = t["BM_Tsp"];
    int holds = 0, total = 0;
    std::string how = "growth per step:";
    for (auto it = tsp.begin(); it != tsp.end() && std::next(it) != tsp.end(); ++it) {
      const auto nx = std::next(it);
      if (it->first < 6) continue;  // below 6 clusters the timer's resolution dominates
      ++total;
      const double g = nx->second / it->second;
      holds += g >= 4.0;
      how.append(" ").append(std::to_string(it->first)).append("→");  // no + chain: GCC 12
      how.append(std::to_string(nx->first)).append(" ×").append(f(g, 1)).append(";");
    }
    checks.add("TSP-2^n explodes", "each +2 clusters (from 6) multiplies the time by ≥ 4; " + how,
               holds, total);
  }
  // Growth, independent of the machine's speed (issue 13): the ratio of the time at the most
  // clusters to the time at the fewest, and the exponent k of a least-squares fit t ~ n^k on
  // log-log axes. "Flat" is stated as k < 0.5 (slower than the square root of the clusters).
  struct Growth {
    double ratio = kNaN, exponent = kNaN;
    int from = 0, to = 0;
  };
  auto growth = [&](const std::map<int, double>& points) {
    Growth g;
    std::vector<std::pair<double, double>> xy;
    for (const auto& [n, ms] : points)
      if (n > 0 && ms > 0) xy.emplace_back(std::log(static_cast<double>(n)), std::log(ms));
    if (xy.size() < 2) return g;
    g.from = points.begin()->first;
    g.to = points.rbegin()->first;
    g.ratio = points.rbegin()->second / points.begin()->second;
    double mx = 0, my = 0;
    for (const auto& [x, y] : xy) mx += x, my += y;
    mx /= xy.size();
    my /= xy.size();
    double sxy = 0, sxx = 0;
    for (const auto& [x, y] : xy) sxy += (x - mx) * (y - my), sxx += (x - mx) * (x - mx);
    g.exponent = sxx > 0 ? sxy / sxx : kNaN;
    return g;
  };
  md << "\nGrowth with the number of clusters (machine-independent): time at the most clusters / "
        "at the fewest, and the exponent k of a log-log least-squares fit t ~ n^k.\n\n"
        "| planner | clusters | ratio | exponent k |\n|---|---|---|---|\n";
  std::map<std::string, Growth> grown;
  for (const auto& [family, label] : kFamilies) {
    if (!t.contains(family)) continue;
    const Growth g = grown[family] = growth(t[family]);
    md << "| " << label << " | " << g.from << " -> " << g.to << " | x" << f(g.ratio, 1) << " | "
       << f(g.exponent, 2) << " |\n";
  }
  for (const auto& [family, label] : {std::pair<std::string, std::string>{"BM_Nbv", "NBV"},
                                      {"BM_BmMcts10", "BM-MCTS (10 it, the paper's setting)"}}) {
    if (!grown.contains(family) || std::isnan(grown[family].exponent)) continue;
    const Growth& g = grown[family];
    checks.add(label + " stays flat",
               "growth exponent k < 0.5 (k = " + f(g.exponent, 2) + ", x" + f(g.ratio, 1) +
                   " from " + std::to_string(g.from) + " to " + std::to_string(g.to) + " clusters)",
               g.exponent < 0.5 ? 1 : 0, 1);
  }
  // Supp. Fig. 11: FUEL's cost matrix and tour against BM-MCTS's whole search. On the house
  // map (the *Map families: FUEL's map search between every pair of viewpoints, each system's
  // own caches, 3 new clusters per decision) where it was measured; the synthetic instances'
  // straight-line lengths leave FUEL without its searches.
  const bool on_map = grown.contains("BM_FuelMap") && grown.contains("BM_BmMcts10Map");
  const std::string fuel = on_map ? "BM_FuelMap" : "BM_Fuel";
  const std::string ours = on_map ? "BM_BmMcts10Map" : "BM_BmMcts10";
  if (grown.contains(fuel) && grown.contains(ours) && !std::isnan(grown[fuel].exponent) &&
      !std::isnan(grown[ours].exponent)) {
    std::string how = on_map ? "house map, " : "synthetic instances (no map search), ";
    how.append("exponent k of fuel (").append(f(grown[fuel].exponent, 2));
    how.append(", x").append(f(grown[fuel].ratio, 1)).append(") above bm-mcts 10 it's (");
    how.append(f(grown[ours].exponent, 2)).append(", x").append(f(grown[ours].ratio, 1)).append(")");
    checks.add("FUEL's decision time grows faster with the clusters than BM-MCTS's (Supp. Fig. 11)",
               how, grown[fuel].exponent > grown[ours].exponent ? 1 : 0, 1);
  }
  md << checks.markdown();
  return md.str();
}

}  // namespace tabv::harness
