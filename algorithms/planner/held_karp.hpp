#pragma once
// Exact Held-Karp dynamic programme for the guidance path (Sec. V-C), built once over a set of
// groups and then queried for any start and any subset of them.

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/planner/guidance_costs.hpp"

namespace tabv::algorithms {

/// f[S][j] = the cheapest path that starts at group j, visits every group of S (j in S) and
/// ends at home. Built backwards from home, so it does not depend on the start: a query for a
/// start s and a subset R is min_j cost(s, j) + f[R][j], linear in |R|.
class HeldKarpTable {
 public:
  static constexpr int kMaxGroups = 16;

  /// Over the listed `groups` (ids of `costs`, at most kMaxGroups). O(2^k k^2) time, 2^k k
  /// memory. Throws std::invalid_argument for too many groups or an id out of range.
  HeldKarpTable(const GuidanceCosts& costs, std::span<const int> groups);

  /// The optimal path from `start` over exactly the groups in `subset` (ids of the table's
  /// groups) to home. Throws std::invalid_argument for an id not in the table.
  [[nodiscard]] GuidancePath best_path(const GuidanceStart& start,
                                       std::span<const int> subset) const;

  [[nodiscard]] int size() const { return k_; }

 private:
  [[nodiscard]] std::size_t cell(std::uint32_t mask, int j) const {
    return static_cast<std::size_t>(mask) * k_ + j;
  }

  int k_ = 0;
  std::vector<int> groups_;        ///< local index -> group id
  std::vector<int> local_of_;      ///< group id -> local index or -1
  std::vector<double> f_;          ///< 2^k * k
  std::vector<std::int8_t> next_;  ///< argmin successor (local index), -1 = home
};

}  // namespace tabv::algorithms
