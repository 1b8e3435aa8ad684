#pragma once
// Reading a spec's TOML tree: every key read is recorded so that keys never read can be
// rejected afterwards (as Cartographer's config reader does), wrong types name the key, and
// any number may be a seeded variable. Only spec*.cpp include this (toml++ stays private).
//
// A number may be written as
//   3.5                       a fixed value
//   { min = 3.0, max = 4.0 }  uniform in [min, max] (integers: each integer equally likely)
//   { value = 3.5, jitter = 0.2 }   uniform in [value - jitter, value + jitter]
//   "room_w + 0.05"           a sum of [params] names and numbers (shared variables keep
//                             walls that meet aligned when a room size varies)
// Each variable draws from its own std::mt19937_64 seeded from the scene seed and a hash of its
// key path, so adding a field does not shift the values of the others.

#include <toml++/toml.h>

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace tabv::scenarios {

class SpecReader {
 public:
  SpecReader(std::string file, std::uint64_t seed) : file_(std::move(file)), seed_(seed) {}

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }

  /// Throws InputError(file, path, problem).
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const;

  /// A uniform draw in [0, 1) from the generator of `path` (deterministic per seed and path).
  [[nodiscard]] double unit_draw(const std::string& path) const;
  /// A generator for `path`, for sequences of draws (furniture placement).
  [[nodiscard]] std::uint64_t stream_seed(const std::string& path) const;

  /// Reads the optional top-level [params] table of named variables.
  void read_params(const toml::table& root);

  /// Marks `path` as read and returns the node of `key` in `table`, or nullptr if absent.
  const toml::node* find(const toml::table& table, const std::string& table_path,
                         std::string_view key);

  double number(const toml::node& node, const std::string& path);
  int integer(const toml::node& node, const std::string& path);
  std::string string(const toml::node& node, const std::string& path);
  bool boolean(const toml::node& node, const std::string& path);
  Eigen::Vector2d vec2(const toml::node& node, const std::string& path);
  Eigen::Vector3d vec3(const toml::node& node, const std::string& path);
  const toml::table& table(const toml::node& node, const std::string& path);
  const toml::array& array(const toml::node& node, const std::string& path);

  /// Throws InputError(file, path, "unknown key") for the first node never read.
  void reject_unread(const toml::table& root) const;

 private:
  double evaluate(const std::string& expression, const std::string& path) const;
  void mark(const std::string& path) { read_.insert(path); }
  void check_unread(const toml::node& node, const std::string& path) const;

  std::string file_;
  std::uint64_t seed_;
  std::set<std::string> read_;
  std::map<std::string, double, std::less<>> params_;
};

/// One table of the spec with its key path: the short way spec.cpp reads fields.
class TableView {
 public:
  TableView(SpecReader& reader, const toml::table& table, std::string path)
      : reader_(&reader), table_(&table), path_(std::move(path)) {}

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string key(std::string_view name) const;
  [[nodiscard]] bool has(std::string_view name) const;
  SpecReader& reader() const { return *reader_; }

  double number(std::string_view name, double fallback);
  double number(std::string_view name);  ///< required
  std::optional<double> optional_number(std::string_view name);
  /// Must be > 0: lengths, heights, thicknesses.
  double positive(std::string_view name, double fallback);
  double positive(std::string_view name);
  int integer(std::string_view name, int fallback);
  int integer(std::string_view name);
  std::string string(std::string_view name, const std::string& fallback);
  std::string string(std::string_view name);
  bool boolean(std::string_view name, bool fallback);
  Eigen::Vector2d vec2(std::string_view name);
  Eigen::Vector3d vec3(std::string_view name);
  std::optional<Eigen::Vector3d> optional_vec3(std::string_view name);
  std::vector<Eigen::Vector3d> points3(std::string_view name);  ///< [[x,y,z], ...], may be absent
  std::optional<TableView> table(std::string_view name);
  std::vector<TableView> tables(std::string_view name);  ///< array of tables, may be absent

 private:
  const toml::node& required(std::string_view name);
  SpecReader* reader_;
  const toml::table* table_;
  std::string path_;
};

}  // namespace tabv::scenarios
