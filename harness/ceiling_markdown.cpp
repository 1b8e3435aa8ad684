#include "harness/ceiling_markdown.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "harness/csv.hpp"
#include "harness/paper_figures.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;

CsvTable read(const fs::path& file) {
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse_csv(text);
}

std::string f(double v, int decimals = 1) {
  if (std::isnan(v)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

double number(const std::vector<std::string>& row, int column) {
  return column >= 0 && column < static_cast<int>(row.size()) && !row[column].empty()
             ? std::stod(row[column])
             : std::nan("");
}

}  // namespace

std::string ceiling_markdown(const fs::path& report_dir) {
  if (!fs::exists(report_dir / "ceiling.csv")) return "";
  const CsvTable t = read(report_dir / "ceiling.csv");
  const int scene = t.column("scene"), e = t.column("energy_budget"), tm = t.column("time_budget"),
            route = t.column("route"), cov = t.column("coverage");
  if (scene < 0 || e < 0 || tm < 0 || route < 0 || cov < 0) return "";
  std::map<std::tuple<std::string, double, double>, std::map<std::string, double>> ceil;
  for (const auto& r : t.rows)
    ceil[{r[scene], std::stod(r[e]), std::stod(r[tm])}][r[route]] = std::stod(r[cov]);
  std::ostringstream md;
  md << "\n## Ceiling: the best preset route within the same budget\n\n"
        "`tabvbench ceiling` (README): the best of a flown tour, a rolled tour of home's floor and "
        "the two in turn, home to home, swept at full speed with the robot's sensor and map. A "
        "planner that does not come home (fuel: it explores until a resource is used up, as the "
        "paper's FUEL) can go beyond this home-to-home bound.\n\n"
        "| scene | budget | flown | rolled | rolled, then flown | ceiling "
        "|\n|---|---|---|---|---|---|\n";
  for (const auto& [k, routes] : ceil) {
    const auto& v = routes;  // a plain reference: clang 14 cannot capture a structured binding
    const auto get = [&](const char* n) {
      return v.contains(n) ? f(100 * v.at(n)) : std::string("-");
    };
    md << "| " << std::get<0>(k) << " | E" << f(std::get<1>(k), 0) << ", T" << f(std::get<2>(k), 0)
       << " | " << get("aerial") << " | " << get("terrestrial") << " | " << get("bimodal") << " | "
       << get("ceiling") << " |\n";
  }
  md << "\n| scene | budget | planner | coverage % (ours) | ours / ceiling | paper % | paper above "
        "the ceiling |\n|---|---|---|---|---|---|---|\n";
  const CsvTable cells = read(report_dir / "cells.csv");
  const int c_scene = cells.column("scene"), c_planner = cells.column("planner"),
            c_e = cells.column("energy"), c_t = cells.column("time"),
            c_cov = cells.column("coverage_mean");
  if (c_scene < 0 || c_planner < 0) return md.str();
  for (const auto& row : cells.rows) {
    const double energy = number(row, c_e), time_s = number(row, c_t),
                 coverage = number(row, c_cov);
    const auto it = ceil.find({row[c_scene], energy, time_s});
    if (it == ceil.end() || !it->second.contains("ceiling")) continue;
    const double top = it->second.at("ceiling");
    std::string paper = "-", above = "-";
    for (const auto& pe : paper_tables_1_2())
      if (row[c_scene] == kPaperTablesScene && pe.planner == row[c_planner] && std::abs(pe.energy_budget - energy) < 1e-9 &&
          std::abs(pe.time_budget - time_s) < 1e-9) {
        paper = f(pe.coverage_pct);
        above = pe.coverage_pct / 100.0 > top
                    ? "yes, " + f(pe.coverage_pct / (100.0 * top), 2) + "x"
                    : "no";
      }
    md << "| " << row[c_scene] << " | E" << f(energy, 0) << ", T" << f(time_s, 0) << " | "
       << row[c_planner] << " | " << f(100 * coverage) << " | "
       << (top > 0 ? f(coverage / top, 2) : std::string("-")) << " | " << paper << " | " << above
       << " |\n";
  }
  return md.str();
}

}  // namespace tabv::harness
