// The command line's contract (CONTRACTS.md): exit status 2 and one line on stderr for bad
// input, nothing written to the output folder; --help lists the options and exits 0.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/tabvbench_cli.hpp"
#include "tests/support/temp_dir.hpp"

namespace tabv::test {
namespace {

TEST(CliTest, HelpExitsZero) {
  TempDir dir;
  EXPECT_EQ(run_tabvbench("--help", dir.path()).status, 0);
  EXPECT_EQ(run_tabvbench("scene --help", dir.path()).status, 0);
}

TEST(CliTest, UnknownOptionIsBadInputWithOneLine) {
  TempDir dir;
  const auto r = run_tabvbench("scene --scene two_story_house --out x --bogus 3", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.stderr_text), 1) << r.stderr_text;
}

TEST(CliTest, UnknownSceneIsBadInputAndWritesNothing) {
  TempDir dir;
  const auto out = dir.path() / "out";
  const auto r = run_tabvbench("scene --scene no_such_scene --out " + out.string(), dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.stderr_text), 1) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("no_such_scene"), std::string::npos) << r.stderr_text;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliTest, MalformedSpecNamesFileAndKeyAndWritesNothing) {
  TempDir dir;
  const auto spec = dir.path() / "bad.toml";
  // A valid one-room spec but for one unknown key.
  std::ofstream(spec) << "name = \"bad\"\nhome = [1.0, 1.0, 0.0]\nno_such_key = 3\n"
                         "[footprint]\nsize = [4.0, 4.0]\n[[floors]]\nheight = 2.0\n";
  const auto out = dir.path() / "out";
  const auto r = run_tabvbench("scene --scene " + spec.string() + " --out " + out.string(), dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(line_count(r.stderr_text), 1) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("bad.toml"), std::string::npos) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("no_such_key"), std::string::npos) << r.stderr_text;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliTest, SceneWritesObjJsonAndPng) {
  TempDir dir;
  const auto out = dir.path() / "house";
  const auto r = run_tabvbench("scene --scene two_story_house --seed 3 --out " + out.string(), dir.path());
  ASSERT_EQ(r.status, 0) << r.stderr_text;
  for (const char* f : {"scene.obj", "scene.json", "scene.png"})
    EXPECT_GT(std::filesystem::file_size(out / f), 100u) << f;
  // No temp files are left behind.
  for (const auto& e : std::filesystem::directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

// `run --set`: an unknown key or a bad value is bad input naming the key, before anything
// runs or is written.
TEST(CliTest, RunSetRejectsUnknownKeysAndBadValuesNamingThem) {
  TempDir dir;
  const auto out = dir.path() / "out";
  const std::string run = "run --scene two_story_house --energy 100 --time 60 --out " + out.string();
  for (const auto& [set, key] : std::vector<std::pair<std::string, std::string>>{
           {"bm_mcts.gama=0.8", "bm_mcts.gama"},
           {"bm_mcts.gamma_ig=lots", "bm_mcts.gamma_ig"},
           {"replan.interval_s=nan", "replan.interval_s"},
           {"replan.interval_s=-2", "replan.interval_s"},
           {"noequals", "--set"}}) {
    const auto r = run_tabvbench(run + " --set " + set, dir.path());
    EXPECT_EQ(r.status, 2) << set;
    EXPECT_EQ(line_count(r.stderr_text), 1) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(key), std::string::npos) << r.stderr_text;
    EXPECT_FALSE(std::filesystem::exists(out)) << set;
  }
}

// `tabvbench options` lists every key with its default and source; options.json of a run
// holds every option's effective value, a --set one included, and the id covers it.
TEST(CliTest, OptionsAreListedAndEveryRunRecordsThem) {
  TempDir dir;
  const auto listing = dir.path() / "options.txt";
  ASSERT_EQ(std::system((std::string(TABV_BINARY_DIR) + "/tabvbench options > " + listing.string()).c_str()), 0);
  std::ifstream in(listing);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  for (const char* key : {"bm_mcts.gamma_ig\tnumber\t0.8", "replan.interval_s\tnumber\t3", "vehicle.power_aerial\tnumber\t7",
                          "return.factor\tnumber\t1.25", "planner.ig_source\tone of visible_frontiers, marginal_gain"})
    EXPECT_NE(text.find(key), std::string::npos) << key;

  const auto out = dir.path() / "run";
  const std::string scene = std::string(TABV_SOURCE_DIR) + "/harness/experiments/scenes/two_rooms.toml";
  const auto r = run_tabvbench("run --scene " + scene + " --energy 60 --time 60 --no-render --set bm_mcts.gamma_ig=0.5 --out " +
                                   out.string(),
                               dir.path());
  ASSERT_EQ(r.status, 0) << r.stderr_text;
  std::ifstream json(out / "options.json");
  const std::string options((std::istreambuf_iterator<char>(json)), {});
  EXPECT_NE(options.find("\"bm_mcts.gamma_ig\": 0.5"), std::string::npos) << options;
  EXPECT_NE(options.find("\"replan.interval_s\": 3.0"), std::string::npos) << options;
}

}  // namespace
}  // namespace tabv::test
