// report and regress over hand-made sweep folders (manifest + run folders), so the statistics
// and the bookkeeping are checked against numbers chosen here.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "harness/atomic_file.hpp"
#include "harness/ceiling.hpp"
#include "harness/experiment_spec.hpp"
#include "harness/regress.hpp"
#include "harness/report.hpp"
#include "harness/report_behaviour.hpp"
#include "harness/csv.hpp"
#include "harness/markdown_text.hpp"
#include "harness/summary_row.hpp"
#include "scenarios/input_error.hpp"
#include "tests/support/temp_dir.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;

struct FakeRun {
  RunParams params;
  std::string status = "ok";  // "missing": no folder at all
  double coverage = 0.9;
  std::vector<std::pair<std::string, double>> metrics = {};  // its metrics.csv (none: no file)
};

// A sweep folder as `sweep` leaves it.
void make_sweep(const fs::path& dir, const std::vector<FakeRun>& runs) {
  nlohmann::json m;
  m["experiment"] = "fake";
  m["spec"] = "name = \"fake\"";
  m["build"] = {{"commit", "test"}, {"build_type", "Release"}};
  m["runs"] = nlohmann::json::array();
  for (const auto& r : runs) {
    m["runs"].push_back({{"run_id", r.params.run_id()}, {"params", r.params.canonical()}});
    if (r.status == "missing") continue;
    const auto rd = dir / "runs" / r.params.run_id();
    fs::create_directories(rd);
    SummaryRow row;
    row.run_id = r.params.run_id();
    row.planner = r.params.planner;
    row.seed = r.params.seed;
    row.energy_budget = r.params.energy;
    row.time_budget = r.params.time;
    row.coverage = r.coverage;
    row.ground_time = 10;
    row.air_time = 5;
    row.modality_ratio = 2;
    row.returned_home = true;
    row.status = r.status;
    write_file_atomically(rd / "summary.csv", summary_csv({row}));
    write_file_atomically(rd / "complete", r.status + "\n");
    if (!r.metrics.empty()) {
      std::string csv = "metric,value\n";
      for (const auto& [name, v] : r.metrics) csv += name + "," + std::to_string(v) + "\n";
      write_file_atomically(rd / "metrics.csv", csv);
    }
  }
  fs::create_directories(dir);
  write_file_atomically(dir / "manifest.json", m.dump());
}

RunParams params(const std::string& planner, double energy, long long seed) {
  return {.scene = "office_partition", .planner = planner, .energy = energy, .time = 100, .seed = seed};
}

TEST(ReportTest, GroupsByCellAndCountsFailuresSeparately) {
  test::TempDir dir;
  make_sweep(dir.path(), {{params("bm-mcts", 200, 1), "ok", 0.8},
                          {params("bm-mcts", 200, 2), "ok", 0.9},
                          {params("bm-mcts", 200, 3), "failed", 0.0},
                          {params("bm-mcts", 300, 1), "ok", 0.7},
                          {params("bm-mcts", 300, 2), "missing", 0.0}});
  auto expected = expected_runs({dir.path()});
  const auto rows = read_rows(expected);
  const auto cells = build_cells(expected, rows);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0].expected, 3);
  EXPECT_EQ(cells[0].ok_rows.size(), 2u);
  EXPECT_EQ(cells[0].failed, 1);
  EXPECT_NEAR(cells[0].metrics.at("coverage").mean, 0.85, 1e-12);  // the failure is not averaged in
  EXPECT_EQ(cells[1].missing, 1);
  EXPECT_EQ(run_report({.folders = {dir.path()}}), 1);  // incomplete: exit 1, report still written
  EXPECT_TRUE(fs::exists(dir.path() / "report" / "cells.csv"));
  EXPECT_TRUE(fs::exists(dir.path() / "report" / "report.md"));
}

// The behaviour table: each cell's runs' metrics.csv rows, mean and n over the ok runs that wrote
// them (a run without the file or the row adds nothing; a failed run is not read), against
// numbers chosen here; the metrics in the order first met.
TEST(ReportTest, BehaviourSummarisesEachCellsMetricsFiles) {
  test::TempDir dir;
  make_sweep(dir.path(), {{params("bm-mcts", 200, 1), "ok", 0.8, {{"goal_abandon_rate", 0.2}, {"low_gain_share", 0.5}}},
                          {params("bm-mcts", 200, 2), "ok", 0.9, {{"goal_abandon_rate", 0.4}}},
                          {params("bm-mcts", 200, 3), "ok", 0.9},
                          {params("bm-mcts", 200, 4), "failed", 0.0, {{"goal_abandon_rate", 9.0}}},
                          {params("bm-mcts", 300, 1), "ok", 0.7, {{"low_gain_share", 0.1}}}});
  auto expected = expected_runs({dir.path()});
  const auto cells = build_cells(expected, read_rows(expected));
  const BehaviourTable t = behaviour_table(cells);
  ASSERT_EQ(t.metrics, (std::vector<std::string>{"goal_abandon_rate", "low_gain_share"}));
  ASSERT_EQ(t.per_cell.size(), 2u);
  EXPECT_EQ(t.per_cell[0].at("goal_abandon_rate").n, 2u);
  EXPECT_NEAR(t.per_cell[0].at("goal_abandon_rate").mean, 0.3, 1e-9);
  EXPECT_EQ(t.per_cell[0].at("low_gain_share").n, 1u);
  EXPECT_EQ(t.per_cell[1].count("goal_abandon_rate"), 0u);
  EXPECT_NEAR(t.per_cell[1].at("low_gain_share").mean, 0.1, 1e-9);
  EXPECT_EQ(run_report({.folders = {dir.path()}}), 1);  // the failed run: incomplete
  const auto csv = parse_csv(read_text(dir.path() / "report" / "behaviour.csv"));
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_EQ(csv.rows[0][csv.column("goal_abandon_rate_n")], "2");
  EXPECT_NEAR(std::stod(csv.rows[0][csv.column("goal_abandon_rate_mean")]), 0.3, 1e-9);
  EXPECT_EQ(csv.rows[1][csv.column("goal_abandon_rate_n")], "0");
  EXPECT_NE(read_text(dir.path() / "report" / "report.md").find("## Behaviour"), std::string::npos);
}

TEST(ReportTest, WithCeilingEachCellsCoverageStandsBesideItsScenesCeiling) {
  // A tiny scene (two rooms) so that its ceiling takes a moment: report --ceiling computes it
  // once for the cell and prints coverage / ceiling, which is checked against the ceiling
  // computed here directly.
  const std::string scene = std::string(TABV_SOURCE_DIR) + "/harness/experiments/scenes/two_rooms.toml";
  RunParams p{.scene = scene, .planner = "bm-mcts", .energy = 40, .time = 600, .seed = 1};
  test::TempDir dir;
  RunParams q = p;
  q.seed = 2;
  make_sweep(dir.path(), {{p, "ok", 0.30}, {q, "ok", 0.40}});
  const fs::path out = dir.path() / "report";
  ASSERT_EQ(run_report({.folders = {dir.path()}, .out = out, .ceiling = true}), 0);
  ASSERT_TRUE(fs::exists(out / "ceiling.csv"));
  std::ifstream in(out / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const double top = compute_ceiling(scene, 1, 40, 600).best().coverage;
  ASSERT_GT(top, 0.0);
  char share[32];
  std::snprintf(share, sizeof(share), "| 35.0 | %.2f | - | - |", 0.35 / top);  // no paper figure here
  EXPECT_NE(md.find("## Ceiling"), std::string::npos);
  EXPECT_NE(md.find(share), std::string::npos) << md;
  // Without the flag, no ceiling section (even with a ceiling.csv left in the folder).
  ASSERT_EQ(run_report({.folders = {dir.path()}, .out = out}), 0);
  std::ifstream again(out / "report.md");
  const std::string plain((std::istreambuf_iterator<char>(again)), std::istreambuf_iterator<char>());
  EXPECT_EQ(plain.find("## Ceiling"), std::string::npos);
}

TEST(ReportTest, CeilingsComputedInChildrenAreTheOnesComputedInProcess) {
  // Three cells of a tiny scene: two children at once give ceiling.csv byte for byte as one
  // process does, in the cells' order, and leave no scratch behind.
  const std::string scene = std::string(TABV_SOURCE_DIR) + "/harness/experiments/scenes/two_rooms.toml";
  test::TempDir dir;
  std::vector<FakeRun> runs;
  for (const double e : {20.0, 40.0, 80.0})
    runs.push_back({{.scene = scene, .planner = "nbv", .energy = e, .time = 600, .seed = 1}});
  make_sweep(dir.path(), runs);
  auto read = [](const fs::path& f) {
    std::ifstream in(f);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  ASSERT_EQ(run_report({.folders = {dir.path()}, .out = dir.path() / "one", .ceiling = true, .jobs = 1}), 0);
  ASSERT_EQ(run_report({.folders = {dir.path()}, .out = dir.path() / "two", .ceiling = true, .jobs = 2}), 0);
  const std::string one = read(dir.path() / "one" / "ceiling.csv");
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 1 + 3 * 4);  // header, 4 routes per cell
  EXPECT_EQ(read(dir.path() / "two" / "ceiling.csv"), one);
  EXPECT_FALSE(fs::exists(dir.path() / "two" / ".ceiling-parts"));
}

TEST(ReportTest, MergesShardFolders) {
  test::TempDir a, b;
  make_sweep(a.path(), {{params("nbv", 200, 1)}, {params("nbv", 200, 2), "missing"}});
  make_sweep(b.path(), {{params("nbv", 200, 2)}});
  auto expected = expected_runs({a.path(), b.path()});
  const auto rows = read_rows(expected);
  const auto cells = build_cells(expected, rows);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].ok_rows.size(), 2u);
  EXPECT_EQ(cells[0].missing, 0);
}

TEST(RegressTest, IdenticalSweepsDoNotRegress) {
  test::TempDir a, b;
  std::vector<FakeRun> runs;
  for (int s = 1; s <= 8; ++s) runs.push_back({params("bm-mcts", 200, s), "ok", 0.8 + 0.01 * s});
  make_sweep(a.path(), runs);
  make_sweep(b.path(), runs);
  const auto r = compare_sweeps({.baseline = a.path(), .current = b.path()});
  EXPECT_FALSE(r.regressed());
  EXPECT_TRUE(r.changed_runs.empty());
}

TEST(RegressTest, ConsistentLargeDropIsARegressionAndTinyOneIsNot) {
  test::TempDir a, b, c;
  std::vector<FakeRun> base, worse, tiny;
  for (int s = 1; s <= 8; ++s) {
    base.push_back({params("bm-mcts", 200, s), "ok", 0.8 + 0.01 * s});
    worse.push_back({params("bm-mcts", 200, s), "ok", 0.7 + 0.01 * s - 0.001 * s});
    tiny.push_back({params("bm-mcts", 200, s), "ok", 0.8 + 0.01 * s - 0.001});
  }
  make_sweep(a.path(), base);
  make_sweep(b.path(), worse);
  make_sweep(c.path(), tiny);
  const auto r = compare_sweeps({.baseline = a.path(), .current = b.path()});
  EXPECT_TRUE(r.regressed());
  EXPECT_EQ(r.changed_runs.size(), 8u);
  // 8 pairs all lower: exact two-sided p = 2/256; significant, but below the effect threshold.
  const auto t = compare_sweeps({.baseline = a.path(), .current = c.path()});
  EXPECT_FALSE(t.regressed());
  EXPECT_EQ(t.changed_runs.size(), 8u);  // the tripwire still sees every changed seed
}

TEST(RegressTest, NewFailuresAreTheirOwnCategory) {
  test::TempDir a, b;
  make_sweep(a.path(), {{params("nbv", 200, 1)}, {params("nbv", 200, 2)}});
  make_sweep(b.path(), {{params("nbv", 200, 1)}, {params("nbv", 200, 2), "failed"}});
  const auto r = compare_sweeps({.baseline = a.path(), .current = b.path()});
  ASSERT_EQ(r.new_failures.size(), 1u);
  EXPECT_TRUE(r.regressed());
  EXPECT_EQ(run_regress({.baseline = a.path(), .current = b.path(), .out = b.path() / "r.md"}), 1);
  EXPECT_TRUE(fs::exists(b.path() / "r.md"));
}

RunParams with_option(RunParams p, const std::string& key, const std::string& value) {
  p.options.push_back({key, value});
  return p;
}

TEST(RegressTest, AcrossOptionsPairsAVariantWithItsBaselineSeedBySeed) {
  test::TempDir a, b;
  std::vector<FakeRun> base, variant;
  // Two cells, 3 seeds each; the variant adds 0.01, 0.02, 0.03 by seed in the first cell and
  // nothing in the second: every one of the 6 paired differences is known here.
  for (long long s = 1; s <= 3; ++s) {
    base.push_back({params("bm-mcts", 200, s), "ok", 0.5});
    base.push_back({params("bm-mcts", 300, s), "ok", 0.6});
    variant.push_back({with_option(params("bm-mcts", 200, s), "bm_mcts.iterations", "400"), "ok",
                       0.5 + 0.01 * static_cast<double>(s)});
    variant.push_back({with_option(params("bm-mcts", 300, s), "bm_mcts.iterations", "400"), "ok", 0.6});
  }
  make_sweep(a.path(), base);
  make_sweep(b.path(), variant);
  // By run id (the default) nothing pairs: the option is part of every id.
  EXPECT_EQ(compare_sweeps({.baseline = a.path(), .current = b.path()}).paired, 0);
  const auto r =
      compare_sweeps({.baseline = a.path(), .current = b.path(), .across_options = true});
  EXPECT_EQ(r.paired, 6);
  EXPECT_TRUE(r.unpaired.empty());
  EXPECT_EQ(r.changed_runs.size(), 3u);  // the run id is not a change: only the first cell's runs
  ASSERT_FALSE(r.overall.empty());
  const OverallChange& coverage = r.overall.front();
  ASSERT_EQ(coverage.metric, "coverage");
  EXPECT_EQ(coverage.pairs, 6u);
  // Differences {0.01, 0.02, 0.03, 0, 0, 0}: mean 0.01, squared deviations summing to 0.0008,
  // sample sd sqrt(0.0008 / 5) = 0.012649, t_{0.975, 5} = 2.570582: half-width 0.013274.
  EXPECT_NEAR(coverage.difference_mean, 0.01, 1e-12);
  EXPECT_NEAR(coverage.ci95_high - coverage.difference_mean, 0.013274, 1e-6);
  EXPECT_NEAR(coverage.difference_mean - coverage.ci95_low, 0.013274, 1e-6);
  EXPECT_NEAR(coverage.baseline_mean, 0.55, 1e-12);
  EXPECT_EQ(run_regress({.baseline = a.path(), .current = b.path(), .out = b.path() / "r.md",
                         .across_options = true}),
            0);
  std::ifstream md(b.path() / "r.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| coverage | 6 |"), std::string::npos);
}

TEST(RegressTest, AcrossOptionsRefusesTwoRunsThatDifferOnlyInOptions) {
  test::TempDir a, b;
  make_sweep(a.path(), {{params("nbv", 200, 1)}});
  // An option axis: two runs of one parameter set, so a baseline run has no unique partner.
  make_sweep(b.path(), {{with_option(params("nbv", 200, 1), "bm_mcts.iterations", "10")},
                        {with_option(params("nbv", 200, 1), "bm_mcts.iterations", "400")}});
  try {
    (void)compare_sweeps({.baseline = a.path(), .current = b.path(), .across_options = true});
    FAIL() << "expected an InputError";
  } catch (const scenarios::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--current"), std::string::npos) << what;
    EXPECT_NE(what.find("differ only in their options"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(b.path() / "regress.md"));
}

}  // namespace
}  // namespace tabv::harness
