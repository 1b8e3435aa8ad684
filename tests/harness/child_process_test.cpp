// Crash isolation: a child that exits, crashes or hangs is reported as such, and the time
// limit really ends a hanging child (SIGTERM, then SIGKILL when it ignores SIGTERM).

#include "harness/child_process.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <stdexcept>
#include <vector>

#include "tests/support/temp_dir.hpp"

namespace tabv::harness {
namespace {

ChildOutcome run_sh(const std::string& script, ChildLimits limits, const test::TempDir& dir) {
  ChildProcess p({"/bin/sh", "-c", script}, dir.path() / "log.txt", limits);
  return p.wait();
}

TEST(ChildProcessTest, ReportsExitCodeAndCapturesOutput) {
  test::TempDir dir;
  const auto o = run_sh("echo hello; echo oops >&2; exit 3", {}, dir);
  EXPECT_EQ(o.kind, ChildOutcome::Kind::kExited);
  EXPECT_EQ(o.exit_code, 3);
  EXPECT_FALSE(o.ok());
  EXPECT_EQ(tail_of_file(dir.path() / "log.txt"), "hello oops");
}

TEST(ChildProcessTest, ReportsTheSignalOfACrash) {
  test::TempDir dir;
  const auto o = run_sh("kill -SEGV $$", {}, dir);
  EXPECT_EQ(o.kind, ChildOutcome::Kind::kSignaled);
  EXPECT_EQ(o.signal, SIGSEGV);
  EXPECT_NE(o.describe().find("signal 11"), std::string::npos);
}

TEST(ChildProcessTest, TimeLimitEndsAHangingChild) {
  test::TempDir dir;
  const auto o = run_sh("sleep 30", {.wall_s = 0.2, .kill_grace_s = 1}, dir);
  EXPECT_EQ(o.kind, ChildOutcome::Kind::kTimedOut);
}

TEST(ChildProcessTest, SigkillFollowsAnIgnoredSigterm) {
  test::TempDir dir;
  const auto o = run_sh("trap '' TERM; while :; do sleep 0.05; done", {.wall_s = 0.2, .kill_grace_s = 0.3}, dir);
  EXPECT_EQ(o.kind, ChildOutcome::Kind::kTimedOut);
  EXPECT_EQ(o.signal, SIGKILL);
}

TEST(ChildProcessTest, MemoryLimitStopsAGreedyChild) {
  if (!kAddressSpaceLimitApplies) GTEST_SKIP() << "no RLIMIT_AS under AddressSanitizer";
  test::TempDir dir;
  // A shell asked to build a 200 MB string under a 64 MB address-space limit fails.
  const auto o = run_sh("x=$(head -c 200000000 /dev/zero | tr '\\0' a); echo ${#x}",
                        {.memory_mb = 64}, dir);
  EXPECT_FALSE(o.ok());
}

// The forked form (no exec), as sweeps run their episodes: the same outcomes.
TEST(ChildProcessTest, ForkedBodyReportsExitCrashTimeoutAndMemory) {
  test::TempDir dir;
  auto run = [&](const std::function<int()>& body, ChildLimits limits) {
    ChildProcess p(body, dir.path() / "log.txt", limits);
    return p.wait();
  };
  const auto exited = run([] { std::printf("hello\n"); return 3; }, {});
  EXPECT_EQ(exited.kind, ChildOutcome::Kind::kExited);
  EXPECT_EQ(exited.exit_code, 3);
  EXPECT_EQ(tail_of_file(dir.path() / "log.txt"), "hello");
  const auto threw = run([]() -> int { throw std::runtime_error("boom"); }, {});
  EXPECT_EQ(threw.exit_code, 1);
  const auto crashed = run([] { ::raise(SIGSEGV); return 0; }, {});
  EXPECT_EQ(crashed.kind, ChildOutcome::Kind::kSignaled);
  EXPECT_EQ(crashed.signal, SIGSEGV);
  const auto hung = run([] { while (true) ::pause(); return 0; }, {.wall_s = 0.2, .kill_grace_s = 1});
  EXPECT_EQ(hung.kind, ChildOutcome::Kind::kTimedOut);
  if (!kAddressSpaceLimitApplies) return;  // no RLIMIT_AS under AddressSanitizer
  const auto greedy = run(
      [] {
        std::vector<std::vector<char>> hog;
        for (int i = 0; i < 64; ++i) hog.emplace_back(std::size_t{64} << 20, 'a');  // 4 GiB
        return 0;
      },
      {.memory_mb = 256});
  EXPECT_FALSE(greedy.ok());
}

}  // namespace
}  // namespace tabv::harness
