#pragma once
// The summary rows paper.md judges (issue 13): the ok runs of a cell, and how they ended.

#include <functional>
#include <string>
#include <vector>

#include "harness/summary_row.hpp"

namespace tabv::harness {

/// "no_clusters ×2, budget_return ×1" ("–" for none).
[[nodiscard]] std::string exit_reasons(const std::vector<const SummaryRow*>& rows);

/// The rows with status ok for which `pred` holds.
[[nodiscard]] std::vector<const SummaryRow*> ok_rows(
    const std::vector<SummaryRow>& rows, const std::function<bool(const SummaryRow&)>& pred);

}  // namespace tabv::harness
