#include "harness/claim_table.hpp"

namespace tabv::harness {

Checks::Checks(bool over_runs) : over_runs_(over_runs) {
  md_ << "\n## Checks\n\n| claim (paper) | evaluated on our runs | verdict |\n|---|---|---|\n";
}

void Checks::add(const std::string& claim, const std::string& how, int holds, int total) {
  std::string text;
  if (over_runs_) {
    text = claim_all(static_cast<std::size_t>(holds), static_cast<std::size_t>(total), "as stated")
               .text(/*with_test=*/false);
  } else {
    text = total == 0 ? "not evaluated (no data)" : holds == total ? "holds" : "does not hold";
    text += " (" + std::to_string(holds) + " of " + std::to_string(total) + ")";
  }
  md_ << "| " << claim << " | " << how << " | " << text << " |\n";
}

void ClaimTable::add(const std::string& claim, Verdict v) {
  entries_.push_back({claim, "", {std::move(v)}, false, {}});
}

void ClaimTable::add_group(const std::string& claim, const std::string& how,
                           std::vector<std::pair<std::string, Verdict>> parts) {
  Entry e{claim, how, {}, true, {}};
  for (auto& [label, v] : parts) {
    e.labels.push_back(label);
    e.parts.push_back(std::move(v));
  }
  entries_.push_back(std::move(e));
}

std::string ClaimTable::markdown() {
  std::vector<Verdict*> all;
  for (auto& e : entries_)
    for (auto& v : e.parts) all.push_back(&v);
  holm(all);
  std::ostringstream md;
  md << "\n## Checks\n\nEach claim is a test over the runs (README, \"Verdicts\"): holds, does "
        "not hold, or inconclusive (too few runs, or too much spread), Holm-corrected over every "
        "test below at alpha 0.05; effect = ours minus the rival's (or minus the target, or the "
        "later cell minus the earlier one).\n\n"
        "| claim (paper) | test | verdict |\n|---|---|---|\n";
  for (const auto& e : entries_) {
    if (!e.group) {
      md << "| " << e.claim << " | " << e.parts.front().test << " | "
         << e.parts.front().text(/*with_test=*/false) << " |\n";
      continue;
    }
    md << "| " << e.claim << " | " << e.how
       << "; each pair: " << (e.parts.empty() ? std::string("-") : e.parts.front().test) << " | "
       << all_of(e.parts).text(/*with_test=*/false);
    for (std::size_t i = 0; i < e.parts.size(); ++i)
      md << "; " << e.labels[i] << ": " << e.parts[i].text(/*with_test=*/false);
    md << " |\n";
  }
  return md.str();
}

}  // namespace tabv::harness
