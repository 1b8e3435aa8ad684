#pragma once
// Results are written atomically: a temp file beside the target, then rename(2), so a killed
// process never leaves a half-written file under the final name (README, "Standards").

#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace tabv::harness {

/// Writes `content` to `path` via `path.tmp.<pid>` + rename. Throws std::runtime_error on I/O
/// failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Same, for writers that stream (`write` fills the stream).
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

/// The temp name used for `path` by this process (for writers that need a file name, e.g. libpng).
[[nodiscard]] std::filesystem::path temp_path_for(const std::filesystem::path& path);

/// Renames `temp` onto `path` (atomic on one file system). Throws on failure.
void commit_temp_file(const std::filesystem::path& temp, const std::filesystem::path& path);

}  // namespace tabv::harness
