// The bad-input suite (issue 15): hostile or malformed input, one case per row. Every case
// asserts exit status 2, exactly one line on stderr naming the file (or "command line") and the
// key, and an output folder that was never created. The cases are classes of defect found by
// trying the CLI as a new user would: nesting deep enough to crash a recursive parser, budgets
// that never end an episode, grids whose values or scenes are bad, paths that are folders or
// devices, values that used to be silently wrapped or ignored.

#include <gtest/gtest.h>

#include <filesystem>
#include <algorithm>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/tabvbench_cli.hpp"
#include "tests/support/temp_dir.hpp"

namespace tabv::test {
namespace {

namespace fs = std::filesystem;

/// tabvbench ARGS run from inside `dir`.
CliResult run_in(const fs::path& dir, const std::string& args) {
  return run_tabvbench(args, dir, true);
}

std::string two_rooms() {
  return std::string(TABV_SOURCE_DIR) + "/harness/experiments/scenes/two_rooms.toml";
}

/// A one-run experiment spec on `scene`; the other arguments replace its values or add lines
/// to [grid] (`extra`) and after it (`tail`).
std::string grid(const std::string& scene, const std::string& extra = "",
                 const std::string& tail = "", const std::string& time = "60",
                 const std::string& seeds = "1") {
  return "name = \"bad\"\n[grid]\nscene = [\"" + scene +
         "\"]\nplanner = [\"bm-mcts\"]\nenergy = [100]\ntime = [" + time + "]\nseeds = " + seeds +
         "\n" + extra + "\n" + tail;
}

struct Case {
  std::string name;
  std::vector<std::pair<std::string, std::string>> files;  ///< written into the case's folder
  std::string args;                                         ///< `out` is the folder never made
  std::vector<std::string> mentions;                        ///< each must be on the line
};

/// A closed box room 4 x 4 x 2 m as OBJ (12 triangles, outward normals do not matter here).
std::string box_obj() {
  return "v 0 0 0\nv 4 0 0\nv 4 4 0\nv 0 4 0\nv 0 0 2\nv 4 0 2\nv 4 4 2\nv 0 4 2\n"
         "f 1 2 3\nf 1 3 4\nf 5 7 6\nf 5 8 7\nf 1 6 2\nf 1 5 6\nf 2 7 3\nf 2 6 7\n"
         "f 3 8 4\nf 3 7 8\nf 4 5 1\nf 4 8 5\n";
}

/// A one-room spec whose [footprint] and walls lines are given.
std::string room(const std::string& footprint, const std::string& walls = "") {
  return "name = \"r\"\nhome = [1.0, 1.0, 0.0]\n[footprint]\n" + footprint +
         "\n[[floors]]\nheight = 2.0\n" + walls;
}

std::vector<Case> cases() {
  const std::string run = "run --planner bm-mcts --out out ";
  const std::string tr = " --scene " + two_rooms() + " ";
  std::string deep_keys = "name = \"deep\"\n";
  for (int i = 0; i < 40000; ++i) deep_keys += "a.";
  deep_keys += "b = 1\n";
  std::string deep_headers = "name = \"deep\"\n[grid]\n[";
  for (int i = 0; i < 40000; ++i) deep_headers += "g.";
  deep_headers += "h]\n";
  std::string deep_arrays = "name = \"deep\"\nx = ";
  deep_arrays += std::string(5000, '[') + std::string(5000, ']') + "\n";
  return {
      // Crashes: nesting.
      {"scene spec nested 40000 deep", {{"deep.toml", deep_keys}},
       run + "--scene deep.toml --energy 100 --time 60", {"deep.toml", "toml", "nested"}},
      {"experiment spec nested 40000 deep", {{"deep.toml", deep_headers}},
       "sweep deep.toml --out out", {"deep.toml", "toml", "nested"}},
      {"scene spec with arrays 5000 deep", {{"deep.toml", deep_arrays}},
       run + "--scene deep.toml --energy 100 --time 60", {"deep.toml", "toml", "nested"}},
      // Budgets and limits that never end, or wrap.
      {"budgets of 1e308", {}, run + tr + "--energy 1e308 --time 1e308", {"command line", "--energy"}},
      {"infinite time", {}, run + tr + "--energy 100 --time inf", {"command line", "--time", "inf"}},
      {"nan sim-time limit", {}, run + tr + "--energy 100 --time 60 --sim-time-limit nan",
       {"--sim-time-limit", "nan"}},
      {"negative sim-time limit", {}, run + tr + "--energy 100 --time 60 --sim-time-limit -5",
       {"--sim-time-limit"}},
      {"negative seed", {}, run + tr + "--energy 100 --time 60 --seed -1", {"--seed", "-1"}},
      {"seed beyond 2^64", {}, run + tr + "--energy 100 --time 60 --seed 99999999999999999999999",
       {"--seed"}},
      {"negative scene seed", {}, run + tr + "--energy 100 --time 60 --scene-seed -3",
       {"--scene-seed"}},
      // The command line itself.
      {"unknown command", {}, "frobnicate --out out", {"command line", "frobnicate"}},
      {"unknown log level", {}, "--log-level loud " + run + tr + "--energy 100 --time 60",
       {"--log-level", "loud"}},
      // Paths that are folders or devices, outputs on files.
      {"spec path is a folder", {{"folder.toml/x", ""}},
       run + "--scene folder.toml --energy 100 --time 60", {"folder.toml", "directory"}},
      {"mesh is a folder", {{"m.toml", "name = \"m\"\nmesh = \".\"\nhome = [0.0, 0.0, 0.0]\n"}},
       run + "--scene m.toml --energy 100 --time 60", {"mesh", "directory"}},
      {"mesh is a device", {{"m.toml", "name = \"m\"\nmesh = \"/dev/zero\"\nhome = [0.0, 0.0, 0.0]\n"}},
       run + "--scene m.toml --energy 100 --time 60", {"mesh", "device"}},
      {"run --out on a file", {{"out", "x"}},
       "run --planner bm-mcts --out out" + tr + "--energy 100 --time 60", {"--out", "not a folder"}},
      {"scene --out on a file", {{"out", "x"}}, "scene --scene two_story_house --out out",
       {"--out", "not a folder"}},
      // Scenes the building code cannot take, or that hide a mistake.
      {"footprint of 1e308", {{"s.toml", room("size = [1e308, 4.0]")}},
       "scene --scene s.toml --out out", {"s.toml", "footprint.size[0]"}},
      {"floor base at 1e308", {{"s.toml", room("size = [4.0, 4.0]\nbase_z = 1e308")}},
       "scene --scene s.toml --out out", {"s.toml", "footprint.base_z"}},
      {"building too large for the grid", {{"s.toml", room("size = [3000.0, 3000.0]")}},
       "scene --scene s.toml --out out", {"s.toml", "size", "building", "3000"}},
      {"a wall duplicating another", {{"s.toml", room("size = [6.0, 4.0]",
           "[[walls]]\nfrom = [3.0, 0.0]\nto = [3.0, 4.0]\n"
           "doors = [{ at = 2.0, width = 1.0, height = 1.9 }]\n"
           "[[walls]]\nfrom = [3.0, 0.0]\nto = [3.0, 4.0]\n")}},
       "scene --scene s.toml --out out", {"s.toml", "walls[1]", "walls[0]"}},
      {"mesh home above the floor",
       {{"m.toml", "name = \"m\"\nmesh = \"box.obj\"\nhome = [2.0, 2.0, 0.3]\n"},
        {"box.obj", box_obj()}},
       run + "--scene m.toml --energy 100 --time 60", {"m.toml", "home", "above the surface"}},
      // Sweeps: every grid value and every scene checked before a byte is written.
      {"grid time inf", {{"g.toml", grid(two_rooms(), "", "", "inf")}},
       "sweep g.toml --out out", {"g.toml", "grid.time[0]"}},
      {"grid scene seed -1", {{"g.toml", grid(two_rooms(), "scene_seed = [-1]")}},
       "sweep g.toml --out out", {"g.toml", "grid.scene_seed[0]"}},
      {"grid of a billion seeds", {{"g.toml", grid(two_rooms(), "", "", "60", "1000000000")}},
       "sweep g.toml --out out", {"g.toml", "grid.seeds"}},
      {"run memory 2^44 MB", {{"g.toml", grid(two_rooms(), "", "[limits]\nrun_memory_mb = 17592186044416\n")}},
       "sweep g.toml --out out", {"g.toml", "limits.run_memory_mb"}},
      {"grid scene is a mesh", {{"g.toml", grid("building.obj", "")}, {"building.obj", "v 0 0 0\n"}},
       "sweep g.toml --out out", {"g.toml", "grid.scene[0]", "mesh"}},
      {"grid scene with an unknown key",
       {{"g.toml", grid("s.toml", "")},
        {"s.toml", "name = \"s\"\nbogus_key = 1\nhome = [1.0, 1.0, 0.0]\n[footprint]\n"
                   "size = [4.0, 4.0]\n[[floors]]\nheight = 2.0\n"}},
       "sweep g.toml --out out", {"s.toml", "bogus_key"}},
      {"dry run of a bad grid", {{"g.toml", grid(two_rooms(), "scene_seed = [-1]")}},
       "sweep g.toml --dry-run --out out", {"g.toml", "grid.scene_seed[0]"}},
  };
}

TEST(BadInputTest, EveryCaseExitsTwoWithOneLineAndWritesNothing) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    TempDir dir;
    for (const auto& [name, text] : c.files) {
      const fs::path p = dir.path() / name;
      fs::create_directories(p.parent_path());
      if (!text.empty() || name.find('/') == std::string::npos) std::ofstream(p) << text;
    }
    const bool out_was_a_file = fs::is_regular_file(dir.path() / "out");
    const CliResult r = run_in(dir.path(), c.args);
    EXPECT_EQ(r.status, 2) << r.stderr_text;
    EXPECT_EQ(line_count(r.stderr_text), 1) << r.stderr_text;
    for (const auto& m : c.mentions)
      EXPECT_NE(r.stderr_text.find(m), std::string::npos) << "'" << m << "' in: " << r.stderr_text;
    if (out_was_a_file)
      EXPECT_TRUE(fs::is_regular_file(dir.path() / "out")) << "the file is left alone";
    else
      EXPECT_FALSE(fs::exists(dir.path() / "out")) << "nothing written";
  }
}

// regress between two sweeps that share no run: nothing was compared, which is not a pass.
TEST(BadInputTest, RegressWithNothingPairedIsBadInputAndWritesNoReport) {
  TempDir dir;
  for (const char* t : {"60", "61"}) {
    std::ofstream(dir.path() / (std::string("g") + t + ".toml")) << grid(two_rooms(), "", "", t);
    ASSERT_EQ(run_in(dir.path(), std::string("sweep g") + t + ".toml --out s" + t).status, 0);
  }
  const CliResult r = run_in(dir.path(), "regress --baseline s60 --current s61");
  EXPECT_EQ(r.status, 2) << r.stderr_text;
  EXPECT_EQ(line_count(r.stderr_text), 1) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("nothing was compared"), std::string::npos) << r.stderr_text;
  EXPECT_FALSE(fs::exists(dir.path() / "s61" / "regress.md"));
  EXPECT_EQ(run_in(dir.path(), "regress --baseline s60 --current s60").status, 0);
}

// Damaged sweep folders: a run's summary.csv that does not parse, a manifest of the wrong
// shape or with a run id that climbs out of runs/. report and regress refuse them as bad input
// naming the file (and write no report); a resumed sweep runs the damaged run again and ends
// with every row.
TEST(BadInputTest, DamagedSweepFoldersAreNamedAndAResumedSweepRepairsThem) {
  TempDir dir;
  std::ofstream(dir.path() / "g.toml") << grid(two_rooms(), "", "", "60", "2");
  ASSERT_EQ(run_in(dir.path(), "sweep g.toml --out s").status, 0);
  const fs::path s = dir.path() / "s";
  std::vector<std::string> ids;
  for (const auto& e : fs::directory_iterator(s / "runs")) ids.push_back(e.path().filename());
  ASSERT_EQ(ids.size(), 2u);
  std::sort(ids.begin(), ids.end());
  const std::string first = ids.front();
  auto copy_as = [&](const std::string& name) {
    fs::copy(s, dir.path() / name, fs::copy_options::recursive);
    return dir.path() / name;
  };
  auto edit_manifest = [&](const fs::path& folder, const std::string& from, const std::string& to) {
    std::ifstream in(folder / "manifest.json");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, from.size(), to);
    std::ofstream(folder / "manifest.json") << text;
  };
  const fs::path damaged = copy_as("damaged");
  std::ofstream(damaged / "runs" / first / "summary.csv") << "run_id,coverage\n\"unterminated\n";
  const fs::path shape = copy_as("shape");
  edit_manifest(shape, "\"runs\": [", "\"runs\": 5, \"was\": [");
  const fs::path climb = copy_as("climb");
  edit_manifest(climb, "\"run_id\": \"" + first + "\"", "\"run_id\": \"../../../etc\"");

  struct Bad {
    std::string args, mentions;
  };
  for (const Bad& b : {Bad{"report damaged --out rep", "summary.csv"},
                       Bad{"regress --baseline s --current damaged --out rep.md", "summary.csv"},
                       Bad{"report shape --out rep", "runs"},
                       Bad{"report climb --out rep", "../../../etc"}}) {
    SCOPED_TRACE(b.args);
    const CliResult r = run_in(dir.path(), b.args);
    EXPECT_EQ(r.status, 2) << r.stderr_text;
    EXPECT_EQ(line_count(r.stderr_text), 1) << r.stderr_text;
    EXPECT_NE(r.stderr_text.find(b.mentions), std::string::npos) << r.stderr_text;
    EXPECT_FALSE(fs::exists(dir.path() / "rep"));
    EXPECT_FALSE(fs::exists(dir.path() / "rep.md"));
  }
  // Resumed: the damaged run is not complete; it runs again and the summary has both rows.
  const CliResult resumed = run_in(dir.path(), "sweep g.toml --out damaged");
  EXPECT_EQ(resumed.status, 0) << resumed.stderr_text;
  EXPECT_NE(resumed.stderr_text.find("1 of 2 runs already complete"), std::string::npos)
      << resumed.stderr_text;
  std::ifstream in(damaged / "summary.csv");
  const std::string summary((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(line_count(summary), 3) << summary;
  EXPECT_EQ(run_in(dir.path(), "regress --baseline s --current damaged --out rep.md").status, 0);
  // The same spec with a comment added and its keys spaced out: the same content, so the sweep
  // resumes (every run already complete) instead of refusing the folder.
  {
    std::string same = "# the same experiment, annotated\n" + grid(two_rooms(), "", "", "60", "2");
    same.replace(same.find("seeds = 2"), 9, "seeds   =   2   # two seeds");
    std::ofstream(dir.path() / "g.toml") << same;
  }
  const CliResult annotated = run_in(dir.path(), "sweep g.toml --out s");
  EXPECT_EQ(annotated.status, 0) << annotated.stderr_text;
  EXPECT_NE(annotated.stderr_text.find("2 of 2 runs already complete"), std::string::npos)
      << annotated.stderr_text;
  // The same experiment from an edited spec: named as such, not as "a different experiment".
  std::ofstream(dir.path() / "g.toml") << grid(two_rooms(), "", "", "61", "2");
  const CliResult edited = run_in(dir.path(), "sweep g.toml --out s");
  EXPECT_EQ(edited.status, 2);
  EXPECT_NE(edited.stderr_text.find("another version of its spec"), std::string::npos)
      << edited.stderr_text;
}

}  // namespace
}  // namespace tabv::test
