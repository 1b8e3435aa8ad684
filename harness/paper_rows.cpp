#include "harness/paper_rows.hpp"

#include <map>

namespace tabv::harness {

std::string exit_reasons(const std::vector<const SummaryRow*>& rows) {
  std::map<std::string, int> count;
  for (const auto* r : rows) ++count[r->exit_reason];
  std::string s;
  for (const auto& [k, n] : count) s += (s.empty() ? "" : ", ") + k + " ×" + std::to_string(n);
  return s.empty() ? "–" : s;
}

std::vector<const SummaryRow*> ok_rows(const std::vector<SummaryRow>& rows,
                                       const std::function<bool(const SummaryRow&)>& pred) {
  std::vector<const SummaryRow*> out;
  for (const auto& r : rows)
    if (r.status == "ok" && pred(r)) out.push_back(&r);
  return out;
}

}  // namespace tabv::harness
