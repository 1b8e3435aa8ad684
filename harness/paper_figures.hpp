#pragma once
// The paper's reported figures that `tabvbench reproduce` puts next to ours (paper.md). One
// table in code; every number is copied from PARAMETERS.md ("Experiments to reproduce", and the
// paper's Tables 1 and 2 transcribed there). Keep this file and PARAMETERS.md in step.

#include <optional>
#include <string>
#include <vector>

namespace tabv::harness {

/// One planner in one budget case of Table 2 (UAV-only, UGV-only, UGV-cross, BM-MCTS) or Table 1
/// (FUEL). `*_used_up` is the paper's "*" (the resource ran out).
struct PaperTableEntry {
  std::string planner;                 ///< our planner name (fuel, uav-only, ...)
  double energy_budget = 0;            ///< E_all of the case (energy units)
  double time_budget = 0;              ///< T_all of the case (s)
  double coverage_pct = 0;             ///< coverage, percent
  std::optional<double> energy_used;   ///< energy units
  std::optional<double> time_taken_s;  ///< s
  bool energy_used_up = false;
  bool time_used_up = false;
  std::string note;  ///< e.g. Table 1's "energy shortage"
  /// Where the paper's two tables disagree on the time taken (BM-MCTS, case 1: Table 2 says
  /// 48 s, Table 1 152 s), the other table's figure.
  std::optional<double> time_in_table_1_s;
};

/// Tables 1-2 (PARAMETERS.md "Paper's Table 2" and "Paper's Table 1"), case 1 then case 2.
[[nodiscard]] const std::vector<PaperTableEntry>& paper_tables_1_2();
/// The scene of Tables 1-2: the two-story house of Supp. 8, our large_two_story.
inline constexpr const char* kPaperTablesScene = "large_two_story";

/// Supp. 6 (PARAMETERS.md row s6-extreme): with E = 25, T = 30 the vehicle returns home with
/// E_r = 5 and T_r = 10.
struct PaperExtremeBudget {
  double energy_budget = 25, time_budget = 30;
  double energy_remaining = 5, time_remaining_s = 10;
};
[[nodiscard]] PaperExtremeBudget paper_s6_extreme();

/// Supp. 7 (PARAMETERS.md row s7-large-house): E = T = 900, exploration completed in 243 s.
constexpr double kPaperS7CompletionS = 243;

/// What the paper reports for an experiment id, in words (PARAMETERS.md's "what is reported"
/// column); empty for an unknown id.
[[nodiscard]] std::string paper_claim(const std::string& id);

}  // namespace tabv::harness
