#pragma once
// A sweep's run folder (runs/<run_id>/) as the readers see it: not finished, finished and
// readable, or damaged (its marker says finished but its summary.csv does not parse into the
// one row of this run). A resumed sweep re-runs a damaged run; report and regress refuse it as
// bad input naming the file, since their answer would silently lack that run.

#include <filesystem>
#include <optional>
#include <string>

#include "harness/summary_row.hpp"

namespace tabv::harness {

/// The completion marker, written last into a run folder (its content: the run's status).
inline constexpr const char* kRunMarker = "complete";

struct RunFolder {
  bool finished = false;           ///< the completion marker is there
  std::optional<SummaryRow> row;   ///< the run's row, when finished and readable
  std::string damage;              ///< why a finished run is unreadable (empty when it is not)
  std::string status;              ///< the marker's status ("ok", "failed", "timeout")
  [[nodiscard]] bool damaged() const { return finished && !row; }
};

/// Reads runs/<run_id>/: the marker, then summary.csv, which must hold exactly one row whose
/// run_id is `run_id`.
[[nodiscard]] RunFolder read_run_folder(const std::filesystem::path& run_dir,
                                        const std::string& run_id);

/// A run id that names a folder inside runs/: non-empty, at most 255 bytes, no '/', '\\' or
/// NUL, and neither "." nor "..".
[[nodiscard]] bool is_safe_run_id(const std::string& run_id);

}  // namespace tabv::harness
