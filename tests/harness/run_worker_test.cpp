// The sweep's worker processes: runs one after another in one process, each run's output in
// its own log, and per run the outcomes a process per run would give (exit code, exception,
// crash, time limit, memory limit), a failed or crashed run ending its worker.

#include "harness/run_worker.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/temp_dir.hpp"

namespace tabv::harness {
namespace {

/// The runs' body: argv[1] says what the run does.
int body(const std::vector<std::string>& argv) {
  const std::string& what = argv.at(1);
  if (what == "pid") {  // prints its name, writes the worker's pid into argv[2]
    std::printf("run %s\n", argv.at(2).c_str());
    std::ofstream(argv.at(2)) << ::getpid();
    return 0;
  }
  if (what == "exit") return std::stoi(argv.at(2));
  if (what == "throw") throw std::runtime_error("boom");
  if (what == "segv") ::raise(SIGSEGV);
  if (what == "hang")
    while (true) ::pause();
  if (what == "greedy") {
    std::vector<std::vector<char>> hog;
    for (int i = 0; i < 64; ++i) hog.emplace_back(std::size_t{64} << 20, 'a');  // 4 GiB
    return 0;
  }
  return 99;
}

ChildOutcome wait_for(RunWorker& worker) {
  while (true) {
    if (auto o = worker.poll()) return *o;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

ChildOutcome run(RunWorker& worker, const std::vector<std::string>& argv, const std::filesystem::path& log) {
  std::vector<std::string> full = {"tabvbench"};
  full.insert(full.end(), argv.begin(), argv.end());
  worker.start(full, log);
  return wait_for(worker);
}

/// Whether the process has ended (gone, or a zombie left to an init that does not reap).
bool ended(long pid) {
  if (::kill(static_cast<pid_t>(pid), 0) != 0) return true;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string id, name, state;
  stat >> id >> name >> state;
  return state == "Z" || state == "X";
}

long read_pid(const std::filesystem::path& file) {
  long pid = 0;
  std::ifstream(file) >> pid;
  return pid;
}

TEST(RunWorkerTest, RunsOneAfterAnotherInOneProcessEachWithItsOwnLog) {
  test::TempDir dir;
  RunWorker worker(body, {});
  for (int i = 0; i < 3; ++i) {
    const auto file = dir.path() / ("pid" + std::to_string(i));
    const auto o = run(worker, {"pid", file.string()}, dir.path() / ("log" + std::to_string(i)));
    EXPECT_TRUE(o.ok()) << o.describe();
    EXPECT_EQ(read_pid(file), worker.pid());
    EXPECT_EQ(tail_of_file(dir.path() / ("log" + std::to_string(i))), "run " + file.string());
  }
  EXPECT_TRUE(worker.available());
}

TEST(RunWorkerTest, AFailedRunIsReportedAndEndsTheWorker) {
  test::TempDir dir;
  RunWorker worker(body, {});
  const auto o = run(worker, {"exit", "3"}, dir.path() / "log");
  EXPECT_EQ(o.kind, ChildOutcome::Kind::kExited);
  EXPECT_EQ(o.exit_code, 3);
  EXPECT_FALSE(worker.available());

  RunWorker second(body, {});
  const auto threw = run(second, {"throw"}, dir.path() / "log2");
  EXPECT_EQ(threw.kind, ChildOutcome::Kind::kExited);
  EXPECT_EQ(threw.exit_code, 1);
  EXPECT_EQ(tail_of_file(dir.path() / "log2"), "error: boom");
  EXPECT_FALSE(second.available());
}

TEST(RunWorkerTest, CrashTimeoutAndMemoryLimitArePerRun) {
  test::TempDir dir;
  {
    RunWorker worker(body, {});
    ASSERT_TRUE(run(worker, {"pid", (dir.path() / "p").string()}, dir.path() / "log").ok());
    const auto crashed = run(worker, {"segv"}, dir.path() / "log");
    EXPECT_EQ(crashed.kind, ChildOutcome::Kind::kSignaled);
    EXPECT_EQ(crashed.signal, SIGSEGV);
    EXPECT_FALSE(worker.available());
  }
  {
    // The limit counts from each run's start, not the worker's: the first run's time is
    // not charged to the second.
    RunWorker worker(body, {.wall_s = 0.3, .kill_grace_s = 1});
    ASSERT_TRUE(run(worker, {"pid", (dir.path() / "p").string()}, dir.path() / "log").ok());
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    ASSERT_TRUE(run(worker, {"pid", (dir.path() / "p").string()}, dir.path() / "log").ok());
    const auto hung = run(worker, {"hang"}, dir.path() / "log");
    EXPECT_EQ(hung.kind, ChildOutcome::Kind::kTimedOut);
    EXPECT_FALSE(worker.available());
  }
  if (kAddressSpaceLimitApplies) {  // no RLIMIT_AS under AddressSanitizer
    RunWorker worker(body, {.memory_mb = 256});
    const auto greedy = run(worker, {"greedy"}, dir.path() / "log");
    EXPECT_FALSE(greedy.ok());
    EXPECT_NE(tail_of_file(dir.path() / "log").find("bad_alloc"), std::string::npos);
  }
}

TEST(RunWorkerTest, RetiresAfterMaxRuns) {
  test::TempDir dir;
  RunWorker worker(body, {}, /*max_runs=*/2);
  EXPECT_TRUE(run(worker, {"pid", (dir.path() / "p").string()}, dir.path() / "log").ok());
  EXPECT_TRUE(worker.available());
  EXPECT_TRUE(run(worker, {"pid", (dir.path() / "p").string()}, dir.path() / "log").ok());
  EXPECT_FALSE(worker.available());
  EXPECT_THROW(worker.start({"tabvbench", "pid", "x"}, dir.path() / "log"), std::logic_error);
}

// A worker never outlives the process that started it (a sweep killed with kill -9 leaves
// no run writing into the folder its resumption will reuse).
TEST(RunWorkerTest, DiesWithItsSweep) {
  test::TempDir dir;
  const auto pid_file = dir.path() / "worker_pid";
  const pid_t sweep = ::fork();
  ASSERT_GE(sweep, 0);
  if (sweep == 0) {  // the "sweep": starts a worker on a hanging run, then dies abruptly
    RunWorker worker(body, {});
    std::ofstream(pid_file) << worker.pid();
    worker.start({"tabvbench", "hang"}, dir.path() / "log");
    ::_exit(0);  // no destructor: the worker is not killed by us
  }
  int status = 0;
  ::waitpid(sweep, &status, 0);
  const long worker = read_pid(pid_file);
  ASSERT_GT(worker, 0);
  // The kernel delivers SIGKILL when the parent dies; give it a moment to act.
  bool gone = false;
  for (int i = 0; i < 500 && !gone; ++i) {
    gone = ended(worker);
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(gone) << "worker " << worker << " outlived its sweep";
}

}  // namespace
}  // namespace tabv::harness
