#pragma once
// Crash isolation for sweeps: each run executes in a child process with a wall-time limit
// (SIGTERM, then SIGKILL after a grace period) and an address-space limit (RLIMIT_AS). A run
// that segfaults, aborts, throws or hangs cannot take the sweep down with it. A child never
// outlives the process that started it (PR_SET_PDEATHSIG): a sweep killed with kill -9 leaves
// no run behind writing into the folder its resumption will use.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

// AddressSanitizer reserves terabytes of address space for its shadow memory at start-up, so
// it cannot run under any RLIMIT_AS a sweep would set ("failed to allocate ... stack depot").
#if defined(__SANITIZE_ADDRESS__)
#define TABV_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TABV_ADDRESS_SANITIZER 1
#endif
#endif

namespace tabv::harness {

/// False in an AddressSanitizer build (scripts/sanitize.sh), where ChildLimits::memory_mb is
/// not applied: the limit is checked in the normal build, the memory errors in that one.
#ifdef TABV_ADDRESS_SANITIZER
inline constexpr bool kAddressSpaceLimitApplies = false;
#else
inline constexpr bool kAddressSpaceLimitApplies = true;
#endif

struct ChildLimits {
  double wall_s = 900;         ///< SIGTERM after this long
  double kill_grace_s = 5;     ///< then SIGKILL if it is still alive
  long long memory_mb = 2048;  ///< RLIMIT_AS of the child; 0: no limit (see kAddressSpaceLimitApplies)
};

/// How a child ended.
struct ChildOutcome {
  enum class Kind { kExited, kSignaled, kTimedOut };
  Kind kind = Kind::kExited;
  int exit_code = 0;  ///< valid for kExited
  int signal = 0;     ///< valid for kSignaled (and the signal that ended a kTimedOut child)
  double wall_s = 0;

  [[nodiscard]] bool ok() const { return kind == Kind::kExited && exit_code == 0; }
  /// "exit 1", "signal 11 (Segmentation fault)", "timeout after 900 s".
  [[nodiscard]] std::string describe() const;
};

/// A started child (argv[0] is an executable path; no shell). Its stdout and stderr go to
/// `log_file` (created or truncated). Not copyable.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& log_file,
               const ChildLimits& limits);
  /// A forked copy of this process that runs `body` and exits with its result, without an
  /// exec: no dynamic loading (libOSMesa pulls in LLVM: ~60 ms per exec here). Same limits,
  /// log redirection and process group. The caller must be single-threaded when it forks
  /// (the sweep's loop is), since only the forking thread exists in the child.
  ChildProcess(const std::function<int()>& body, const std::filesystem::path& log_file,
               const ChildLimits& limits);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  /// Non-blocking: enforces the time limit and returns the outcome once the child has ended.
  std::optional<ChildOutcome> poll();
  /// Blocks until the child has ended (enforcing the limit).
  ChildOutcome wait();
  /// Starts the wall-time limit afresh (a worker process's next run, harness/run_worker).
  /// No effect once the limit has been enforced.
  void restart_wall_clock();
  [[nodiscard]] pid_t pid() const { return pid_; }

 private:
  /// fork(); in the child: process group, log redirection, limits, then `then()` (never returns).
  template <class Then>
  void start(const std::filesystem::path& log_file, Then&& then);

  pid_t pid_ = -1;
  ChildLimits limits_;
  std::chrono::steady_clock::time_point start_;
  bool term_sent_ = false;
  bool kill_sent_ = false;
  std::chrono::steady_clock::time_point term_time_;
  std::optional<ChildOutcome> outcome_;
};

/// The last `max_bytes` of a file, trimmed to whole lines (for the `error` column).
[[nodiscard]] std::string tail_of_file(const std::filesystem::path& file,
                                       std::size_t max_bytes = 400);

}  // namespace tabv::harness
