#include "scenarios/mesh_io.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/input_error.hpp"
#include "scenarios/input_file.hpp"

namespace tabv::scenarios {
namespace {

/// Fixed notation, six decimals, locale-independent (std::to_chars); -0.000000 becomes 0.000000.
void append_fixed(std::string& line, double v) {
  if (std::abs(v) < 5e-7) v = 0.0;
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
  line.append(buf, ec == std::errc() ? end : buf);
}

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

/// Splits on spaces and tabs.
std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

class ObjParser {
 public:
  explicit ObjParser(const std::filesystem::path& file) : file_(file.string()) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(file_, "mesh", "line " + std::to_string(line_) + ": " + problem);
  }

  void line(std::string_view text) {
    ++line_;
    if (const auto hash = text.find('#'); hash != std::string_view::npos)
      text = text.substr(0, hash);
    const auto t = tokens(trim(text));
    if (t.empty()) return;
    if (t[0] == "v") {
      if (t.size() < 4 || t.size() > 5) fail("a vertex needs x y z [w]");
      mesh_.vertices.emplace_back(number(t[1]), number(t[2]), number(t[3]));
    } else if (t[0] == "f") {
      if (t.size() < 4) fail("a face needs at least 3 vertices");
      const int first = index(t[1]);
      int previous = index(t[2]);
      for (std::size_t i = 3; i < t.size(); ++i) {  // fan triangulation
        const int current = index(t[i]);
        mesh_.triangles.emplace_back(first, previous, current);
        previous = current;
      }
    }
    // vt, vn, vp, usemtl, mtllib, o, g, s, l and anything else: not geometry we use.
  }

  TriangleMesh finish() {
    if (mesh_.triangles.empty())
      throw InputError(file_, "mesh", "no triangles (no 'f' lines with 3 or more vertices)");
    return std::move(mesh_);
  }

 private:
  double number(std::string_view s) const {
    double v = 0.0;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v))
      fail("not a number: '" + std::string(s) + "'");
    return v;
  }

  /// "i", "i/t", "i//n" or "i/t/n"; i is 1-based, or negative counting back from the last
  /// vertex read so far.
  int index(std::string_view s) const {
    s = s.substr(0, s.find('/'));
    long long i = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), i);
    if (ec != std::errc() || end != s.data() + s.size() || i == 0)
      fail("bad vertex index '" + std::string(s) + "'");
    const auto n = static_cast<long long>(mesh_.vertices.size());
    const long long zero_based = i > 0 ? i - 1 : n + i;
    if (zero_based < 0 || zero_based >= n)
      fail("vertex index " + std::to_string(i) + " out of range (" + std::to_string(n) +
           " vertices so far)");
    return static_cast<int>(zero_based);
  }

  std::string file_;
  int line_ = 0;
  TriangleMesh mesh_;
};

}  // namespace

void write_obj(const TriangleMesh& mesh, std::ostream& out) {
  std::string text = "# tabvbench scene mesh: " + std::to_string(mesh.vertices.size()) +
                     " vertices, " + std::to_string(mesh.triangles.size()) +
                     " triangles; metres, z up\n";
  text.reserve(text.size() + mesh.vertices.size() * 40 + mesh.triangles.size() * 24);
  for (const auto& v : mesh.vertices) {
    text += "v ";
    append_fixed(text, v.x());
    text += ' ';
    append_fixed(text, v.y());
    text += ' ';
    append_fixed(text, v.z());
    text += '\n';
  }
  for (const auto& t : mesh.triangles) {
    text += "f " + std::to_string(t[0] + 1) + ' ' + std::to_string(t[1] + 1) + ' ' +
            std::to_string(t[2] + 1) + '\n';
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

TriangleMesh read_obj(const std::filesystem::path& file) {
  return parse_obj(read_input_file(file, "mesh", kMaxMeshBytes), file);
}

TriangleMesh parse_obj(std::string_view text, const std::filesystem::path& file) {
  ObjParser parser(file);
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    parser.line(std::string(text.substr(begin, end - begin)));
    begin = end + 1;
  }
  return parser.finish();
}

}  // namespace tabv::scenarios
