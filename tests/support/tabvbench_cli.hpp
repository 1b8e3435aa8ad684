#pragma once
// Runs the built tabvbench binary as a user would, for the command-line tests: its exit status
// and what it printed, captured in files of a test's own folder.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace tabv::test {

struct CliResult {
  int status = -1;  ///< the exit status; -1 when killed by a signal (a crash)
  std::string stdout_text, stderr_text;
};

/// `tabvbench ARGS`, its output kept in `dir`; run from inside `dir` when `in_dir` (so that
/// relative paths in ARGS name files there).
inline CliResult run_tabvbench(const std::string& args, const std::filesystem::path& dir,
                               bool in_dir = false) {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = (in_dir ? "cd '" + dir.string() + "' && " : std::string()) +
                          std::string(TABV_BINARY_DIR) + "/tabvbench " + args + " >'" +
                          out.string() + "' 2>'" + err.string() + "'";
  const int raw = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  r.stdout_text = slurp(out);
  r.stderr_text = slurp(err);
  return r;
}

/// Lines in `s` (newline characters).
inline int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace tabv::test
