#include "harness/manifest.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <thread>

#include "harness/atomic_file.hpp"
#include "harness/run_folder.hpp"
#include "harness/sweep.hpp"
#include "scenarios/input_error.hpp"
#include "scenarios/input_file.hpp"

namespace tabv::harness {
namespace {

namespace fs = std::filesystem;

// A manifest lists every run of a grid of at most kMaxGridRuns (about 200 bytes each).
constexpr std::size_t kMaxManifestBytes = std::size_t{512} << 20;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {0};
  ::gethostname(buf, sizeof(buf) - 1);
  return buf;
}

// The shape every reader relies on: an object whose "experiment" is a string and whose "runs"
// lists objects with string "run_id" (a plain folder name) and "params"; "build", when present,
// an object of strings. Anything else is a damaged or foreign file: bad input naming the key.
void check_shape(const nlohmann::json& j, const fs::path& p) {
  auto fail = [&](const std::string& key, const std::string& what) {
    throw scenarios::InputError(p.string(), key, what);
  };
  if (!j.is_object()) fail("(file)", "not a manifest: expected a JSON object");
  if (!j.contains("experiment") || !j["experiment"].is_string())
    fail("experiment", "expected a string");
  if (!j.contains("runs") || !j["runs"].is_array()) fail("runs", "expected an array");
  for (std::size_t i = 0; i < j["runs"].size(); ++i) {
    const auto& r = j["runs"][i];
    const std::string key = "runs[" + std::to_string(i) + "]";
    if (!r.is_object()) fail(key, "expected an object");
    if (!r.contains("run_id") || !r["run_id"].is_string()) fail(key + ".run_id", "expected a string");
    if (!is_safe_run_id(r["run_id"].get<std::string>()))
      fail(key + ".run_id", "'" + r["run_id"].get<std::string>() + "' is not a folder name");
    if (!r.contains("params") || !r["params"].is_string()) fail(key + ".params", "expected a string");
  }
  if (j.contains("build")) {
    const auto& b = j["build"];
    if (!b.is_object()) fail("build", "expected an object");
    for (const char* k : {"commit", "build_type"})
      if (b.contains(k) && !b[k].is_string()) fail(std::string("build.") + k, "expected a string");
  }
  if (j.contains("spec") && !j["spec"].is_string()) fail("spec", "expected a string");
}

nlohmann::json read_json(const fs::path& p) {
  return parse_manifest(scenarios::read_input_file(p, "(file)", kMaxManifestBytes), p);
}

}  // namespace

nlohmann::json parse_manifest(const std::string& text, const fs::path& p) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw scenarios::InputError(p.string(), "(file)", std::string("not a manifest: ") + e.what());
  }
  check_shape(j, p);
  return j;
}

std::string manifest_file_name(int shard_k, int shard_n) {
  if (shard_n <= 1) return "manifest.json";
  return "manifest.shard-" + std::to_string(shard_k) + "-of-" + std::to_string(shard_n) + ".json";
}

BuildInfo this_build() { return {TABV_GIT_COMMIT, TABV_BUILD_TYPE}; }

Manifest make_manifest(const ExperimentSpec& spec, const BuildInfo& build,
                       const std::vector<RunParams>& runs, int shard_k, int shard_n) {
  Manifest m;
  m.file_name = manifest_file_name(shard_k, shard_n);
  auto& j = m.json;
  j["schema"] = 1;
  j["experiment"] = spec.name;
  j["spec_file"] = fs::absolute(spec.file).string();
  j["spec"] = spec.text;
  j["build"] = {{"commit", build.commit}, {"build_type", build.build_type}};
  j["host"] = {{"name", host_name()}, {"cpus", std::thread::hardware_concurrency()}};
  j["shard"] = {{"k", shard_k}, {"n", shard_n}};
  j["limits"] = {{"run_wall_s", spec.limits.run_wall_s},
                 {"run_memory_mb", spec.limits.run_memory_mb}};
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : runs) list.push_back({{"run_id", r.run_id()}, {"params", r.canonical()}});
  j["runs"] = list;
  j["started"] = utc_now();
  j["finished"] = nullptr;
  return m;
}

void write_manifest(const fs::path& out, Manifest& manifest) {
  const auto path = out / manifest.file_name;
  if (fs::exists(path)) {
    const auto old = read_json(path);
    if (old.contains("started")) manifest.json["started"] = old["started"];
  }
  write_file_atomically(path, manifest.json.dump(2) + "\n");
}

void finish_manifest(const fs::path& out, Manifest& manifest) {
  manifest.json["finished"] = utc_now();
  write_file_atomically(out / manifest.file_name, manifest.json.dump(2) + "\n");
}

std::vector<nlohmann::json> read_manifests(const fs::path& out) {
  std::vector<nlohmann::json> all;
  if (!fs::is_directory(out)) return all;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(out)) {
    const auto name = e.path().filename().string();
    if (name.starts_with("manifest") && name.ends_with(".json")) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) all.push_back(read_json(f));
  return all;
}

void check_resumable(const fs::path& out, const ExperimentSpec& spec, const BuildInfo& build,
                     bool allow_mixed_builds, int shard_k, int shard_n) {
  if (fs::exists(out) && !fs::is_directory(out))
    throw scenarios::InputError(out.string(), "--out", "exists and is not a folder");
  for (const auto& m : read_manifests(out)) {
    const std::string where = (out / manifest_file_name(shard_k, shard_n)).string();
    if (m.value("experiment", "") != spec.name)
      throw scenarios::InputError(out.string(), "--out",
                                  "holds a different experiment ('" + m.value("experiment", "") +
                                      "'); choose another folder");
    if (!same_spec_content(m.value("spec", ""), spec.text))
      throw scenarios::InputError(out.string(), "--out",
                                  "holds experiment '" + spec.name +
                                      "' from another version of its spec (grid, options or "
                                      "limits differ); choose another folder");
    const auto commit = m["build"].value("commit", "");
    const auto type = m["build"].value("build_type", "");
    if (!allow_mixed_builds && (commit != build.commit || type != build.build_type))
      throw scenarios::InputError(where, "build",
                                  "folder was made by build " + commit + " (" + type +
                                      "), this is " + build.commit + " (" + build.build_type +
                                      "); use --allow-mixed-builds to resume anyway");
  }
}

}  // namespace tabv::harness
