#pragma once
// s8.3-decision's paper.md section (issue 13): NBV, TSP-2^n and BM-MCTS on the single-path scene
// with its elevated region, and the paper's claims on them (NBV runs out of energy; TSP and
// BM-MCTS cover the elevated region, get home and finish).

#include <filesystem>
#include <sstream>
#include <vector>

#include "harness/summary_row.hpp"

namespace tabv::harness {

/// Appends the table and the checks; `report_dir`'s sweep folder holds the runs (metrics.csv).
void s8_3_decision(std::ostringstream& md, const std::vector<SummaryRow>& rows,
                   const std::filesystem::path& report_dir);

}  // namespace tabv::harness
