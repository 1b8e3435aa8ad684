#pragma once
// `tabvbench report DIR... [--out DIR/report]` (issue 6): groups a sweep's runs by cell (every
// parameter but the seed), writes cells.csv and report.md with n, mean, std and a 95% CI per
// metric, and PNG plots. Missing, failed and timed-out runs are counted per cell, never
// averaged away. Several folders (the shards of one sweep) are merged and checked against
// their manifests' expected run lists.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "harness/stats.hpp"
#include "harness/summary_row.hpp"

namespace tabv::harness {

/// A run the manifests expect: its id and parameters ("key=value;..." as RunParams::canonical).
struct ExpectedRun {
  std::string run_id;
  std::map<std::string, std::string> params;
  std::filesystem::path folder;                ///< the sweep folder it belongs to
  std::vector<std::filesystem::path> also_in;  ///< other folders whose manifests list it
};

/// The expected runs of one sweep, from every manifest in `folders` (all shards). Throws
/// scenarios::InputError if a folder has no manifest or the manifests name different experiments.
[[nodiscard]] std::vector<ExpectedRun> expected_runs(
    const std::vector<std::filesystem::path>& folders);

/// A value as report.md prints it: 4 significant digits ("" for NaN).
[[nodiscard]] std::string report_number(double v);

/// The metrics summarised per cell, in report order.
[[nodiscard]] const std::vector<std::string>& report_metrics();
/// A metric's value in a row (NaN when undefined, e.g. modality_ratio without flight).
[[nodiscard]] double metric_value(const SummaryRow& row, const std::string& metric);

struct Cell {
  std::map<std::string, std::string> params;  ///< every parameter but seed
  std::vector<SummaryRow> ok_rows;
  std::vector<std::filesystem::path> ok_folders;  ///< run folders of ok_rows (trajectories)
  int expected = 0, failed = 0, timeout = 0, missing = 0;
  std::map<std::string, Summary> metrics;  ///< over ok runs
};

/// The cell key of a run: its parameters without the seed.
[[nodiscard]] std::string cell_key(const std::map<std::string, std::string>& params);

/// Groups rows (matched to expected runs by run_id) into cells, in expected order.
[[nodiscard]] std::vector<Cell> build_cells(const std::vector<ExpectedRun>& expected,
                                            const std::map<std::string, SummaryRow>& rows);

/// Reads every expected run's summary row that exists (key: run_id), looking for each run in
/// every folder whose manifest lists it (a run re-run in another shard folder still counts), and
/// points each run's `folder` at the one its finished row came from.
[[nodiscard]] std::map<std::string, SummaryRow> read_rows(std::vector<ExpectedRun>& expected);

struct ReportOptions {
  std::vector<std::filesystem::path> folders;
  std::filesystem::path out;  ///< default: <first folder>/report
  /// Also the ceiling of every cell's scene and budget (harness/ceiling.hpp: ceiling.csv, and
  /// report.md's ceiling section with each cell's coverage as a share of it). Off by default:
  /// 30-60 s per large-house cell.
  bool ceiling = false;
  int jobs = 0;  ///< ceilings computed at once (forked children); 0: the number of cores
};

/// Writes cells.csv, report.md and plots. Returns 0, or 1 when a run is missing or failed.
int run_report(const ReportOptions& options);

}  // namespace tabv::harness
