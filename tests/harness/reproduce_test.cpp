// `tabvbench reproduce` (CONTRACTS.md): the checked-in specs of every experiment id, paper.md
// over hand-made report folders (the paper's numbers next to chosen ones, trends as checks), and
// the real command: an unknown target, and one small experiment end to end.

#include "harness/reproduce.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include "harness/atomic_file.hpp"
#include "harness/experiment_spec.hpp"
#include "harness/gallery.hpp"
#include "harness/paper_comparison.hpp"
#include "harness/summary_row.hpp"
#include "harness/sweep.hpp"
#include "tests/support/tabvbench_cli.hpp"
#include "tests/support/temp_dir.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

const fs::path kExperiments = fs::path(TABV_SOURCE_DIR) / "harness" / "experiments";

using test::run_tabvbench;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

TEST(ReproduceTest, UnknownTargetExitsTwoWithOneLineNamingTheIdsAndWritesNothing) {
  TempDir dir;
  const auto out = dir.path() / "out";
  const auto r = run_tabvbench("reproduce fig99 --quick --out " + out.string(), dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
  for (const auto& id : reproduce_ids()) EXPECT_TRUE(contains(r.stderr_text, id)) << r.stderr_text;
  EXPECT_TRUE(contains(r.stderr_text, "fig99")) << r.stderr_text;
  EXPECT_FALSE(fs::exists(out));
}

TEST(ReproduceTest, SpecsAreFoundFromTheBuildFolder) {
  const auto found = experiments_dir_for(fs::path(TABV_BINARY_DIR) / "tabvbench");
  EXPECT_TRUE(fs::equivalent(found, kExperiments)) << found;
}

TEST(ReproduceTest, EveryIdHasAFullAndAQuickSpecThatParseAndNameKnownScenesAndPlanners) {
  const auto vocabulary = default_vocabulary();
  const std::set<std::string> scenes(vocabulary.builtin_scenes.begin(),
                                     vocabulary.builtin_scenes.end());
  for (const auto& id : reproduce_ids()) {
    if (id == "s8.3-compute") continue;  // the decision-time benchmark, no spec
    std::size_t full_runs = 0;
    for (bool quick : {false, true}) {
      const auto file = reproduce_spec(kExperiments, id, quick);
      ExperimentSpec spec;
      ASSERT_NO_THROW(spec = load_experiment_spec(file, vocabulary)) << file;
      EXPECT_TRUE(spec.name.starts_with(id)) << file;
      for (const auto& s : spec.scenes) EXPECT_TRUE(scenes.contains(s)) << file << ": " << s;
      if (!quick)
        full_runs = spec.expand().size();
      else
        EXPECT_LT(spec.expand().size(), full_runs) << id << ": the quick variant is not smaller";
    }
  }
}

TEST(ReproduceTest, FullSpecsHaveThePapersBudgetsAndRunCounts) {
  const auto v = default_vocabulary();
  const auto table = load_experiment_spec(reproduce_spec(kExperiments, "table1-2", false), v);
  EXPECT_EQ(table.scenes, std::vector<std::string>{"large_two_story"});
  EXPECT_EQ(table.planners.size(), 5u);
  // The paper's two budget cases ([[cases]]), not the four of a product; five seeds each.
  EXPECT_EQ(table.budgets(), (std::vector<std::pair<double, double>>{{300, 400}, {800, 100}}));
  EXPECT_EQ(table.seeds.size(), 5u);
  EXPECT_EQ(table.expand().size(), 5u * 2u * 5u);
  const auto iters =
      load_experiment_spec(reproduce_spec(kExperiments, "fig8-iterations", false), v);
  EXPECT_EQ(iters.iterations, (std::vector<int>{1, 10, 100, 1000}));
  EXPECT_EQ(iters.seeds.size(), 10u);
  const auto budgets = load_experiment_spec(reproduce_spec(kExperiments, "fig8-budgets", false), v);
  EXPECT_EQ(budgets.seeds.size(), 5u);
  EXPECT_GE(budgets.energies.size() * budgets.times.size(), 4u);
  const auto s6 = load_experiment_spec(reproduce_spec(kExperiments, "s6-extreme", true), v);
  EXPECT_EQ(s6.energies, std::vector<double>{25});
  EXPECT_EQ(s6.times, std::vector<double>{30});
  const auto s7 = load_experiment_spec(reproduce_spec(kExperiments, "s7-large-house", false), v);
  EXPECT_EQ(s7.energies, std::vector<double>{900});
  EXPECT_EQ(s7.times, std::vector<double>{900});
}

// A report folder by hand: cells.csv with the columns paper.md reads, summary.csv from rows.
void write_cells(const fs::path& dir, const std::string& header,
                 const std::vector<std::string>& rows) {
  fs::create_directories(dir);
  std::string text = header + "\n";
  for (const auto& r : rows) text += r + "\n";
  write_file_atomically(dir / "cells.csv", text);
}

/// The line of `md` from the first occurrence of `key` to its end ("" if absent).
std::string line_from(const std::string& md, const std::string& key) {
  const auto at = md.find(key);
  return at == std::string::npos ? std::string() : md.substr(at, md.find('\n', at) - at);
}

TEST(PaperMarkdownTest, TablesOneAndTwoShowThePapersNumbersNextToOurs) {
  TempDir dir;
  const std::string header =
      "scene,planner,energy,time,iterations,expected,ok,failed,timeout,missing,coverage_n,coverage_"
      "mean,"
      "energy_used_n,energy_used_mean,time_used_n,time_used_mean";
  write_cells(dir.path(), header,
              {"large_two_story,bm-mcts,300,400,0,1,1,0,0,0,1,0.877,1,290,1,51",
               "large_two_story,ugv-cross,300,400,0,1,1,0,0,0,1,0.5,1,200,1,60",
               "large_two_story,fuel,800,100,0,1,0,1,0,0,0,,0,,0,"});
  write_file_atomically(dir.path() / "summary.csv", summary_csv({}));
  const std::string md = paper_markdown("table1-2", dir.path(), "table1-2.toml");
  for (const char* paper : {"93.2", "282*", "48", "65.1", "300*", "92.1", "236*", "94.6", "460",
                            "94*", "61.5", "66.4", "58.4", "95.4", "energy shortage"})
    EXPECT_TRUE(contains(md, paper)) << paper << "\n" << md;
  // FUEL's energy and time from Table 1; where Tables 1 and 2 disagree (BM-MCTS's case 1 time)
  // both are shown.
  EXPECT_TRUE(contains(line_from(md, "| E300, T400 | fuel |"), "| 300* |")) << md;
  EXPECT_TRUE(contains(line_from(md, "| E300, T400 | fuel |"), "| 48 |")) << md;
  EXPECT_TRUE(contains(line_from(md, "| E800, T100 | fuel |"), "| 100* |")) << md;
  EXPECT_TRUE(contains(line_from(md, "| E300, T400 | bm-mcts |"), "| 48 (Table 1: 152) |")) << md;
  EXPECT_FALSE(contains(md, "not given")) << md;
  EXPECT_TRUE(contains(md, "87.7")) << md;  // ours, as a percentage
  EXPECT_TRUE(contains(md, "290*")) << md;  // >= 95% of E = 300 used
  EXPECT_TRUE(contains(md, "not run")) << md;
  // No runs in summary.csv: every claim is a test that has nothing to test.
  EXPECT_TRUE(contains(md, "| inconclusive (")) << md;
  EXPECT_FALSE(contains(md, "| holds (")) << md;
}

// Issue 13: the claims of Tables 1-2 as tests over 5 seeds. Case 1: BM-MCTS 0.50-0.54 against
// rivals at 0.30-0.34 (at least as much: holds), all home; case 2: BM-MCTS ties UAV-only
// (holds), is 0.2 under FUEL (about equal: does not hold), one ground rival has only 3 runs
// (inconclusive: too few), and the level is judged against the ceiling the paper exceeds.
TEST(PaperMarkdownTest, TablesOneAndTwoClaimsAreTestsOverTheSeeds) {
  TempDir dir;
  write_cells(dir.path(), "scene,planner,energy,time,expected,ok,failed,timeout,missing", {});
  std::vector<SummaryRow> rows;
  auto add = [&](const std::string& planner, double e, double t, std::vector<double> coverage) {
    for (std::size_t i = 0; i < coverage.size(); ++i) {
      SummaryRow r;
      r.run_id = planner + "_" + std::to_string(static_cast<int>(e)) + "_s" + std::to_string(i);
      r.scene = "large_two_story";
      r.planner = planner;
      r.seed = static_cast<long long>(i);
      r.energy_budget = e;
      r.time_budget = t;
      r.coverage = coverage[i];
      r.returned_home = true;
      rows.push_back(r);
    }
  };
  const std::vector<double> high = {0.50, 0.51, 0.52, 0.53, 0.54}, low = {0.30, 0.31, 0.32, 0.33, 0.34};
  add("bm-mcts", 300, 400, high);
  for (const char* rival : {"fuel", "uav-only", "ugv-only", "ugv-cross"}) add(rival, 300, 400, low);
  add("bm-mcts", 800, 100, {0.70, 0.69, 0.71, 0.70, 0.70});
  add("uav-only", 800, 100, {0.69, 0.70, 0.70, 0.71, 0.70});
  add("fuel", 800, 100, {0.90, 0.91, 0.89, 0.90, 0.90});
  add("ugv-only", 800, 100, {0.30, 0.31, 0.29});
  add("ugv-cross", 800, 100, low);
  write_file_atomically(dir.path() / "summary.csv", summary_csv(rows));
  write_file_atomically(dir.path() / "ceiling.csv",
                        "scene,energy_budget,time_budget,route,coverage\n"
                        "large_two_story,800,100,ceiling,0.703\n");
  const std::string md = paper_markdown("table1-2", dir.path(), "table1-2.toml");
  auto line_of = [&](const std::string& key) { return line_from(md, key); };
  EXPECT_TRUE(contains(line_of("at least as much as ugv-cross"), "| holds (")) << md;
  EXPECT_TRUE(contains(line_of("E300, T400: BM-MCTS returns home"), "| holds (")) << md;
  EXPECT_TRUE(contains(line_of("case E300, T400: BM-MCTS covers 93.2"), "| does not hold (")) << md;
  EXPECT_TRUE(contains(line_of("UAV-only cover about the same"), "| holds (")) << md;
  EXPECT_TRUE(contains(line_of("FUEL cover about the same"), "| does not hold (")) << md;
  EXPECT_TRUE(contains(line_of("more than ugv-only"), "| inconclusive (")) << md;
  EXPECT_TRUE(contains(line_of("more than ugv-only"), "too few runs")) << md;
  EXPECT_TRUE(contains(line_of("more than ugv-cross"), "| holds (")) << md;
  const std::string level = line_of("case E800, T100: BM-MCTS covers 94.6");
  EXPECT_TRUE(contains(level, "ceiling 0.703")) << md;
  EXPECT_TRUE(contains(level, "| holds (")) << md;
}

TEST(PaperMarkdownTest, TheCeilingSitsBesideTheTableWithThePapersNumbersAboveIt) {
  TempDir dir;
  const std::string header =
      "scene,planner,energy,time,iterations,expected,ok,failed,timeout,missing,coverage_n,coverage_"
      "mean";
  write_cells(dir.path(), header,
              {"large_two_story,bm-mcts,300,400,0,1,1,0,0,0,1,0.25",
               "large_two_story,ugv-only,300,400,0,1,1,0,0,0,1,0.20"});
  write_file_atomically(dir.path() / "summary.csv", summary_csv({}));
  const std::string none = paper_markdown("table1-2", dir.path(), "table1-2.toml");
  EXPECT_FALSE(contains(none, "## Ceiling")) << "no ceiling.csv, no section";
  write_file_atomically(
      dir.path() / "ceiling.csv",
      "scene,scene_seed,energy_budget,time_budget,route,coverage,length_m,time_s,energy\n"
      "large_two_story,1,300,400,aerial,0.25,40,42,294\n"
      "large_two_story,1,300,400,terrestrial,0.5,129,258,258\n"
      "large_two_story,1,300,400,bimodal,0.4,100,200,226\n"
      "large_two_story,1,300,400,ceiling,0.5,129,258,258\n");
  const std::string md = paper_markdown("table1-2", dir.path(), "table1-2.toml");
  EXPECT_TRUE(contains(md, "| large_two_story | E300, T400 | 25.0 | 50.0 | 40.0 | 50.0 |")) << md;
  // Ours as a share of the ceiling; the paper's 93.2 % is 1.86x the ceiling, 61.5 % 1.23x.
  EXPECT_TRUE(contains(md, "| bm-mcts | 25.0 | 0.50 | 93.2 | yes, 1.86x |")) << md;
  EXPECT_TRUE(contains(md, "| ugv-only | 20.0 | 0.40 | 61.5 | yes, 1.23x |")) << md;
}

// Fig. 8's trends as tests over the runs of neighbouring cells (issue 13), 5 runs a cell.
// Ratio rises with T (holds, the last cell never flew: infinite), but not as E shrinks (does
// not hold); E left rises with T, T left with E.
TEST(PaperMarkdownTest, BudgetTrendsAreTestsOverNeighbouringCells) {
  TempDir dir;
  const std::string header =
      "scene,planner,energy,time,iterations,expected,ok,failed,timeout,missing,modality_ratio_n,"
      "modality_ratio_mean,energy_remaining_n,energy_remaining_mean,time_remaining_n,time_"
      "remaining_mean";
  write_cells(dir.path(), header,
              {"office_partition,bm-mcts,200,100,0,5,5,0,0,0,5,1.0,5,10,5,5",
               "office_partition,bm-mcts,200,400,0,5,5,0,0,0,5,3.0,5,40,5,50",
               "office_partition,bm-mcts,500,100,0,5,5,0,0,0,5,2.0,5,30,5,9",
               "office_partition,bm-mcts,500,400,0,5,5,0,0,0,0,,5,90,5,80"});
  std::vector<SummaryRow> rows;
  auto cell = [&](double e, double t, std::optional<double> ratio, double e_left, double t_left) {
    for (int i = 0; i < 5; ++i) {
      SummaryRow r;
      r.run_id = "c" + std::to_string(static_cast<int>(e)) + "_" + std::to_string(static_cast<int>(t)) +
                 "_s" + std::to_string(i);
      r.scene = "office_partition";
      r.planner = "bm-mcts";
      r.seed = i;
      r.energy_budget = e;
      r.time_budget = t;
      const double jitter = 0.01 * (i - 2);
      if (ratio) r.modality_ratio = *ratio + jitter;
      r.ground_time = 10;
      r.air_time = ratio ? 10 / (*ratio + jitter) : 0;
      r.energy_remaining = e_left + jitter;
      r.time_remaining = t_left + jitter;
      rows.push_back(r);
    }
  };
  cell(200, 100, 1.0, 10, 5);
  cell(200, 400, 3.0, 40, 50);
  cell(500, 100, 2.0, 30, 9);
  cell(500, 400, std::nullopt, 90, 80);
  write_file_atomically(dir.path() / "summary.csv", summary_csv(rows));
  const std::string md = paper_markdown("fig8-budgets", dir.path(), "quick.toml");
  auto line_of = [&](const std::string& claim) { return line_from(md, "| " + claim + " |"); };
  EXPECT_TRUE(contains(line_of("modality ratio rises as T grows"), "| holds (")) << md;
  EXPECT_TRUE(contains(line_of("modality ratio rises as T grows"), "2 of 2 hold")) << md;
  EXPECT_TRUE(contains(line_of("modality ratio rises as E shrinks"), "| does not hold (")) << md;
  EXPECT_TRUE(contains(line_of("same E: larger T -> more E left"), "| holds (")) << md;
  EXPECT_TRUE(contains(line_of("same T: larger E -> more T left"), "| holds (")) << md;
  EXPECT_TRUE(contains(md, "∞")) << md;  // the cell that never flew

  // Two neighbours that never flew are not a rise: inconclusive.
  rows.clear();
  cell(200, 100, std::nullopt, 10, 5);
  cell(200, 400, std::nullopt, 40, 50);
  write_file_atomically(dir.path() / "summary.csv", summary_csv(rows));
  const std::string saturated = paper_markdown("fig8-budgets", dir.path(), "quick.toml");
  const std::string line = line_from(saturated, "| modality ratio rises as T grows |");
  EXPECT_TRUE(contains(line, "| inconclusive (")) << saturated;
  EXPECT_TRUE(contains(line, "saturated")) << saturated;
}

// s6-extreme (issue 13): a run that never leaves the pad fails "leaves home", however much of
// the budget it keeps; E_r and T_r are judged against the paper's 5 and 10 within 2x.
TEST(PaperMarkdownTest, ExtremeBudgetNeedsARunThatLeavesHomeAndComesBackNearThePapersRemainder) {
  TempDir dir;
  const fs::path report = dir.path() / "report";
  write_cells(report, "scene,planner,energy,time,expected,ok,failed,timeout,missing",
              {"two_story_house,bm-mcts,25,30,5,5,0,0,0"});
  std::vector<SummaryRow> rows;
  for (int i = 0; i < 5; ++i) {
    SummaryRow r;
    r.run_id = "two_story_house_bm-mcts_e25_t30_s" + std::to_string(i) + "_x";
    r.scene = "two_story_house";
    r.planner = "bm-mcts";
    r.seed = i;
    r.energy_budget = 25;
    r.time_budget = 30;
    const bool stays = i == 0;  // the first never leaves the pad
    r.energy_remaining = stays ? 24.9 : 6.0;
    r.time_remaining = stays ? 29.9 : 12.0;
    r.returned_home = true;
    r.exit_reason = "budget_return";
    rows.push_back(r);
    fs::create_directories(dir.path() / "runs" / r.run_id);
    std::ofstream(dir.path() / "runs" / r.run_id / "trajectory.csv")
        << "t,x,y,z\n1,1,1,0.1\n2," << (stays ? 1.2 : 2.5) << ",1,0.1\n3,1,1,0.1\n";
  }
  write_file_atomically(report / "summary.csv", summary_csv(rows));
  auto line_of = [](const std::string& md, const std::string& claim) {
    return line_from(md, "| " + claim + " |");
  };
  std::string md = paper_markdown("s6-extreme", report, "s6.toml");
  EXPECT_TRUE(contains(md, "| paper | 25 | 30 | 5 | 10 | yes |")) << md;
  EXPECT_TRUE(contains(md, "24.9")) << md;
  EXPECT_TRUE(contains(line_of(md, "returns home"), "| holds (")) << md;
  EXPECT_TRUE(contains(line_of(md, "leaves home, explores and comes back"), "| does not hold (")) << md;
  EXPECT_TRUE(contains(line_of(md, "returns with E_r = 5, T_r = 10"), "| does not hold (")) << md;
  // Without the one that stayed (4 runs): too few to say it holds.
  rows.erase(rows.begin());
  write_file_atomically(report / "summary.csv", summary_csv(rows));
  md = paper_markdown("s6-extreme", report, "s6.toml");
  EXPECT_TRUE(contains(line_of(md, "leaves home, explores and comes back"), "| inconclusive (")) << md;
}

// Fig. 7 (issue 13): the phases of each run from its trajectory.csv, against the paper's fly,
// roll, fly, roll, fly; four switches that do not make that order do not count, and Fig. 7(e)'s
// reward difference is plotted from decisions.csv.
TEST(PaperMarkdownTest, FigSevenPhasesComeFromTheTrajectories) {
  TempDir dir;
  const fs::path report = dir.path() / "report";
  write_cells(report, "scene,planner,energy,time,expected,ok,failed,timeout,missing",
              {"two_story_house,bm-mcts,1000,600,5,5,0,0,0"});
  std::vector<SummaryRow> rows;
  for (int i = 0; i < 5; ++i) {
    SummaryRow r;
    r.run_id = "house_s" + std::to_string(i);
    r.scene = "two_story_house";
    r.planner = "bm-mcts";
    r.seed = i;
    r.energy_budget = 1000;
    r.time_budget = 600;
    r.ground_time = 100;
    r.air_time = 50;
    r.mode_switches = 6;
    r.returned_home = true;
    rows.push_back(r);
    // Seeds 0-3: roll, fly, roll, fly, roll, fly, roll (the paper's five phases between the
    // rolls at home); seed 4: roll, fly, roll, roll... as two flights only.
    const std::vector<std::string> modes =
        i < 4 ? std::vector<std::string>{"ground", "air", "ground", "air", "ground", "air", "ground"}
              : std::vector<std::string>{"ground", "air", "air", "ground", "ground", "air", "ground"};
    fs::create_directories(dir.path() / "runs" / r.run_id);
    std::ofstream traj(dir.path() / "runs" / r.run_id / "trajectory.csv");
    traj << "t,x,y,z,yaw,mode\n";
    for (std::size_t k = 0; k < modes.size(); ++k) traj << 10 * k << ",0,0,0,0," << modes[k] << "\n";
    std::ofstream(dir.path() / "runs" / r.run_id / "decisions.csv")
        << "t,reward_diff\n1,0.5\n2,\n3,-0.25\n";
  }
  write_file_atomically(report / "summary.csv", summary_csv(rows));
  const std::string md = paper_markdown("fig7-house", report, "fig7.toml");
  EXPECT_TRUE(contains(md, "| house_s0 | roll 0-10 s, fly 10-20 s, roll 20-30 s, fly 30-40 s, roll 40-50 s, "
                           "fly 50-60 s, roll 60-60 s |"))
      << md;
  EXPECT_TRUE(contains(line_from(md, "| phases fly, roll, fly, roll, fly |"), "| does not hold (")) << md;
  EXPECT_TRUE(contains(line_from(md, "| at least 4 mode switches |"), "| holds (")) << md;
  EXPECT_TRUE(contains(line_from(md, "| returns home |"), "| holds (")) << md;
  if (contains(md, "fig7e_reward_difference.png"))  // gnuplot drew it
    EXPECT_TRUE(fs::exists(report / "fig7e_reward_difference.png"));
}

// The gallery (issue 13): per experiment, the paper's claim, paper.md's checks, the report's
// coverage plot first, and one final.png per budget case (bm-mcts, the first seed).
TEST(GalleryTest, ShowsThePapersClaimOurChecksAndOurPictures) {
  TempDir dir;
  const fs::path exp = dir.path() / "table1-2";
  fs::create_directories(exp / "report");
  std::ofstream(exp / "paper.md") << "# table1-2\n\n## Checks\n\n| claim | test | verdict |\n"
                                     "| a claim | a test | holds (n 5) |\n\n## Ceiling\n\nnot this\n";
  std::ofstream(exp / "report" / "coverage_x.png") << "png";
  std::ofstream(exp / "report" / "heatmap_y.png") << "png";
  std::ofstream(exp / "report" / "zz.png") << "png";
  std::vector<SummaryRow> rows;
  for (const char* planner : {"fuel", "bm-mcts"})
    for (int seed : {2, 1}) {
      SummaryRow r;
      r.run_id = std::string(planner) + "_s" + std::to_string(seed);
      r.scene = "large_two_story";
      r.planner = planner;
      r.seed = seed;
      r.energy_budget = 300;
      r.time_budget = 400;
      r.coverage = 0.25;
      rows.push_back(r);
      fs::create_directories(exp / "runs" / r.run_id);
      std::ofstream(exp / "runs" / r.run_id / "final.png") << "png";
    }
  write_file_atomically(exp / "summary.csv", summary_csv(rows));
  const std::string md = gallery_markdown(dir.path(), {"table1-2", "fig7-house"});
  EXPECT_TRUE(contains(md, "## table1-2")) << md;
  EXPECT_FALSE(contains(md, "## fig7-house")) << md;  // no folder: left out
  EXPECT_TRUE(contains(md, "| a claim | a test | holds (n 5) |")) << md;
  EXPECT_FALSE(contains(md, "not this")) << md;
  EXPECT_TRUE(contains(md, "(table1-2/report/coverage_x.png)")) << md;
  EXPECT_TRUE(contains(md, "(table1-2/report/heatmap_y.png)")) << md;
  EXPECT_FALSE(contains(md, "zz.png")) << md;  // two plots at most
  EXPECT_TRUE(contains(md, "(table1-2/runs/bm-mcts_s1/final.png)")) << md;
  EXPECT_FALSE(contains(md, "fuel_s1/final.png")) << md;
  EXPECT_TRUE(contains(md, "large_two_story, E300/T400, bm-mcts seed 1: coverage 25.0 %")) << md;
}

TEST(PaperMarkdownTest, ComputeTimeComesFromTheBenchmarksJson) {
  TempDir dir;
  const auto json = dir.path() / "bench.json";
  std::ofstream(json) << R"({"benchmarks": [
    {"name": "BM_BmMcts10/10", "run_type": "iteration", "cpu_time": 0.03, "time_unit": "ms"},
    {"name": "BM_BmMcts10/200", "run_type": "iteration", "cpu_time": 2.9, "time_unit": "ms"},
    {"name": "BM_Nbv/200", "run_type": "iteration", "cpu_time": 48000, "time_unit": "ns"},
    {"name": "BM_Tsp/6", "run_type": "iteration", "cpu_time": 0.066, "time_unit": "ms"},
    {"name": "BM_Tsp/8", "run_type": "iteration", "cpu_time": 1.2, "time_unit": "ms"},
    {"name": "BM_Tsp/10", "run_type": "iteration", "cpu_time": 26, "time_unit": "ms"},
    {"name": "BM_Fuel/10", "run_type": "iteration", "cpu_time": 0.1, "time_unit": "ms"},
    {"name": "BM_Fuel/200", "run_type": "iteration", "cpu_time": 1.0, "time_unit": "ms"}]})";
  const std::string md = compute_markdown(json);
  EXPECT_TRUE(contains(md, "TSP-2^n explodes")) << md;
  EXPECT_TRUE(contains(md, "| holds (")) << md;
  EXPECT_TRUE(contains(md, "0.048")) << md;  // ns converted to ms
  EXPECT_TRUE(contains(md, "bench_planner")) << md;
  // Growth by ratio and exponent, not by an absolute bar: bm-mcts x96.7 over 20x the clusters,
  // k = ln 96.7 / ln 20 = 1.53, is not flat, however fast the machine; fuel's k = 0.77 is
  // below it, so "FUEL grows faster" does not hold either.
  auto line_of = [&](const std::string& key) { return line_from(md, key); };
  EXPECT_TRUE(contains(line_of("| bm-mcts 10 it | 10 -> 200"), "x96.7")) << md;
  EXPECT_TRUE(contains(line_of("| bm-mcts 10 it | 10 -> 200"), "1.53")) << md;
  EXPECT_TRUE(contains(line_of("BM-MCTS (10 it, the paper's setting) stays flat"), "does not hold")) << md;
  EXPECT_TRUE(contains(line_of("FUEL's decision time grows faster"), "does not hold")) << md;
  EXPECT_TRUE(contains(line_of("FUEL's decision time grows faster"), "synthetic instances")) << md;
}

TEST(PaperMarkdownTest, FuelAgainstBmMctsIsJudgedOnTheHouseMapWhereItWasMeasured) {
  // The house-map families (FUEL's own searches) decide the Supp. Fig. 11 verdict: there fuel
  // grows x50 (k 1.31) against bm-mcts's x4 (k 0.46), while the synthetic families say the
  // opposite.
  TempDir dir;
  const auto json = dir.path() / "bench.json";
  std::ofstream(json) << R"({"benchmarks": [
    {"name": "BM_BmMcts10/10", "run_type": "iteration", "cpu_time": 0.1, "time_unit": "ms"},
    {"name": "BM_BmMcts10/200", "run_type": "iteration", "cpu_time": 10, "time_unit": "ms"},
    {"name": "BM_Fuel/10", "run_type": "iteration", "cpu_time": 0.1, "time_unit": "ms"},
    {"name": "BM_Fuel/200", "run_type": "iteration", "cpu_time": 1.0, "time_unit": "ms"},
    {"name": "BM_BmMcts10Map/10", "run_type": "iteration", "cpu_time": 5, "time_unit": "ms"},
    {"name": "BM_BmMcts10Map/200", "run_type": "iteration", "cpu_time": 20, "time_unit": "ms"},
    {"name": "BM_FuelMap/10", "run_type": "iteration", "cpu_time": 2, "time_unit": "ms"},
    {"name": "BM_FuelMap/200", "run_type": "iteration", "cpu_time": 100, "time_unit": "ms"}]})";
  const std::string md = compute_markdown(json);
  const std::string line = line_from(md, "FUEL's decision time grows faster");
  EXPECT_TRUE(contains(line, "holds")) << md;
  EXPECT_FALSE(contains(line, "does not hold")) << md;
  EXPECT_TRUE(contains(line, "house map")) << md;
  EXPECT_TRUE(contains(md, "| fuel (FUEL's pairwise search), house map | 10 -> 200 | x50.0 |")) << md;
}

TEST(ReproduceTest, QuickExtremeBudgetRunsEndToEndWithReportAndPaperComparison) {
  TempDir dir;
  const auto out = dir.path() / "out";
  const auto r =
      run_tabvbench("reproduce s6-extreme --quick --jobs 2 --out " + out.string(), dir.path());
  ASSERT_EQ(r.status, 0) << r.stderr_text;
  const auto exp = out / "s6-extreme";
  EXPECT_TRUE(fs::exists(exp / "summary.csv"));
  EXPECT_TRUE(fs::exists(exp / "manifest.json"));
  for (const char* f : {"report.md", "cells.csv", "summary.csv"})
    EXPECT_TRUE(fs::exists(exp / "report" / f)) << f;
  const std::string md = slurp(exp / "paper.md");
  EXPECT_TRUE(contains(md, "| paper | 25 | 30 | 5 | 10 | yes |")) << md;
  EXPECT_TRUE(contains(md, "ours: two_story_house_bm-mcts_e25_t30_s1")) << md;
  EXPECT_TRUE(contains(r.stdout_text, "paper.md")) << r.stdout_text;
  EXPECT_FALSE(fs::exists(out / "index.md"));  // only for `all`
  // Again into the same folder: every run is complete, nothing re-runs, same exit status.
  const auto again =
      run_tabvbench("reproduce s6-extreme --quick --jobs 2 --out " + out.string(), dir.path());
  EXPECT_EQ(again.status, 0) << again.stderr_text;
  EXPECT_TRUE(contains(again.stderr_text, "already complete")) << again.stderr_text;
}

}  // namespace
}  // namespace tabv::harness
