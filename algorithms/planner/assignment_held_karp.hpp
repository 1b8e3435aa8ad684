#pragma once
// Exact tours for every modality assignment at once: the tsp baseline (Supp. 8.2) solves one
// grouped TSP per assignment of a strategy (AS or HS) to each of its k clusters, 2^k of them,
// and a leg's cost depends on the strategies at both of its ends.

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/planner/guidance_costs.hpp"

namespace tabv::algorithms {

/// Held-Karp over (S, the strategies of S, the first group j of S): f = the cheapest path that
/// starts at j, visits every group of S and ends at home. Such a path depends only on the
/// strategies inside S, so one entry serves the 2^(k - |S|) assignments that agree on S: 3^k k
/// entries and O(3^k k^2) time, against 2^k separate HeldKarpTables of 2^k k entries each
/// (k = 10: 0.59 M entries instead of 10.5 M). Values, ties and tours are those of a
/// HeldKarpTable built for each assignment (the same recurrence, summed in the same order).
class AssignmentHeldKarp {
 public:
  static constexpr int kMaxGroups = 12;  ///< 3^12 x 12 entries: 51 MB of costs

  /// k groups, each under strategy 0 or 1. `between[((i * 2 + s) * k + j) * 2 + t]` is the
  /// cost of the leg from group i under s to group j under t (i != j; the rest is unread);
  /// `home[j * 2 + t]` from group j under t to home. Throws std::invalid_argument for k
  /// outside [0, kMaxGroups] or sizes that do not match.
  AssignmentHeldKarp(int k, std::span<const double> between, std::span<const double> home);

  /// The optimal path from the start over all k groups, group i under bit i of `assignment`,
  /// to home. `cost_to` holds k entries (the start's cost to each group under the assignment).
  [[nodiscard]] GuidancePath best_path(std::uint32_t assignment, const GuidanceStart& start) const;

  [[nodiscard]] int size() const { return k_; }

 private:
  /// The base-3 index of (S, assignment within S): digit i is 0 (i not in S), 1 or 2 (i in S
  /// under strategy 0 or 1).
  [[nodiscard]] std::size_t state(std::uint32_t set, std::uint32_t assignment) const;

  int k_ = 0;
  std::vector<std::size_t> pow3_;  ///< 3^i
  std::vector<double> f_;          ///< 3^k * k
  std::vector<std::int8_t> next_;  ///< argmin successor (group), -1 = home
};

}  // namespace tabv::algorithms
