#pragma once
// The greedy of Alg. 1 (Supp. 1, lines 5-12, 14-21, 22-28): repeatedly take the candidate
// viewpoint with the largest newly gained information Delta IG (the weight of the cluster
// cells it sees that no selected viewpoint saw yet), until the cluster's coverage reaches
// coverage_target, or the largest Delta IG falls below min_gain_fraction x C.size.
// Coverage of cells by viewpoints is a coverage function, monotone and submodular, so the
// greedy's k viewpoints cover at least (1 - 1/e) of the best k (Nemhauser et al. 1978).

#include <cstdint>
#include <span>
#include <vector>

#include "algorithms/viewpoint/visibility.hpp"

namespace tabv::algorithms {

/// Which cluster cells (targets) the viewpoints selected so far cover.
struct CoverageState {
  std::vector<std::uint8_t> covered;  ///< per target: 1 once a selected viewpoint sees it
  std::int32_t covered_weight = 0;    ///< summed weight of the covered targets
  std::int32_t total_weight = 0;      ///< C.size

  /// Nothing covered yet, for `targets`.
  [[nodiscard]] static CoverageState empty_for(const CoverageTargets& targets);
  /// covered_weight / total_weight (0 for an empty cluster).
  [[nodiscard]] double fraction() const {
    return total_weight > 0 ? static_cast<double>(covered_weight) / total_weight : 0.0;
  }
};

/// The two stop rules of Alg. 1.
struct GreedyStop {
  double coverage_target = 0.95;    ///< while coverage < this (Alg. 1 line 6)
  double min_gain_fraction = 0.15;  ///< break if max Delta IG < this x C.size (line 8)
};

/// One selection of the greedy.
struct GreedyPick {
  std::size_t candidate = 0;  ///< index into the candidate span
  std::int32_t gain = 0;      ///< Delta IG when it was selected
};

/// The weight of `candidate`'s visible targets not yet covered in `state`.
[[nodiscard]] std::int32_t marginal_gain(const ViewpointCoverage& candidate,
                                         std::span<const std::int32_t> weights,
                                         const CoverageState& state);

/// One while-loop of Alg. 1 over `candidates`, continuing from `state` (updated in place:
/// HS's aerial top-up continues from its terrestrial coverage). Candidates flagged in
/// `excluded` (if given; one flag per candidate) are never taken; taken ones are flagged
/// there, as Alg. 1 removes them from their pool. Ties go to the lower index. A best gain of 0
/// also stops (a guard for min_gain_fraction = 0). Returns the picks in selection order.
std::vector<GreedyPick> greedy_cover(std::span<const ViewpointCoverage> candidates,
                                     std::span<const std::int32_t> weights, const GreedyStop& stop,
                                     CoverageState& state,
                                     std::vector<std::uint8_t>* excluded = nullptr);

}  // namespace tabv::algorithms
