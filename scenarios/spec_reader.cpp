#include "scenarios/spec_reader.hpp"

#include <charconv>
#include <cmath>
#include <random>
#include <sstream>

#include "scenarios/input_error.hpp"
#include "scenarios/spec.hpp"

namespace tabv::scenarios {
namespace {

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date/time";
  }
}

std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::string format_number(double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

bool is_identifier_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.';
}

}  // namespace

void SpecReader::fail(const std::string& path, const std::string& problem) const {
  throw InputError(file_, path, problem);
}

std::uint64_t variable_seed(std::uint64_t scene_seed, std::string_view key_path) {
  return splitmix64(scene_seed ^ splitmix64(fnv1a(key_path)));
}

std::uint64_t SpecReader::stream_seed(const std::string& path) const {
  return variable_seed(seed_, path);
}

double SpecReader::unit_draw(const std::string& path) const {
  std::mt19937_64 gen(stream_seed(path));
  return static_cast<double>(gen() >> 11) * 0x1.0p-53;  // 53 random bits in [0, 1)
}

void SpecReader::read_params(const toml::table& root) {
  const toml::node* node = find(root, "", "params");
  if (node == nullptr) return;
  const toml::table& params = table(*node, "params");
  for (auto&& [name, value] : params) {
    const std::string path = "params." + std::string(name.str());
    if (value.is_string()) fail(path, "a parameter must be a number, range or jitter");
    const double v = number(value, path);
    params_.emplace(std::string(name.str()), v);
  }
}

const toml::node* SpecReader::find(const toml::table& table, const std::string& table_path,
                                   std::string_view key) {
  const std::string path =
      table_path.empty() ? std::string(key) : table_path + "." + std::string(key);
  const toml::node* node = table.get(key);
  if (node != nullptr) mark(path);
  return node;
}

double SpecReader::evaluate(const std::string& expression, const std::string& path) const {
  // A sum of terms: [sign] (number | parameter name), separated by + or -.
  double total = 0.0;
  std::size_t i = 0;
  bool expect_term = true;
  double sign = 1.0;
  int terms = 0;
  while (i < expression.size()) {
    const char c = expression[i];
    if (c == ' ' || c == '\t') {
      ++i;
    } else if (c == '+' || c == '-') {
      if (!expect_term) expect_term = true;
      if (c == '-') sign = -sign;
      ++i;
    } else if (is_identifier_char(c)) {
      if (!expect_term) fail(path, "malformed expression '" + expression + "'");
      std::size_t j = i;
      while (j < expression.size() && is_identifier_char(expression[j])) ++j;
      const std::string token = expression.substr(i, j - i);
      double value = 0.0;
      if ((token[0] >= '0' && token[0] <= '9') || token[0] == '.') {
        auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
        if (ec != std::errc() || end != token.data() + token.size())
          fail(path, "malformed number '" + token + "' in '" + expression + "'");
      } else {
        auto it = params_.find(token);
        if (it == params_.end())
          fail(path, "unknown parameter '" + token + "' (define it under [params])");
        value = it->second;
      }
      total += sign * value;
      sign = 1.0;
      expect_term = false;
      ++terms;
      i = j;
    } else {
      fail(path, "unexpected '" + std::string(1, c) + "' in expression '" + expression + "'");
    }
  }
  if (terms == 0 || expect_term) fail(path, "malformed expression '" + expression + "'");
  return total;
}

namespace {

// Every number of a scene spec is a length in metres or a small count or fraction: anything
// beyond this is a typo or hostile (1e308 reached CGAL as "could not triangulate").
constexpr double kMaxSpecMagnitude = 1.0e4;

std::string magnitude_problem(double v) {
  std::ostringstream s;
  s << "must be a finite number within +-" << kMaxSpecMagnitude << ", got " << v;
  return s.str();
}

}  // namespace

double SpecReader::number(const toml::node& node, const std::string& path) {
  mark(path);
  auto plain = [&](const toml::node& n, const std::string& p) -> double {
    mark(p);
    double v = 0.0;
    if (const auto* i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else if (const auto* f = n.as_floating_point()) {
      v = f->get();
    } else {
      fail(p, "expected a number, got " + type_name(n));
    }
    if (!std::isfinite(v)) fail(p, "must be finite");
    if (std::abs(v) > kMaxSpecMagnitude) fail(p, magnitude_problem(v));
    return v;
  };
  if (node.is_number()) return plain(node, path);
  if (const auto* s = node.as_string()) {
    const double v = evaluate(s->get(), path);
    if (!std::isfinite(v) || std::abs(v) > kMaxSpecMagnitude) fail(path, magnitude_problem(v));
    return v;
  }
  if (const auto* t = node.as_table()) {
    const toml::node* min = find(*t, path, "min");
    const toml::node* max = find(*t, path, "max");
    const toml::node* value = find(*t, path, "value");
    const toml::node* jitter = find(*t, path, "jitter");
    double lo = 0.0;
    double hi = 0.0;
    if (min != nullptr && max != nullptr && value == nullptr && jitter == nullptr) {
      lo = plain(*min, path + ".min");
      hi = plain(*max, path + ".max");
      if (lo > hi)
        fail(path, "min " + format_number(lo) + " is greater than max " + format_number(hi));
    } else if (value != nullptr && jitter != nullptr && min == nullptr && max == nullptr) {
      const double v = plain(*value, path + ".value");
      const double j = plain(*jitter, path + ".jitter");
      if (j < 0.0) fail(path + ".jitter", "must not be negative, got " + format_number(j));
      lo = v - j;
      hi = v + j;
    } else {
      fail(path, "a variable number is {min = a, max = b} or {value = v, jitter = j}");
    }
    return lo + (hi - lo) * unit_draw(path);
  }
  fail(path, "expected a number, got " + type_name(node));
}

int SpecReader::integer(const toml::node& node, const std::string& path) {
  mark(path);
  auto plain = [&](const toml::node& n, const std::string& p) -> std::int64_t {
    mark(p);
    const auto* i = n.as_integer();
    if (i == nullptr) fail(p, "expected an integer, got " + type_name(n));
    if (i->get() < -1000000 || i->get() > 1000000)
      fail(p, "out of range: " + std::to_string(i->get()));
    return i->get();
  };
  if (node.is_integer()) return static_cast<int>(plain(node, path));
  if (const auto* t = node.as_table()) {
    const toml::node* min = find(*t, path, "min");
    const toml::node* max = find(*t, path, "max");
    const toml::node* value = find(*t, path, "value");
    const toml::node* jitter = find(*t, path, "jitter");
    std::int64_t lo = 0;
    std::int64_t hi = 0;
    if (min != nullptr && max != nullptr && value == nullptr && jitter == nullptr) {
      lo = plain(*min, path + ".min");
      hi = plain(*max, path + ".max");
      if (lo > hi)
        fail(path, "min " + std::to_string(lo) + " is greater than max " + std::to_string(hi));
    } else if (value != nullptr && jitter != nullptr && min == nullptr && max == nullptr) {
      const std::int64_t v = plain(*value, path + ".value");
      const std::int64_t j = plain(*jitter, path + ".jitter");
      if (j < 0) fail(path + ".jitter", "must not be negative, got " + std::to_string(j));
      lo = v - j;
      hi = v + j;
    } else {
      fail(path, "a variable integer is {min = a, max = b} or {value = v, jitter = j}");
    }
    const auto span = static_cast<double>(hi - lo + 1);
    const auto k = static_cast<std::int64_t>(std::floor(unit_draw(path) * span));
    return static_cast<int>(std::min(lo + k, hi));
  }
  fail(path, "expected an integer, got " + type_name(node));
}

std::string SpecReader::string(const toml::node& node, const std::string& path) {
  mark(path);
  const auto* s = node.as_string();
  if (s == nullptr) fail(path, "expected a string, got " + type_name(node));
  return s->get();
}

bool SpecReader::boolean(const toml::node& node, const std::string& path) {
  mark(path);
  const auto* b = node.as_boolean();
  if (b == nullptr) fail(path, "expected true or false, got " + type_name(node));
  return b->get();
}

Eigen::Vector2d SpecReader::vec2(const toml::node& node, const std::string& path) {
  const toml::array& a = array(node, path);
  if (a.size() != 2) fail(path, "expected [x, y], got " + std::to_string(a.size()) + " values");
  return {number(a[0], path + "[0]"), number(a[1], path + "[1]")};
}

Eigen::Vector3d SpecReader::vec3(const toml::node& node, const std::string& path) {
  const toml::array& a = array(node, path);
  if (a.size() != 3) fail(path, "expected [x, y, z], got " + std::to_string(a.size()) + " values");
  return {number(a[0], path + "[0]"), number(a[1], path + "[1]"), number(a[2], path + "[2]")};
}

const toml::table& SpecReader::table(const toml::node& node, const std::string& path) {
  mark(path);
  const auto* t = node.as_table();
  if (t == nullptr) fail(path, "expected a table, got " + type_name(node));
  return *t;
}

const toml::array& SpecReader::array(const toml::node& node, const std::string& path) {
  mark(path);
  const auto* a = node.as_array();
  if (a == nullptr) fail(path, "expected an array, got " + type_name(node));
  return *a;
}

void SpecReader::check_unread(const toml::node& node, const std::string& path) const {
  if (!path.empty() && !read_.contains(path)) fail(path, "unknown key");
  if (const auto* t = node.as_table()) {
    for (auto&& [k, v] : *t)
      check_unread(v, path.empty() ? std::string(k.str()) : path + "." + std::string(k.str()));
  } else if (const auto* a = node.as_array()) {
    for (std::size_t i = 0; i < a->size(); ++i)
      check_unread((*a)[i], path + "[" + std::to_string(i) + "]");
  }
}

void SpecReader::reject_unread(const toml::table& root) const { check_unread(root, ""); }

// ---- TableView ---------------------------------------------------------------------------

std::string TableView::key(std::string_view name) const {
  return path_.empty() ? std::string(name) : path_ + "." + std::string(name);
}

bool TableView::has(std::string_view name) const { return table_->contains(name); }

const toml::node& TableView::required(std::string_view name) {
  const toml::node* node = reader_->find(*table_, path_, name);
  if (node == nullptr) reader_->fail(key(name), "missing (required)");
  return *node;
}

double TableView::number(std::string_view name, double fallback) {
  const toml::node* node = reader_->find(*table_, path_, name);
  return node ? reader_->number(*node, key(name)) : fallback;
}

double TableView::number(std::string_view name) {
  return reader_->number(required(name), key(name));
}

std::optional<double> TableView::optional_number(std::string_view name) {
  const toml::node* node = reader_->find(*table_, path_, name);
  if (node == nullptr) return std::nullopt;
  return reader_->number(*node, key(name));
}

double TableView::positive(std::string_view name, double fallback) {
  const double v = number(name, fallback);
  if (!(v > 0.0)) reader_->fail(key(name), "must be positive, got " + format_number(v));
  return v;
}

double TableView::positive(std::string_view name) {
  const double v = number(name);
  if (!(v > 0.0)) reader_->fail(key(name), "must be positive, got " + format_number(v));
  return v;
}

int TableView::integer(std::string_view name, int fallback) {
  const toml::node* node = reader_->find(*table_, path_, name);
  return node ? reader_->integer(*node, key(name)) : fallback;
}

int TableView::integer(std::string_view name) {
  return reader_->integer(required(name), key(name));
}

std::string TableView::string(std::string_view name, const std::string& fallback) {
  const toml::node* node = reader_->find(*table_, path_, name);
  return node ? reader_->string(*node, key(name)) : fallback;
}

std::string TableView::string(std::string_view name) {
  return reader_->string(required(name), key(name));
}

bool TableView::boolean(std::string_view name, bool fallback) {
  const toml::node* node = reader_->find(*table_, path_, name);
  return node ? reader_->boolean(*node, key(name)) : fallback;
}

Eigen::Vector2d TableView::vec2(std::string_view name) {
  return reader_->vec2(required(name), key(name));
}

Eigen::Vector3d TableView::vec3(std::string_view name) {
  return reader_->vec3(required(name), key(name));
}

std::optional<Eigen::Vector3d> TableView::optional_vec3(std::string_view name) {
  const toml::node* node = reader_->find(*table_, path_, name);
  if (node == nullptr) return std::nullopt;
  return reader_->vec3(*node, key(name));
}

std::vector<Eigen::Vector3d> TableView::points3(std::string_view name) {
  std::vector<Eigen::Vector3d> out;
  const toml::node* node = reader_->find(*table_, path_, name);
  if (node == nullptr) return out;
  const toml::array& a = reader_->array(*node, key(name));
  for (std::size_t i = 0; i < a.size(); ++i)
    out.push_back(reader_->vec3(a[i], key(name) + "[" + std::to_string(i) + "]"));
  return out;
}

std::optional<TableView> TableView::table(std::string_view name) {
  const toml::node* node = reader_->find(*table_, path_, name);
  if (node == nullptr) return std::nullopt;
  return TableView(*reader_, reader_->table(*node, key(name)), key(name));
}

std::vector<TableView> TableView::tables(std::string_view name) {
  std::vector<TableView> out;
  const toml::node* node = reader_->find(*table_, path_, name);
  if (node == nullptr) return out;
  const toml::array& a = reader_->array(*node, key(name));
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string p = key(name) + "[" + std::to_string(i) + "]";
    out.emplace_back(*reader_, reader_->table(a[i], p), p);
  }
  return out;
}

}  // namespace tabv::scenarios
