#pragma once
// paper.md's ceiling section (issue 12): report_dir/ceiling.csv, written by `reproduce`
// (harness/ceiling.hpp), per scene and budget, beside each planner's coverage from cells.csv as
// a share of it, and the paper's numbers (Tables 1-2) that are above it.

#include <filesystem>
#include <string>

namespace tabv::harness {

/// The section, or "" when report_dir holds no ceiling.csv (or it lacks its columns).
[[nodiscard]] std::string ceiling_markdown(const std::filesystem::path& report_dir);

}  // namespace tabv::harness
