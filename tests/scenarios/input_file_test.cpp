// Input files under the README's limits (issue 15): the TOML nesting measure against depths
// counted by hand, the built-in specs and experiments well inside the limit, and the file checks
// that refuse folders, devices and oversized files before reading them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scenarios/input_error.hpp"
#include "scenarios/input_file.hpp"
#include "scenarios/scene_loader.hpp"
#include "support/temp_dir.hpp"

namespace tabv::scenarios {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(InputFileTest, NestingDepthCountsKeyDotsAndOpenBrackets) {
  EXPECT_EQ(toml_nesting_depth("a = 1\n"), 0);
  EXPECT_EQ(toml_nesting_depth("a.b.c = 1\n"), 2);
  EXPECT_EQ(toml_nesting_depth("[x]\n"), 1);
  EXPECT_EQ(toml_nesting_depth("[x.y]\nk = 2\n"), 2);
  EXPECT_EQ(toml_nesting_depth("[[x.y]]\n"), 3);
  EXPECT_EQ(toml_nesting_depth("a = [[1, 2], [3]]\n"), 2);
  EXPECT_EQ(toml_nesting_depth("a.b = {c.d = [1]}\n"), 4);
  // Sibling keys of an inline table do not add up; the next line starts afresh.
  EXPECT_EQ(toml_nesting_depth("t = {a.b = 1, c.d = 2, e.f = 3}\nx.y = 1\n"), 2);
  // Dots in values, strings and comments are not keys.
  EXPECT_EQ(toml_nesting_depth("a = 1.5\nb = \"x.y.z[[[\"\nc = 'p.q{'\n# d.e.f.g = [[[\n"), 0);
  EXPECT_EQ(toml_nesting_depth("s = \"\"\"\nx.y.z = [[[\n\"\"\"\n"), 0);
  EXPECT_EQ(toml_nesting_depth("\"quoted.key\" = 1\n"), 0);
  std::string deep;
  for (int i = 0; i < 100; ++i) deep += "k.";
  EXPECT_EQ(toml_nesting_depth(deep + "z = 1\n"), 100);
}

TEST(InputFileTest, BuiltInSpecsAndExperimentsAreWellInsideTheLimit) {
  int files = 0;
  for (const auto& dir : {builtin_spec_dir(), std::filesystem::path(TABV_SOURCE_DIR) / "harness" /
                                                  "experiments"}) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
      if (e.path().extension() != ".toml") continue;
      ++files;
      EXPECT_LE(toml_nesting_depth(slurp(e.path())), kMaxTomlDepth / 4) << e.path();
    }
  }
  EXPECT_GT(files, 20);
}

TEST(InputFileTest, FoldersDevicesAndLargeFilesAreRefusedBeforeReading) {
  test::TempDir dir;
  auto problem = [](const std::filesystem::path& p, std::size_t max) {
    try {
      (void)read_input_file(p, "key", max);
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "key");
      return e.problem();
    }
    return std::string("accepted");
  };
  EXPECT_NE(problem(dir.path(), 100).find("directory"), std::string::npos);
  EXPECT_NE(problem("/dev/zero", 100).find("device"), std::string::npos);
  EXPECT_NE(problem(dir.path() / "none", 100).find("no such file"), std::string::npos);
  const auto big = dir.path() / "big.toml";
  std::ofstream(big) << std::string(101, 'x');
  EXPECT_NE(problem(big, 100).find("over the limit"), std::string::npos);
  EXPECT_EQ(read_input_file(big, "key", 101), std::string(101, 'x'));
}

}  // namespace
}  // namespace tabv::scenarios
