#include "harness/run_worker.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>

namespace tabv::harness {
namespace {

bool write_all(int fd, const void* data, std::size_t size) {
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t size) {
  auto* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = ::read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;  // 0: the sweep closed the pipe
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// A request: u32 count, then count strings as u32 length + bytes: the log file, then argv.
std::string encode(const std::vector<std::string>& strings) {
  std::string out;
  const auto put = [&out](std::uint32_t v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  };
  put(static_cast<std::uint32_t>(strings.size()));
  for (const auto& s : strings) {
    put(static_cast<std::uint32_t>(s.size()));
    out += s;
  }
  return out;
}

bool read_request(int fd, std::vector<std::string>& strings) {
  std::uint32_t count = 0;
  if (!read_all(fd, &count, sizeof count)) return false;
  strings.assign(count, {});
  for (auto& s : strings) {
    std::uint32_t size = 0;
    if (!read_all(fd, &size, sizeof size)) return false;
    s.resize(size);
    if (size > 0 && !read_all(fd, s.data(), size)) return false;
  }
  return !strings.empty();
}

void redirect_output(const std::string& log_file) {
  std::fflush(nullptr);
  const int fd = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return;  // the run's output is lost, the run is not
  ::dup2(fd, STDOUT_FILENO);
  ::dup2(fd, STDERR_FILENO);
  ::close(fd);
}

/// The worker's life: a run per request until the sweep closes the pipe or a run fails.
int serve(int request_fd, int response_fd, const RunWorker::Body& body) {
  std::vector<std::string> request;
  while (read_request(request_fd, request)) {
    redirect_output(request.front());
    const std::vector<std::string> argv(request.begin() + 1, request.end());
    std::int32_t code = 1;
    try {
      code = body(argv);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
    } catch (...) {
      std::fprintf(stderr, "error: unknown exception\n");
    }
    std::fflush(nullptr);
    if (!write_all(response_fd, &code, sizeof code)) return 1;
    if (code != 0) return code;
  }
  return 0;
}

}  // namespace

RunWorker::RunWorker(Body body, const ChildLimits& limits, int max_runs) : max_runs_(max_runs) {
  int request[2], response[2];
  if (::pipe2(request, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("RunWorker: pipe failed: ") + std::strerror(errno));
  if (::pipe2(response, O_CLOEXEC) != 0) {
    ::close(request[0]);
    ::close(request[1]);
    throw std::runtime_error(std::string("RunWorker: pipe failed: ") + std::strerror(errno));
  }
  child_ = std::make_unique<ChildProcess>(
      [&] {
        ::close(request[1]);
        ::close(response[0]);
        return serve(request[0], response[1], body);
      },
      "/dev/null", limits);
  ::close(request[0]);
  ::close(response[1]);
  request_fd_ = request[1];
  response_fd_ = response[0];
  ::fcntl(response_fd_, F_SETFL, ::fcntl(response_fd_, F_GETFL) | O_NONBLOCK);
}

RunWorker::~RunWorker() {
  ::close(request_fd_);
  ::close(response_fd_);
  child_.reset();  // SIGKILL to its group, then reaped (ChildProcess)
}

void RunWorker::start(const std::vector<std::string>& argv, const std::filesystem::path& log_file) {
  if (!available()) throw std::logic_error("RunWorker::start: the worker cannot take a run");
  std::vector<std::string> request = {log_file.string()};
  request.insert(request.end(), argv.begin(), argv.end());
  const std::string bytes = encode(request);
  child_->restart_wall_clock();
  run_start_ = std::chrono::steady_clock::now();
  busy_ = true;
  // A dead worker's pipe fails here (EPIPE; SIGPIPE is ignored by the sweep); poll() then
  // reports how it died.
  write_all(request_fd_, bytes.data(), bytes.size());
}

std::optional<ChildOutcome> RunWorker::poll() {
  if (!busy_) return std::nullopt;
  std::int32_t code = 0;
  const ssize_t n = ::read(response_fd_, &code, sizeof code);  // 4 bytes: written at once
  if (n == static_cast<ssize_t>(sizeof code)) {
    busy_ = false;
    ++runs_;
    if (code != 0) dead_ = true;  // it ends itself after a failed run
    ChildOutcome o;
    o.exit_code = code;
    o.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start_).count();
    return o;
  }
  if (auto o = child_->poll()) {  // died in the run: crash, kill, or the time limit
    busy_ = false;
    dead_ = true;
    if (o->kind == ChildOutcome::Kind::kExited && o->exit_code == 0) o->exit_code = 1;  // no answer
    if (o->kind != ChildOutcome::Kind::kTimedOut)
      o->wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start_).count();
    return o;
  }
  return std::nullopt;
}

}  // namespace tabv::harness
