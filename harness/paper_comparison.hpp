#pragma once
// paper.md of `tabvbench reproduce` (README, CLI tour): the paper's reported figures
// (harness/paper_figures.hpp, from PARAMETERS.md) next to ours, and the paper's stated trends
// evaluated on our cells as checks ("holds", "partly (k of m)", "does not hold").

#include <filesystem>
#include <string>

namespace tabv::harness {

/// The Markdown comparison for experiment `id` (an id of PARAMETERS.md that runs episodes) from
/// a report folder written by run_report: its cells.csv and summary.csv are all it reads, so a
/// hand-made folder works too. `spec_label` names the spec that ran (shown in the header).
/// Throws std::runtime_error when cells.csv is missing or malformed.
[[nodiscard]] std::string paper_markdown(const std::string& id,
                                         const std::filesystem::path& report_dir,
                                         const std::string& spec_label);

/// The Markdown comparison for s8.3-compute (harness/compute_comparison.cpp) from bench_planner's Google Benchmark JSON
/// (`--benchmark_out_format=json`): decision CPU time against clusters per planner, and the
/// paper's claims (TSP-2^n explodes, NBV and BM-MCTS stay flat) as checks.
[[nodiscard]] std::string compute_markdown(const std::filesystem::path& bench_json);

}  // namespace tabv::harness
