#pragma once
// paper.md's check tables (issue 13): ClaimTable, the claims of one experiment as tests over
// its runs (harness/claims.hpp), Holm-corrected together; and Checks, claims counted over runs
// ("every ok run ends home", claim_all) or, exactly, over benchmark points.

#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "harness/claims.hpp"

namespace tabv::harness {

/// Counted claims: over runs, claim_all (holds when every one of at least 5 runs does, does not
/// hold when one does not, inconclusive with fewer); over benchmark points (over_runs false)
/// the count is exact: all, or not.
class Checks {
 public:
  explicit Checks(bool over_runs = true);
  void add(const std::string& claim, const std::string& how, int holds, int total);
  /// The "## Checks" section so far.
  [[nodiscard]] std::string markdown() const { return md_.str(); }

 private:
  std::ostringstream md_;
  bool over_runs_ = true;
};

/// Claims as tests: single verdicts, and trends made of one test per pair of neighbouring
/// cells (all_of). markdown() Holm-corrects every test of the table together.
class ClaimTable {
 public:
  void add(const std::string& claim, Verdict v);
  /// A trend over neighbouring cells: `how` says which pairs, each part one pair's test under
  /// its label ("E300: T200 -> 400").
  void add_group(const std::string& claim, const std::string& how,
                 std::vector<std::pair<std::string, Verdict>> parts);
  [[nodiscard]] std::string markdown();

 private:
  struct Entry {
    std::string claim, how;
    std::vector<Verdict> parts;
    bool group = false;               ///< a trend: all_of(parts)
    std::vector<std::string> labels;  ///< of the parts
  };
  std::vector<Entry> entries_;
};

}  // namespace tabv::harness
