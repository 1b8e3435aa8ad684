#include "harness/gallery.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>

#include "harness/csv.hpp"
#include "harness/markdown_text.hpp"
#include "harness/paper_figures.hpp"
#include "harness/summary_row.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;

/// paper.md's "## Checks" section (without its heading), or "".
std::string checks_of(const fs::path& paper_md) {
  if (!fs::exists(paper_md)) return "";
  const std::string text = read_text(paper_md);
  const auto at = text.find("## Checks");
  if (at == std::string::npos) return "";
  const auto body = text.find('\n', at);
  const auto next = text.find("\n## ", body);
  return text.substr(body + 1, next == std::string::npos ? std::string::npos : next - body);
}

/// The report's plots worth a glance, at most `limit`: coverage curves first, then the rest
/// in name order (heatmaps, Fig. 7(e), decision time).
std::vector<std::string> plots_of(const fs::path& report, std::size_t limit) {
  std::vector<std::string> coverage, other;
  if (!fs::is_directory(report)) return {};
  for (const auto& e : fs::directory_iterator(report)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".png") continue;
    (name.rfind("coverage", 0) == 0 ? coverage : other).push_back(name);
  }
  std::sort(coverage.begin(), coverage.end());
  std::sort(other.begin(), other.end());
  coverage.insert(coverage.end(), other.begin(), other.end());
  if (coverage.size() > limit) coverage.resize(limit);
  return coverage;
}

/// One run per (scene, energy, time): bm-mcts where it ran (else the first planner), the
/// smallest seed; its final.png path relative to the experiment folder, with a caption.
std::vector<std::pair<std::string, std::string>> finals_of(const fs::path& dir) {
  const fs::path summary = dir / "summary.csv";
  if (!fs::exists(summary)) return {};
  std::map<std::tuple<std::string, double, double>, SummaryRow> pick;
  try {
    const CsvTable t = parse_csv(read_text(summary));
    for (const auto& values : t.rows) {
      const SummaryRow r = parse_summary_row(t.header, values);
      if (r.status != "ok" || !fs::exists(dir / "runs" / r.run_id / "final.png")) continue;
      const auto key = std::make_tuple(r.scene, r.energy_budget, r.time_budget);
      const auto it = pick.find(key);
      const auto better = [](const SummaryRow& a, const SummaryRow& b) {
        return std::make_tuple(a.planner != "bm-mcts", a.planner, a.seed) <
               std::make_tuple(b.planner != "bm-mcts", b.planner, b.seed);
      };
      if (it == pick.end() || better(r, it->second)) pick[key] = r;
    }
  } catch (const std::exception&) {
    return {};
  }
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [key, r] : pick)
    out.emplace_back("runs/" + r.run_id + "/final.png",
                     r.scene + ", E" + fixed(r.energy_budget, 0) + "/T" + fixed(r.time_budget, 0) +
                         ", " + r.planner + " seed " + std::to_string(r.seed) + ": coverage " +
                         fixed(100 * r.coverage) + " %");
  return out;
}

}  // namespace

std::string gallery_markdown(const fs::path& out, const std::vector<std::string>& ids) {
  std::ostringstream md;
  md << "# Gallery: the paper beside ours\n\n"
        "Gao et al., RA-L 2025. For each experiment: what the paper reports (PARAMETERS.md), our "
        "verdicts on it (tests over seeds, README \"Verdicts\"; from its paper.md), a few of its "
        "report's plots and one rendered final.png per budget case (bm-mcts, the first seed). "
        "Written by `tabvbench reproduce all`.\n";
  for (const auto& id : ids) {
    const fs::path dir = out / id;
    if (!fs::is_directory(dir)) continue;
    md << "\n## " << id << "\n\n**Paper**: " << paper_claim(id) << "\n\n";
    const std::string checks = checks_of(dir / "paper.md");
    md << (checks.empty() ? std::string("(no checks: see paper.md)\n") : checks) << "\n";
    for (const auto& png : plots_of(dir / "report", 2))
      md << "![" << png << "](" << id << "/report/" << png << ")\n";
    // At most four cases (fig8-budgets has 16 cells): a modest checked-in copy.
    const auto finals = finals_of(dir);
    for (std::size_t i = 0; i < finals.size() && i < 4; ++i)
      md << "\n![" << finals[i].second << "](" << id << "/" << finals[i].first << ")\n*"
         << finals[i].second << "*\n";
  }
  return md.str();
}

}  // namespace tabv::harness
