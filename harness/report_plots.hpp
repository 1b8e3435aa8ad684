#pragma once
// The report's figures (issue 6): budget heatmaps (Fig. 8(a)-(b)), coverage and remaining
// energy/time over time per planner, compute time and remaining E/T against iterations
// (Fig. 8(c)), decision time against the number of clusters (Supp. Fig. 14).

#include <filesystem>
#include <vector>

#include "harness/report.hpp"

namespace tabv::harness {

/// Draws every figure the cells support (a heatmap needs >= 2 energies and >= 2 times, an
/// iteration plot >= 2 iteration settings, ...). Returns the PNGs written.
std::vector<std::filesystem::path> write_report_plots(const std::vector<Cell>& cells,
                                                      const std::filesystem::path& out);

}  // namespace tabv::harness
