#include "harness/report_behaviour.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "harness/csv.hpp"
#include "harness/run_traces.hpp"

namespace tabv::harness {
BehaviourTable behaviour_table(const std::vector<Cell>& cells) {
  BehaviourTable t;
  for (const Cell& cell : cells) {
    std::map<std::string, std::vector<double>> values;
    for (const auto& folder : cell.ok_folders)
      for (const auto& [name, v] : run_metrics(folder)) {
        if (std::find(t.metrics.begin(), t.metrics.end(), name) == t.metrics.end())
          t.metrics.push_back(name);
        if (std::isfinite(v)) values[name].push_back(v);
      }
    std::map<std::string, Summary> summaries;
    for (const auto& [name, v] : values) summaries[name] = summarize(v);
    t.per_cell.push_back(std::move(summaries));
  }
  return t;
}

std::string behaviour_csv(const std::vector<Cell>& cells, const BehaviourTable& t,
                          const std::vector<std::string>& param_cols) {
  std::vector<std::string> header = param_cols;
  for (const auto& m : t.metrics)
    for (const char* s : {"_n", "_mean", "_ci95_low", "_ci95_high"}) header.push_back(m + s);
  std::string csv = csv_line(header) + "\n";
  for (std::size_t c = 0; c < cells.size(); ++c) {
    std::vector<std::string> f;
    for (const auto& p : param_cols)
      f.push_back(csv_field(cells[c].params.count(p) ? cells[c].params.at(p) : ""));
    for (const auto& m : t.metrics) {
      const auto it = t.per_cell[c].find(m);
      if (it == t.per_cell[c].end()) {
        f.insert(f.end(), {"0", "", "", ""});
        continue;
      }
      const Summary& s = it->second;
      f.push_back(std::to_string(s.n));
      for (double v : {s.mean, s.ci95_low, s.ci95_high}) f.push_back(csv_number(v));
    }
    csv += csv_line(f) + "\n";
  }
  return csv;
}

std::string behaviour_markdown(const std::vector<Cell>& cells, const BehaviourTable& t,
                               const std::vector<std::string>& extra) {
  if (t.metrics.empty()) return "";
  std::ostringstream md;
  md << "\n## Behaviour\n\nEach run's `metrics.csv` (README \"A short tour of the CLI\"), per cell: "
        "mean ± half-width of the 95% confidence interval over the ok runs that wrote it "
        "(`behaviour.csv`).\n\n| scene | planner | E | T |";
  for (const auto& k : extra) md << " " << k << " |";
  for (const auto& m : t.metrics) md << " " << m << " |";
  md << "\n|---|---|---|---|";
  for (std::size_t i = 0; i < extra.size() + t.metrics.size(); ++i) md << "---|";
  md << "\n";
  for (std::size_t c = 0; c < cells.size(); ++c) {
    auto p = [&](const std::string& k) {
      return cells[c].params.count(k) ? cells[c].params.at(k) : std::string();
    };
    md << "| " << p("scene") << " | " << p("planner") << " | " << p("energy") << " | " << p("time")
       << " |";
    for (const auto& k : extra) md << " " << p(k) << " |";
    for (const auto& m : t.metrics) {
      const auto it = t.per_cell[c].find(m);
      if (it == t.per_cell[c].end()) {
        md << " – |";
        continue;
      }
      const Summary& s = it->second;
      const std::string half = s.n > 1 ? " ± " + report_number(s.ci95_high - s.mean) : "";
      md << " " << report_number(s.mean) << half << " |";
    }
    md << "\n";
  }
  return md.str();
}

}  // namespace tabv::harness
