// `tabvbench sweep` end to end (issue 6): the same spec gives the same rows with --jobs 1 and
// --jobs 2, and a sweep killed with SIGKILL mid-way resumes into the same rows, rerunning only
// what had not finished.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "harness/csv.hpp"
#include "tests/support/temp_dir.hpp"

namespace tabv::test {
namespace {

namespace fs = std::filesystem;

const std::string kExe = std::string(TABV_BINARY_DIR) + "/tabvbench";

// Four short runs: two energy budgets x two seeds on the two-room scene.
fs::path write_spec(const fs::path& dir) {
  const fs::path spec = dir / "exp.toml";
  std::ofstream(spec) << "name = \"jobs-test\"\n[grid]\nscene = [\"" << TABV_SOURCE_DIR
                      << "/harness/experiments/scenes/two_rooms.toml\"]\nplanner = [\"bm-mcts\"]\n"
                         "energy = [150, 300]\ntime = [200]\nseeds = 2\n";
  return spec;
}

int sh(const std::string& cmd) {
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// run_id -> the row without its wall-clock columns (wall_s, plan_ms_mean, plan_ms_p95).
std::map<std::string, std::string> rows_without_wall_clock(const fs::path& summary) {
  const harness::CsvTable table = harness::parse_csv(read(summary));
  std::map<std::string, std::string> out;
  const auto& header = table.header;
  for (const auto& record : table.rows) {
    std::string key, row;
    for (std::size_t c = 0; c < header.size() && c < record.size(); ++c) {
      if (header[c] == "run_id") key = record[c];
      if (header[c] == "wall_s" || header[c] == "plan_ms_mean" || header[c] == "plan_ms_p95") continue;
      row += header[c] + "=" + record[c] + ";";
    }
    out[key] = row;
  }
  return out;
}

TEST(SweepCliTest, OneAndTwoJobsGiveIdenticalRows) {
  TempDir dir;
  const fs::path spec = write_spec(dir.path());
  ASSERT_EQ(sh(kExe + " sweep " + spec.string() + " --jobs 1 --out " + (dir.path() / "j1").string() + " >/dev/null 2>&1"), 0);
  ASSERT_EQ(sh(kExe + " sweep " + spec.string() + " --jobs 2 --out " + (dir.path() / "j2").string() + " >/dev/null 2>&1"), 0);
  const auto a = rows_without_wall_clock(dir.path() / "j1" / "summary.csv");
  const auto b = rows_without_wall_clock(dir.path() / "j2" / "summary.csv");
  EXPECT_EQ(a.size(), 4u);
  EXPECT_EQ(a, b);
}

TEST(SweepCliTest, SweepKilledMidwayResumesIntoTheSameRows) {
  TempDir dir;
  const fs::path spec = write_spec(dir.path());
  const fs::path out = dir.path() / "killed";
  // The sweep in its own process group (setsid), so SIGKILL reaches it and its running child.
  const std::string start = "setsid " + kExe + " sweep " + spec.string() + " --jobs 1 --out " + out.string() +
                            " >" + (dir.path() / "log").string() + " 2>&1 & echo $!";
  FILE* p = ::popen(start.c_str(), "r");
  ASSERT_NE(p, nullptr);
  long pid = 0;
  ASSERT_EQ(std::fscanf(p, "%ld", &pid), 1);
  ::pclose(p);
  // Kill it as soon as the first run is complete (its summary.csv written, the last file).
  auto complete_runs = [&] {
    int n = 0;
    std::error_code ec;
    if (fs::exists(out / "runs", ec))
      for (const auto& e : fs::directory_iterator(out / "runs", ec))
        n += fs::exists(e.path() / "summary.csv") && e.path().extension() != ".partial";
    return n;
  };
  for (int i = 0; i < 600 && complete_runs() < 1; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ::kill(-static_cast<pid_t>(pid), SIGKILL);
  for (int i = 0; i < 100 && ::kill(static_cast<pid_t>(pid), 0) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const int done_before = complete_runs();
  ASSERT_GE(done_before, 1);
  ASSERT_LT(done_before, 4) << "the sweep finished before it could be killed";

  ASSERT_EQ(sh(kExe + " sweep " + spec.string() + " --jobs 1 --out " + out.string() + " >" +
               (dir.path() / "log2").string() + " 2>&1"),
            0);
  EXPECT_NE(read(dir.path() / "log2").find(std::to_string(done_before) + " of 4 runs already complete"),
            std::string::npos)
      << read(dir.path() / "log2");
  ASSERT_EQ(sh(kExe + " sweep " + spec.string() + " --jobs 2 --out " + (dir.path() / "ref").string() +
               " >/dev/null 2>&1"),
            0);
  EXPECT_EQ(rows_without_wall_clock(out / "summary.csv"), rows_without_wall_clock(dir.path() / "ref" / "summary.csv"));
}

// The run id names a run by what it is, not by where its spec lies (issue 15): the same spec
// (its scene given relative to it) in two folders gives the same ids in the folders, the
// manifests and the summaries, and `regress` between the two sweeps finds nothing changed.
TEST(SweepCliTest, RunIdsDoNotDependOnTheSpecsFolder) {
  TempDir dir;
  std::vector<fs::path> outs;
  for (const fs::path folder : {dir.path() / "a", dir.path() / "b" / "deeper"}) {
    fs::create_directories(folder);
    fs::copy_file(fs::path(TABV_SOURCE_DIR) / "harness/experiments/scenes/two_rooms.toml", folder / "rooms.toml");
    std::ofstream(folder / "exp.toml") << "name = \"ids-test\"\n[grid]\nscene = [\"rooms.toml\"]\n"
                                          "planner = [\"bm-mcts\"]\nenergy = [150]\ntime = [200]\nseeds = 1\n";
    outs.push_back(folder / "out");
    ASSERT_EQ(sh(kExe + " sweep " + (folder / "exp.toml").string() + " --out " + outs.back().string() +
                 " >/dev/null 2>&1"),
              0);
  }
  std::vector<std::string> ids;
  for (const auto& out : outs) {
    const auto rows = rows_without_wall_clock(out / "summary.csv");
    ASSERT_EQ(rows.size(), 1u);
    const std::string id = rows.begin()->first;
    ids.push_back(id);
    EXPECT_TRUE(fs::exists(out / "runs" / id / "summary.csv")) << id;
    EXPECT_NE(read(out / "manifest.json").find("\"" + id + "\""), std::string::npos) << id;
    EXPECT_EQ(rows_without_wall_clock(out / "runs" / id / "summary.csv").begin()->first, id);
  }
  EXPECT_EQ(ids[0], ids[1]);
  const fs::path log = dir.path() / "regress.log";
  EXPECT_EQ(sh(kExe + " regress --baseline " + outs[0].string() + " --current " + outs[1].string() + " --out " +
               (dir.path() / "regress.md").string() + " >" + log.string() + " 2>&1"),
            0)
      << read(log);
  EXPECT_NE(read(log).find("0 changed runs"), std::string::npos) << read(log);
  EXPECT_NE(read(dir.path() / "regress.md").find("## Unpaired runs (0)"), std::string::npos);
}

}  // namespace
}  // namespace tabv::test
