#include "harness/paper_figures.hpp"

#include <map>

namespace tabv::harness {

// Copied from ../shared/PARAMETERS.md (beside the checkout), "Paper's Table 2" (coverage %, energy
// used, time taken s; * = resource used up) and "Paper's Table 1" (FUEL 58.4 % at E300,T400 with an
// energy shortage, 95.4 % at E800,T100), with FUEL's energy and time from the paper's Table 1 itself
// (Supp. 8.1: 300* and 48 s; 700 and 100*). Table 1 also lists BM-MCTS ("Ours"): the same coverage
// and energy as Table 2, and the same time in case 2, but 152 s in case 1 where Table 2 says 48 s.
const std::vector<PaperTableEntry>& paper_tables_1_2() {
  static const std::vector<PaperTableEntry> kEntries = {
      // case 1: E = 300, T = 400
      {"fuel", 300, 400, 58.4, 300, 48, true, false, "Table 1: energy shortage"},
      {"uav-only", 300, 400, 65.1, 300, 43, true, false, ""},
      {"ugv-only", 300, 400, 61.5, 90, 90, false, false, ""},
      {"ugv-cross", 300, 400, 92.1, 236, 67, true, false, ""},
      {"bm-mcts", 300, 400, 93.2, 282, 48, true, false, "", 152},
      // case 2: E = 800, T = 100
      {"fuel", 800, 100, 95.4, 700, 100, false, true, "Table 1"},
      {"uav-only", 800, 100, 94.6, 460, 94, false, true, ""},
      {"ugv-only", 800, 100, 61.5, 96, 96, false, true, ""},
      {"ugv-cross", 800, 100, 66.4, 136, 100, false, true, ""},
      {"bm-mcts", 800, 100, 94.6, 460, 94, false, true, ""},
  };
  return kEntries;
}

// PARAMETERS.md, row s6-extreme: "returns home with E_r = 5, T_r = 10 (paper)".
PaperExtremeBudget paper_s6_extreme() { return {}; }

// PARAMETERS.md, "Experiments to reproduce", column "what is reported".
std::string paper_claim(const std::string& id) {
  static const std::map<std::string, std::string> kClaims = {
      {"fig7-house",
       "Two-story house, E = 1000, T = 600: four phases (fly the hall, roll the platform, fly up, "
       "roll the 2nd floor, fly the rest, return home); coverage and E/T remaining over time; the "
       "root child's aerial-minus-terrestrial reward difference."},
      {"fig8-budgets",
       "Partitioned office, a grid of E and T, 5 runs per cell: (a) modality ratio = ground time / "
       "air time per cell; (b) remaining E and T per cell. Trends: the ratio rises as T grows and "
       "as E shrinks; same E: larger T -> more E left; same T: larger E -> more T left."},
      {"fig8-iterations",
       "One-way scene, E = 400, T = 200, 10 runs per setting: more iterations -> E_r and T_r more "
       "balanced, more compute."},
      {"s6-extreme", "Far too little budget, E = 25, T = 30: returns home with E_r = 5, T_r = 10."},
      {"s7-large-house",
       "Large two-story house (LiDAR), E = T = 900: the phases of Supp. 7; completed in 243 s."},
      {"table1-2",
       "Large two-story house, case 1 E = 300, T = 400 and case 2 E = 800, T = 100: coverage %, "
       "energy used, time taken for FUEL-like, UAV-only, UGV-only, UGV-cross and BM-MCTS."},
      {"s8.3-decision",
       "Single-path scene with an elevated region, half-explored first, E = 700, T = 300: NBV runs "
       "out of energy; TSP (2^n modality assignments) and BM-MCTS finish."},
      {"s8.3-compute",
       "Compute time against the number of clusters: TSP-2^n explodes, NBV and BM-MCTS stay flat "
       "(also FUEL-like vs BM-MCTS, Supp. Fig. 11)."},
  };
  const auto it = kClaims.find(id);
  return it == kClaims.end() ? std::string() : it->second;
}

}  // namespace tabv::harness
