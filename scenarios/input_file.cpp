#include "scenarios/input_file.hpp"

#include <algorithm>
#include <fstream>
#include <system_error>
#include <vector>

#include "scenarios/input_error.hpp"

namespace tabv::scenarios {
namespace fs = std::filesystem;

namespace {

std::string kind_of(const fs::file_status& s) {
  switch (s.type()) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::character:
    case fs::file_type::block:
      return "a device";
    case fs::file_type::fifo:
      return "a pipe";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

std::string mebibytes(std::size_t bytes) { return std::to_string(bytes >> 20) + " MiB"; }

}  // namespace

std::size_t check_input_file(const fs::path& file, const std::string& key,
                             std::size_t max_bytes) {
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (ec || !fs::exists(status)) throw InputError(file.string(), key, "no such file");
  if (!fs::is_regular_file(status))
    throw InputError(file.string(), key, "is " + kind_of(status) + ", not a file");
  const auto size = fs::file_size(file, ec);
  if (ec) throw InputError(file.string(), key, "cannot be read: " + ec.message());
  if (size > max_bytes) {
    throw InputError(file.string(), key,
                     "is " + std::to_string(size) + " bytes, over the limit of " +
                         mebibytes(max_bytes));
  }
  return static_cast<std::size_t>(size);
}

std::string read_input_file(const fs::path& file, const std::string& key, std::size_t max_bytes) {
  const std::size_t size = check_input_file(file, key, max_bytes);
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), key, "cannot be read");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size))
    throw InputError(file.string(), key, "cannot be read (it changed while being read)");
  return text;
}

// A scanner over TOML's lexical structure only: strings (four kinds) and comments are skipped,
// and nesting is counted as the unquoted dots of the key or header being read, plus open
// brackets and braces. An over-estimate at worst (a header's brackets count), never an under-
// estimate, which is what a limit needs.
int toml_nesting_depth(std::string_view t) {
  struct Open {
    char kind;  // 'h' a table header's bracket, '[' an array, '{' an inline table
    int dots;   // key dots in effect where it opened
  };
  std::vector<Open> stack;
  int dots = 0;     // key dots of the enclosing keys
  int current = 0;  // dots of the key being read
  bool in_key = true;
  int deepest = 0;
  auto note = [&] {
    deepest = std::max(deepest, static_cast<int>(stack.size()) + dots + current);
  };
  const std::size_t n = t.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char c = t[i];
    if (c == '#') {
      while (i + 1 < n && t[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      const bool triple = i + 2 < n && t[i + 1] == c && t[i + 2] == c;
      const bool basic = c == '"';
      i += triple ? 3 : 1;
      for (; i < n; ++i) {
        if (basic && t[i] == '\\') {
          ++i;
          continue;
        }
        if (t[i] == c && (!triple || (i + 2 < n && t[i + 1] == c && t[i + 2] == c))) {
          if (triple) i += 2;
          break;
        }
        if (!triple && t[i] == '\n') break;  // unterminated: the parser will say so
      }
      continue;
    }
    switch (c) {
      case '\n':
        if (stack.empty()) {
          in_key = true;
          dots = current = 0;
        }
        break;
      case '.':
        if (in_key) {
          ++current;
          note();
        }
        break;
      case '=':
        if (in_key) {
          in_key = false;
          dots += current;
          current = 0;
        }
        break;
      case '[':
        stack.push_back({stack.empty() && in_key ? 'h' : '[', dots});
        if (stack.back().kind == 'h' && stack.size() > 1 && stack[stack.size() - 2].kind != 'h')
          stack.back().kind = '[';
        note();
        break;
      case '{':
        stack.push_back({'{', dots});
        in_key = true;
        current = 0;
        note();
        break;
      case ',':
        if (!stack.empty() && stack.back().kind == '{') {
          dots = stack.back().dots;
          current = 0;
          in_key = true;
        }
        break;
      case ']':
      case '}':
        if (!stack.empty()) {
          dots = stack.back().dots;
          const bool header = stack.back().kind == 'h';
          stack.pop_back();
          in_key = header;  // a header's path goes on to its closing bracket
          if (!header) current = 0;
        }
        break;
      default:
        break;
    }
  }
  return deepest;
}

void check_toml_nesting(std::string_view toml_text, const std::string& file) {
  const int depth = toml_nesting_depth(toml_text);
  if (depth > kMaxTomlDepth) {
    throw InputError(file, "toml",
                     "nested " + std::to_string(depth) + " levels deep, over the limit of " +
                         std::to_string(kMaxTomlDepth));
  }
}

}  // namespace tabv::scenarios
