#pragma once
// The gallery of `reproduce all` (issue 13): for every experiment that ran, the paper's claim,
// our verdicts (paper.md's checks) and our pictures beside them: two of the report's plots and
// one rendered final.png per budget case (at most four). DIR/gallery.md links into DIR; `scripts/gallery.sh
// DIR` copies it with the pictures it links into results/gallery/ (the checked-in copy).

#include <filesystem>
#include <string>
#include <vector>

namespace tabv::harness {

/// The gallery of the experiments `ids` under `out` (each `out/<id>/` as reproduce writes it;
/// an id without its folder is left out). Paths are relative to `out`.
[[nodiscard]] std::string gallery_markdown(const std::filesystem::path& out,
                                           const std::vector<std::string>& ids);

}  // namespace tabv::harness
