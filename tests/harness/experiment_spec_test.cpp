#include "harness/experiment_spec.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <tuple>

#include "harness/sweep.hpp"
#include "scenarios/input_error.hpp"
#include "tests/support/temp_dir.hpp"

namespace tabv::harness {
namespace {

const ExperimentVocabulary kVocab{.planners = {"bm-mcts", "nbv"},
                                  .builtin_scenes = {"office_partition", "two_story_house"}};
const ExperimentVocabulary kEveryScene{
    .planners = {"bm-mcts", "nbv"},
    .builtin_scenes = {"large_two_story", "office_partition", "one_way", "single_path_elevated",
                       "two_story_house", "parking_garage"}};

std::filesystem::path write_spec(const test::TempDir& dir, const std::string& text) {
  const auto p = dir.path() / "exp.toml";
  std::ofstream(p) << text;
  return p;
}

const char* kValid = R"(name = "fig8"
[grid]
scene = ["office_partition"]
planner = ["bm-mcts", "nbv"]
energy = [200, 300]
time = [100]
seeds = 3
)";

TEST(ExperimentSpecTest, ExpandsTheGridInAStableOrder) {
  test::TempDir dir;
  const auto spec = load_experiment_spec(write_spec(dir, kValid), kVocab);
  const auto runs = spec.expand();
  ASSERT_EQ(runs.size(), 2u * 2u * 3u);
  EXPECT_EQ(runs[0].planner, "bm-mcts");
  EXPECT_EQ(runs[0].seed, 1);
  EXPECT_EQ(runs[1].seed, 2);  // seed varies fastest
  EXPECT_EQ(runs[3].energy, 300);
  EXPECT_EQ(runs.back().planner, "nbv");
  std::set<std::string> ids;
  for (const auto& r : runs) ids.insert(r.run_id());
  EXPECT_EQ(ids.size(), runs.size()) << "run ids must be unique";
}

TEST(ExperimentSpecTest, RunIdDependsOnParametersOnly) {
  RunParams a{.scene = "office_partition", .planner = "bm-mcts", .energy = 200, .time = 100, .seed = 2};
  RunParams b = a;
  EXPECT_EQ(a.run_id(), b.run_id());
  b.iterations = 100;
  EXPECT_NE(a.run_id(), b.run_id());
  EXPECT_EQ(a.run_id().rfind("office_partition_bm-mcts_e200_t100_s2_", 0), 0u) << a.run_id();
}

TEST(ExperimentSpecTest, ShardsPartitionTheRuns) {
  test::TempDir dir;
  const auto runs = load_experiment_spec(write_spec(dir, kValid), kVocab).expand();
  std::multiset<std::string> all;
  for (int k = 1; k <= 5; ++k)
    for (const auto& r : shard(runs, k, 5)) all.insert(r.run_id());
  EXPECT_EQ(all.size(), runs.size());
  EXPECT_EQ(std::set<std::string>(all.begin(), all.end()).size(), runs.size());
  EXPECT_THROW(shard(runs, 0, 2), scenarios::InputError);
  EXPECT_THROW(shard(runs, 3, 2), scenarios::InputError);
}

struct BadCase {
  std::string text;
  std::string key;
};

// [[cases]]: the budget pairs listed, in order, instead of the energy x time product.
TEST(ExperimentSpecTest, CasesRunTheirBudgetPairsInsteadOfTheProduct) {
  test::TempDir dir;
  const auto spec = load_experiment_spec(write_spec(dir, R"(name = "table"
[grid]
scene = ["office_partition"]
planner = ["bm-mcts", "nbv"]
seeds = 2
[[cases]]
energy = 300
time = 400
[[cases]]
energy = 800
time = 100
)"),
                                         kVocab);
  EXPECT_EQ(spec.budgets(), (std::vector<std::pair<double, double>>{{300, 400}, {800, 100}}));
  const auto runs = spec.expand();
  ASSERT_EQ(runs.size(), 2u * 2u * 2u);  // planners x cases x seeds, no (300, 100) or (800, 400)
  for (const auto& r : runs)
    EXPECT_TRUE((r.energy == 300 && r.time == 400) || (r.energy == 800 && r.time == 100));
  EXPECT_EQ(runs[0].energy, 300);
  EXPECT_EQ(runs[2].energy, 800);  // per planner: case by case, seeds fastest
}

// A case that names a scene runs on that scene only; one without runs on every scene.
TEST(ExperimentSpecTest, ACaseWithASceneRunsOnThatSceneOnly) {
  test::TempDir dir;
  const auto spec = load_experiment_spec(write_spec(dir, R"(name = "cells"
[grid]
scene = ["office_partition", "one_way"]
planner = ["nbv"]
seeds = 1
[[cases]]
scene = "office_partition"
energy = 300
time = 400
[[cases]]
scene = "one_way"
energy = 1000
time = 60
[[cases]]
energy = 800
time = 100
)"),
                                         kEveryScene);
  const auto runs = spec.expand();
  std::vector<std::tuple<std::string, double, double>> got;
  for (const auto& r : runs) got.emplace_back(r.scene, r.energy, r.time);
  const std::vector<std::tuple<std::string, double, double>> want = {
      {"office_partition", 300, 400}, {"office_partition", 800, 100},
      {"one_way", 1000, 60}, {"one_way", 800, 100}};
  EXPECT_EQ(got, want);
}

// The checked-in spec of every scene's cells: 13 cells, each once, 5 seeds.
TEST(ExperimentSpecTest, EverySceneSpecHoldsEachScenesCells) {
  const auto spec = load_experiment_spec(
      std::filesystem::path(TABV_SOURCE_DIR) / "harness/experiments/every_scene.toml", kEveryScene);
  const auto runs = spec.expand();
  EXPECT_EQ(runs.size(), 13u * 5u);
  std::set<std::string> scenes;
  for (const auto& r : runs) scenes.insert(r.scene);
  EXPECT_EQ(scenes.size(), 6u);
}

TEST(ExperimentSpecTest, BadInputNamesTheKey) {
  const std::vector<BadCase> cases = {
      {"name = \"x\"\nbogus = 1\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nenergy=[1]\ntime=[1]\nseeds=1\n", "bogus"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nenergy=[]\ntime=[1]\nseeds=1\n", "grid.energy"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nenergy=[-5]\ntime=[1]\nseeds=1\n", "grid.energy[0]"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"magic\"]\nenergy=[1]\ntime=[1]\nseeds=1\n", "grid.planner[0]"},
      {"name = \"x\"\n[grid]\nscene=[\"atlantis\"]\nplanner=[\"nbv\"]\nenergy=[1]\ntime=[1]\nseeds=1\n", "grid.scene[0]"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nenergy=[1]\ntime=[\"long\"]\nseeds=1\n", "grid.time[0]"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nenergy=[1]\ntime=[1]\nseeds=0\n", "grid.seeds"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nenergy=[1]\ntime=[1]\nseeds=1\nwhat=2\n", "grid.what"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nenergy=[1]\ntime=[1]\nseeds=1\n[limits]\nrun_wall_s=-1\n", "limits.run_wall_s"},
      {"[grid]\nscene=[\"office_partition\"]\n", "name"},
      // [[cases]] (budget pairs): no energy or time in [grid] as well, each case both keys.
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nenergy=[1]\nseeds=1\n[[cases]]\nenergy=1\ntime=2\n", "grid.energy"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nseeds=1\n[[cases]]\nenergy=1\ntime=2\n[[cases]]\nenergy=3\n", "cases[1].time"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nseeds=1\n[[cases]]\nenergy=1\ntime=-2\n", "cases[0].time"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nseeds=1\n[[cases]]\nenergy=1\ntime=2\nseed=3\n", "cases[0].seed"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nseeds=1\n[[cases]]\nenergy=1\ntime=2\n[[cases]]\nenergy=1\ntime=2\n", "cases"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nseeds=1\ncases=3\n", "grid.cases"},
      {"name = \"x\"\ncases = 3\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nseeds=1\n", "cases"},
      // A case's scene: one of grid.scene, a pair not also given for every scene, and every
      // scene of the grid with a case to run.
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nseeds=1\n[[cases]]\nscene=\"two_story_house\"\nenergy=1\ntime=2\n", "cases[0].scene"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nseeds=1\n[[cases]]\nscene=3\nenergy=1\ntime=2\n", "cases[0].scene"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\"]\nplanner=[\"nbv\"]\nseeds=1\n[[cases]]\nenergy=1\ntime=2\n[[cases]]\nscene=\"office_partition\"\nenergy=1\ntime=2\n", "cases"},
      {"name = \"x\"\n[grid]\nscene=[\"office_partition\", \"two_story_house\"]\nplanner=[\"nbv\"]\nseeds=1\n[[cases]]\nscene=\"office_partition\"\nenergy=1\ntime=2\n", "grid.scene[1]"},
      {"name = \"x\"\n[grid\n", "(syntax)"},
  };
  for (const auto& c : cases) {
    test::TempDir dir;
    try {
      (void)load_experiment_spec(write_spec(dir, c.text), kVocab);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const scenarios::InputError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_NE(std::string(e.what()).find("exp.toml"), std::string::npos);
    }
  }
}

// Every spec the project ships (harness/experiments/, its reproduce/, large_house/, claims/,
// unseen/ and the benchmarks') loads against the real vocabulary: a renamed scene or planner, or a key that
// went away, fails here rather than in a user's sweep.
TEST(ExperimentSpecTest, EveryShippedSpecLoads) {
  const std::filesystem::path root(TABV_SOURCE_DIR);
  int loaded = 0;
  for (const auto& folder : {root / "harness/experiments", root / "harness/experiments/reproduce",
                             root / "harness/experiments/large_house", root / "harness/experiments/claims",
                             root / "harness/experiments/unseen", root / "tests/bench/sweep"})
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      if (e.path().extension() != ".toml") continue;
      SCOPED_TRACE(e.path().string());
      const ExperimentSpec spec = load_experiment_spec(e.path(), default_vocabulary());
      EXPECT_FALSE(spec.expand().empty());
      ++loaded;
    }
  EXPECT_GE(loaded, 10);
}

// [options] apply to every run, an option listed in [grid] is an axis; the run ids cover
// every option that differs from its default, so no two of these runs share a folder.
TEST(ExperimentSpecTest, OptionsAndOptionAxesEnterEveryRunAndItsId) {
  const auto spec = load_experiment_spec(std::filesystem::path(TABV_SOURCE_DIR) / "harness/experiments/option_sweep.toml",
                                         default_vocabulary());
  EXPECT_EQ(spec.swept_options, std::vector<std::string>{"replan.interval_s"});
  const auto runs = spec.expand();
  ASSERT_EQ(runs.size(), 4u);  // 2 intervals x 2 seeds
  std::set<std::string> ids;
  std::set<std::string> intervals;
  for (const auto& r : runs) {
    ids.insert(r.run_id());
    bool gamma = false;
    for (const auto& [k, v] : r.options) {
      if (k == "bm_mcts.gamma_ig") gamma = v == "0.7";
      if (k == "replan.interval_s") intervals.insert(v);
    }
    EXPECT_TRUE(gamma) << r.canonical();
    EXPECT_NE(r.canonical().find("replan.interval_s="), std::string::npos);
    // The run's command line carries them.
    const auto args = r.run_arguments();
    EXPECT_NE(std::find(args.begin(), args.end(), "bm_mcts.gamma_ig=0.7"), args.end());
  }
  EXPECT_EQ(ids.size(), 4u);
  EXPECT_EQ(intervals, (std::set<std::string>{"2", "5"}));
}

// A value equal to its default is no option at all: same id as a spec without it.
TEST(ExperimentSpecTest, AnOptionAtItsDefaultLeavesTheIdAlone) {
  test::TempDir dir;
  const auto plain = load_experiment_spec(write_spec(dir, kValid), kVocab).expand();
  const auto with = load_experiment_spec(write_spec(dir, std::string(kValid) + "[options]\n\"replan.interval_s\" = 3.0\n"), kVocab).expand();
  ASSERT_EQ(plain.size(), with.size());
  for (std::size_t i = 0; i < plain.size(); ++i) EXPECT_EQ(plain[i].run_id(), with[i].run_id());
}

TEST(ExperimentSpecTest, BadOptionsNameTheKey) {
  const std::vector<BadCase> cases = {
      {std::string(kValid) + "[options]\n\"bm_mcts.gama\" = 0.8\n", "options.bm_mcts.gama"},
      {std::string(kValid) + "[options]\nbm_mcts.gamma_ig = \"high\"\n", "bm_mcts.gamma_ig"},
      {std::string(kValid) + "[options]\n\"bm_mcts.iterations\" = 2.5\n", "bm_mcts.iterations"},
      {std::string(kValid) + "[options]\n\"replan.interval_s\" = -1.0\n", "options"},
      {std::string(kValid) + "\"replan.interval_s\" = []\n", "grid.replan.interval_s"},
      {std::string(kValid) + "\"replan.intervals\" = [2.0]\n", "grid.replan.intervals"},
      {std::string(kValid) + "\"planner.ig_source\" = [\"best\"]\n", "planner.ig_source"},
  };
  for (const auto& c : cases) {
    test::TempDir dir;
    try {
      (void)load_experiment_spec(write_spec(dir, c.text), kVocab);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const scenarios::InputError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
    }
  }
}

}  // namespace
}  // namespace tabv::harness
