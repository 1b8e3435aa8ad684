#pragma once
// Small text helpers shared by the Markdown writers of `reproduce` (paper.md, its check tables,
// s8.3-compute): a whole file read as text, and numbers as paper.md prints them.

#include <filesystem>
#include <string>

namespace tabv::harness {

/// The file's bytes; throws std::runtime_error naming it when it cannot be read.
[[nodiscard]] std::string read_text(const std::filesystem::path& p);

/// `v` with `decimals` digits after the point; "–" for NaN, "∞ (no flight)" for infinity (a
/// modality ratio of a cell that never flew).
[[nodiscard]] std::string fixed(double v, int decimals = 1);

}  // namespace tabv::harness
