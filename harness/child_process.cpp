#include "harness/child_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace tabv::harness {

std::string ChildOutcome::describe() const {
  switch (kind) {
    case Kind::kExited:
      return "exit " + std::to_string(exit_code);
    case Kind::kSignaled:
      return "signal " + std::to_string(signal) + " (" + ::strsignal(signal) + ")";
    case Kind::kTimedOut:
      return "timeout after " + std::to_string(static_cast<long long>(wall_s)) + " s";
  }
  return "unknown";
}

template <class Then>
void ChildProcess::start(const std::filesystem::path& log_file, Then&& then) {
  const std::string log = log_file.string();
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid_ == 0) {
    ::setpgid(0, 0);  // its own process group, so a timeout kills whatever it started too
    // Dies with its parent; the check covers a parent that died before the prctl.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    if (kAddressSpaceLimitApplies && limits_.memory_mb > 0) {
      const rlim_t bytes = static_cast<rlim_t>(limits_.memory_mb) * 1024 * 1024;
      const rlimit lim{bytes, bytes};
      ::setrlimit(RLIMIT_AS, &lim);
    }
    then();
    ::_exit(127);
  }
  ::setpgid(pid_, pid_);
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv,
                           const std::filesystem::path& log_file, const ChildLimits& limits)
    : limits_(limits), start_(std::chrono::steady_clock::now()) {
  if (argv.empty()) throw std::invalid_argument("ChildProcess: empty argv");
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  // Child: only async-signal-safe calls until exec.
  start(log_file, [&] { ::execv(cargv[0], cargv.data()); });
}

ChildProcess::ChildProcess(const std::function<int()>& body, const std::filesystem::path& log_file,
                           const ChildLimits& limits)
    : limits_(limits), start_(std::chrono::steady_clock::now()) {
  start(log_file, [&] {
    int code = 1;
    try {
      code = body();
    } catch (...) {
      code = 1;
    }
    std::fflush(nullptr);
    ::_exit(code);  // not exit(): the parent's atexit handlers and statics are not the child's
  });
}

ChildProcess::~ChildProcess() {
  if (!outcome_ && pid_ > 0) {
    ::kill(-pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
}

std::optional<ChildOutcome> ChildProcess::poll() {
  if (outcome_) return outcome_;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (r == pid_) {
    ChildOutcome o;
    o.wall_s = elapsed;
    if (term_sent_) {
      o.kind = ChildOutcome::Kind::kTimedOut;
      o.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
      o.wall_s = limits_.wall_s;
    } else if (WIFSIGNALED(status)) {
      o.kind = ChildOutcome::Kind::kSignaled;
      o.signal = WTERMSIG(status);
    } else {
      o.exit_code = WEXITSTATUS(status);
    }
    ::kill(-pid_, SIGKILL);  // anything the run left behind in its group
    outcome_ = o;
    return outcome_;
  }
  if (!term_sent_ && elapsed > limits_.wall_s) {
    ::kill(-pid_, SIGTERM);
    term_sent_ = true;
    term_time_ = now;
  } else if (term_sent_ && !kill_sent_ &&
             std::chrono::duration<double>(now - term_time_).count() > limits_.kill_grace_s) {
    ::kill(-pid_, SIGKILL);
    kill_sent_ = true;
  }
  return std::nullopt;
}

ChildOutcome ChildProcess::wait() {
  while (true) {
    if (auto o = poll()) return *o;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void ChildProcess::restart_wall_clock() {
  if (!term_sent_) start_ = std::chrono::steady_clock::now();
}

std::string tail_of_file(const std::filesystem::path& file, std::size_t max_bytes) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return {};
  std::string text((std::istreambuf_iterator<char>(in)), {});
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (text.size() > max_bytes) {
    text = text.substr(text.size() - max_bytes);
    if (const auto nl = text.find('\n'); nl != std::string::npos) text = text.substr(nl + 1);
  }
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

}  // namespace tabv::harness
