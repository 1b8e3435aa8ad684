#include "harness/report_plots.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "harness/csv.hpp"
#include "harness/plot.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;
using Params = std::map<std::string, std::string>;

std::string key_without(const Params& p, const std::set<std::string>& drop) {
  std::string k;
  for (const auto& [name, v] : p)
    if (!drop.count(name)) k += name + "=" + v + " ";
  return k;
}

std::string file_slug(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  while (s.find("__") != std::string::npos) s.replace(s.find("__"), 2, "_");
  return s.substr(0, 120);
}

double num(const std::string& s) { return s.empty() ? std::nan("") : std::stod(s); }

CsvTable read_table(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  return parse_csv(std::string((std::istreambuf_iterator<char>(in)), {}));
}

void budget_heatmaps(const std::vector<Cell>& cells, const fs::path& out,
                     std::vector<fs::path>& pngs) {
  std::map<std::string, std::vector<const Cell*>> groups;
  for (const auto& c : cells) groups[key_without(c.params, {"energy", "time"})].push_back(&c);
  for (const auto& [key, group] : groups) {
    std::set<double> es, ts;
    for (const Cell* c : group) {
      es.insert(num(c->params.at("energy")));
      ts.insert(num(c->params.at("time")));
    }
    if (es.size() < 2 || ts.size() < 2) continue;
    const std::vector<double> ev(es.begin(), es.end()), tv(ts.begin(), ts.end());
    for (const char* metric : {"modality_ratio", "energy_remaining", "time_remaining"}) {
      Heatmap h{.title = std::string(metric) + " — " + key,
                .xlabel = "time budget",
                .ylabel = "energy budget",
                .value_label = metric,
                .xs = tv,
                .ys = ev};
      h.values.assign(ev.size(), std::vector<double>(tv.size(), std::nan("")));
      for (const Cell* c : group) {
        const auto r = std::find(ev.begin(), ev.end(), num(c->params.at("energy"))) - ev.begin();
        const auto col = std::find(tv.begin(), tv.end(), num(c->params.at("time"))) - tv.begin();
        const auto& s = c->metrics.at(metric);
        if (s.n) h.values[r][col] = s.mean;
      }
      const auto png = out / ("heatmap_" + std::string(metric) + "_" + file_slug(key) + ".png");
      if (plot_heatmap(h, png)) pngs.push_back(png);
    }
  }
}

void iteration_plots(const std::vector<Cell>& cells, const fs::path& out,
                     std::vector<fs::path>& pngs) {
  std::map<std::string, std::vector<const Cell*>> groups;
  for (const auto& c : cells) groups[key_without(c.params, {"iterations"})].push_back(&c);
  LinePlot compute{.title = "decision compute time vs iterations (Fig. 8(c))",
                   .xlabel = "max iterations",
                   .ylabel = "plan ms (mean per decision)",
                   .log_x = true};
  LinePlot remaining{.title = "remaining energy / time vs iterations (Fig. 8(c))",
                     .xlabel = "max iterations",
                     .ylabel = "remaining",
                     .log_x = true};
  for (const auto& [key, group] : groups) {
    if (group.size() < 2) continue;
    std::vector<const Cell*> sorted = group;
    std::sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) {
      return num(a->params.at("iterations")) < num(b->params.at("iterations"));
    });
    Series ms{.title = key}, er{.title = "E_r " + key}, tr{.title = "T_r " + key};
    for (const Cell* c : sorted) {
      const double it = num(c->params.at("iterations"));
      auto add = [&](Series& s, const char* m) {
        const auto& st = c->metrics.at(m);
        if (!st.n) return;
        s.x.push_back(it);
        s.y.push_back(st.mean);
        s.err.push_back(st.ci95_high - st.mean);
      };
      add(ms, "plan_ms_mean");
      add(er, "energy_remaining");
      add(tr, "time_remaining");
    }
    compute.series.push_back(ms);
    remaining.series.push_back(er);
    remaining.series.push_back(tr);
  }
  if (compute.series.empty()) return;
  if (plot_lines(compute, out / "iterations_compute.png"))
    pngs.push_back(out / "iterations_compute.png");
  if (plot_lines(remaining, out / "iterations_remaining.png"))
    pngs.push_back(out / "iterations_remaining.png");
}

// Mean of a trajectory column over the ok runs of a cell, on a common time grid.
Series mean_over_time(const Cell& cell, const std::string& column, const std::string& title) {
  constexpr double kStep = 5.0;  // s
  std::map<long, std::pair<double, int>> bins;
  for (const auto& folder : cell.ok_folders) {
    const auto t = read_table(folder / "trajectory.csv");
    const int ct = t.column("t"), cv = t.column(column);
    if (ct < 0 || cv < 0) continue;
    // Sample-and-hold per run so each run adds one value per bin.
    std::map<long, double> run_bins;
    for (const auto& row : t.rows) run_bins[std::lround(num(row[ct]) / kStep)] = num(row[cv]);
    for (const auto& [b, v] : run_bins) {
      bins[b].first += v;
      bins[b].second += 1;
    }
  }
  Series s{.title = title};
  for (const auto& [b, acc] : bins) {
    s.x.push_back(b * kStep);
    s.y.push_back(acc.first / acc.second);
  }
  return s;
}

void over_time_plots(const std::vector<Cell>& cells, const fs::path& out,
                     std::vector<fs::path>& pngs) {
  std::map<std::string, std::vector<const Cell*>> groups;
  for (const auto& c : cells) groups[key_without(c.params, {"planner"})].push_back(&c);
  for (const auto& [key, group] : groups) {
    LinePlot cov{.title = "coverage over time — " + key, .xlabel = "t (s)", .ylabel = "coverage"};
    LinePlot rem{
        .title = "remaining energy and time — " + key, .xlabel = "t (s)", .ylabel = "remaining"};
    for (const Cell* c : group) {
      const auto& planner = c->params.at("planner");
      if (auto s = mean_over_time(*c, "coverage", planner); !s.x.empty()) cov.series.push_back(s);
      if (auto s = mean_over_time(*c, "energy_remaining", "E " + planner); !s.x.empty())
        rem.series.push_back(s);
      if (auto s = mean_over_time(*c, "time_remaining", "T " + planner); !s.x.empty())
        rem.series.push_back(s);
    }
    if (cov.series.empty()) continue;
    const auto slug = file_slug(key);
    if (plot_lines(cov, out / ("coverage_" + slug + ".png")))
      pngs.push_back(out / ("coverage_" + slug + ".png"));
    if (plot_lines(rem, out / ("remaining_" + slug + ".png")))
      pngs.push_back(out / ("remaining_" + slug + ".png"));
  }
}

void decision_time_plot(const std::vector<Cell>& cells, const fs::path& out,
                        std::vector<fs::path>& pngs) {
  std::map<std::string, std::map<int, std::pair<double, int>>>
      by_planner;  // planner -> clusters -> (sum ms, n)
  for (const auto& c : cells)
    for (const auto& folder : c.ok_folders) {
      const auto t = read_table(folder / "decisions.csv");
      const int cc = t.column("clusters"), cm = t.column("plan_ms");
      if (cc < 0 || cm < 0) continue;
      for (const auto& row : t.rows) {
        auto& acc = by_planner[c.params.at("planner")][static_cast<int>(num(row[cc]))];
        acc.first += num(row[cm]);
        acc.second += 1;
      }
    }
  LinePlot p{.title = "decision time vs number of clusters (Supp. Fig. 14)",
             .xlabel = "frontier clusters",
             .ylabel = "plan ms (mean)"};
  for (const auto& [planner, bins] : by_planner) {
    Series s{.title = planner};
    for (const auto& [n, acc] : bins) {
      s.x.push_back(n);
      s.y.push_back(acc.first / acc.second);
    }
    p.series.push_back(s);
  }
  if (!p.series.empty() && plot_lines(p, out / "decision_time_vs_clusters.png"))
    pngs.push_back(out / "decision_time_vs_clusters.png");
}

}  // namespace

std::vector<fs::path> write_report_plots(const std::vector<Cell>& cells, const fs::path& out) {
  std::vector<fs::path> pngs;
  budget_heatmaps(cells, out, pngs);
  iteration_plots(cells, out, pngs);
  over_time_plots(cells, out, pngs);
  decision_time_plot(cells, out, pngs);
  return pngs;
}

}  // namespace tabv::harness
