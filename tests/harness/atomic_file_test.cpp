#include "harness/atomic_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/temp_dir.hpp"

namespace tabv::harness {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(AtomicFileTest, WritesContentAndLeavesNoTempFile) {
  test::TempDir dir;
  const auto target = dir.path() / "a.csv";
  write_file_atomically(target, "x,y\n1,2\n");
  EXPECT_EQ(slurp(target), "x,y\n1,2\n");
  EXPECT_FALSE(std::filesystem::exists(temp_path_for(target)));
}

TEST(AtomicFileTest, ReplacesExistingFileWhole) {
  test::TempDir dir;
  const auto target = dir.path() / "a.csv";
  write_file_atomically(target, "old content that is longer");
  write_file_atomically(target, "new");
  EXPECT_EQ(slurp(target), "new");
}

TEST(AtomicFileTest, FailedWriterLeavesOldFileIntact) {
  test::TempDir dir;
  const auto target = dir.path() / "a.csv";
  write_file_atomically(target, "old");
  EXPECT_THROW(write_file_atomically(target, [](std::ostream&) { throw std::runtime_error("x"); }),
               std::runtime_error);
  EXPECT_EQ(slurp(target), "old");
}

TEST(AtomicFileTest, UnwritableFolderThrows) {
  EXPECT_THROW(write_file_atomically("/nonexistent-dir/x.csv", "x"), std::runtime_error);
}

}  // namespace
}  // namespace tabv::harness
