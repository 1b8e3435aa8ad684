#include "harness/run_params.hpp"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <type_traits>

#include "harness/csv.hpp"
#include "harness/input_limits.hpp"
#include "scenarios/input_error.hpp"

namespace tabv::harness {
namespace {

// FNV-1a, 64 bit: a stable hash that does not change with the standard library.
std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string slug(std::string_view s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return out;
}

template <class T>
std::string text_of(const T& v) {
  if constexpr (std::is_same_v<T, std::string>)
    return v;
  else if constexpr (std::is_floating_point_v<T>)
    return csv_number(v);
  else
    return std::to_string(v);
}

}  // namespace

void RunParams::validate(const std::string& file, const std::string& prefix) const {
  require_positive_at_most(energy, kMaxBudget, file, prefix + "energy");
  require_positive_at_most(time, kMaxBudget, file, prefix + "time");
  require_seed(seed, file, prefix + "seed");
  require_seed(scene_seed, file, prefix + (prefix == "--" ? "scene-seed" : "scene_seed"));
  if (iterations < 0 || iterations > kMaxIterations) {
    throw scenarios::InputError(file, prefix + "iterations",
                                "must be in [0, " + std::to_string(kMaxIterations) + "], got " +
                                    std::to_string(iterations));
  }
  // 0 is "the default"; anything else (negative, nan, infinite) must be a real limit.
  if (sim_time_limit_s != 0.0) {
    require_positive_at_most(sim_time_limit_s, kMaxSimTimeLimitS, file,
                             prefix + (prefix == "--" ? "sim-time-limit" : "sim_time_limit"));
  }
}

std::string RunParams::canonical() const {
  std::ostringstream s;
  bool first = true;
  RunParams copy = *this;
  copy.visit([&](const char* name, const auto& field, const char*, const char*) {
    // A sim-time limit enters the id only when set (ids of runs without one stay as they were).
    if (std::string_view(name) == "sim_time_limit" && sim_time_limit_s <= 0) return;
    s << (first ? "" : ";") << name << "=" << text_of(field);
    first = false;
  });
  for (const auto& [key, value] : options) s << ";" << key << "=" << value;
  return s.str();
}

std::string RunParams::run_id() const {
  if (!given_run_id.empty()) return given_run_id;
  const std::string stem = std::filesystem::path(scene).stem().string();
  char hash[17];
  std::snprintf(hash, sizeof(hash), "%016llx", static_cast<unsigned long long>(fnv1a(canonical())));
  return slug(stem) + "_" + slug(planner) + "_e" + slug(csv_number(energy)) + "_t" +
         slug(csv_number(time)) + "_s" + std::to_string(seed) + "_" + std::string(hash, 8);
}

std::vector<std::string> RunParams::run_arguments() const {
  std::vector<std::string> a = {"run"};
  RunParams copy = *this;
  copy.visit([&](const char* name, const auto& field, const char* flag, const char*) {
    using T = std::remove_cvref_t<decltype(field)>;
    const std::string_view n(name);
    // Empty strings and zero iterations / limits are the defaults: not passed.
    if constexpr (std::is_same_v<T, std::string>) {
      if (field.empty()) return;
    }
    if ((n == "iterations" && iterations <= 0) || (n == "sim_time_limit" && sim_time_limit_s <= 0))
      return;
    a.push_back(flag);
    a.push_back(n == "scene" ? scene_path : text_of(field));
  });
  for (const auto& [key, value] : options) a.insert(a.end(), {"--set", key + "=" + value});
  a.insert(a.end(), {"--run-id", run_id()});
  return a;
}

}  // namespace tabv::harness
