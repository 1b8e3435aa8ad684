#pragma once
// The greedy of Alg. 1 with lazy evaluation: the same selections as evaluating every raw
// viewpoint first and running greedy_cover (coverage_greedy.hpp), at a fraction of the ray
// casts. Each candidate carries an upper bound on its marginal gain, tightened only when it
// reaches the top of a max-queue: first the weight of its in-range, in-FoV targets; then the
// best yaw's weight over those not yet covered (still no rays); then its exact gain, its rays
// cast once; an exact gain is refreshed when it reaches the top again after the coverage grew
// (gains only shrink as coverage grows: the lazy greedy for submodular functions, Minoux 1978).
// Ties resolve to the lower candidate index, as in greedy_cover, so the picks are identical.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "algorithms/viewpoint/coverage_greedy.hpp"
#include "algorithms/viewpoint/visibility.hpp"

namespace tabv::algorithms {

/// One pool of raw viewpoints (P_ground or P_air of Alg. 1), scored on demand.
class LazyPool {
 public:
  /// `positions` in sampling order; `reference_yaws` (same size) the candidate yaw search's
  /// starting directions. Candidates whose IG turns out below `min_visible` (or 0) are
  /// dropped as in ViewpointGenerator::raw_viewpoints. `visibility` and `targets` must
  /// outlive the pool.
  LazyPool(const VisibilityEvaluator& visibility, const CoverageTargets& targets,
           vehicle::Modality modality, std::vector<Eigen::Vector3d> positions,
           std::vector<double> reference_yaws, int min_visible);

  [[nodiscard]] std::size_t size() const { return positions_.size(); }
  [[nodiscard]] const CoverageTargets& targets() const { return targets_; }

  /// An upper bound on candidate i's marginal gain under `state`, without rays: the best
  /// yaw's weight over its in-range, in-FoV targets not yet covered.
  [[nodiscard]] std::int32_t gain_bound(std::size_t i, const CoverageState& state);

  /// The coarsest bound, for any coverage: the weight of all in-range, in-FoV targets, yaw
  /// ignored (computed at construction).
  [[nodiscard]] std::int32_t coarse_bound(std::size_t i) const { return coarse_bound_[i]; }

  /// Whether candidate i's rays have been cast.
  [[nodiscard]] bool is_evaluated(std::size_t i) const { return done_[i] != 0; }

  /// Candidate i scored exactly (its rays cast on the first call); nullptr if it sees fewer
  /// than min_visible cells.
  [[nodiscard]] const ViewpointCoverage* evaluated(std::size_t i);

  /// Candidates whose rays were cast so far (statistics).
  [[nodiscard]] std::size_t evaluations() const { return evaluations_; }

 private:
  const VisibilityEvaluator& visibility_;
  const CoverageTargets& targets_;
  vehicle::Modality modality_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<double> reference_yaws_;
  int min_visible_;
  std::vector<std::vector<YawWindow>> fov_windows_;       ///< per candidate, no rays
  std::vector<std::optional<ViewpointCoverage>> scored_;  ///< per candidate, once evaluated
  std::vector<std::uint8_t> done_;                        ///< per candidate: evaluated
  std::vector<std::int32_t> coarse_bound_;                ///< per candidate, see coarse_bound
  std::vector<YawWindow> scratch_;
  std::size_t evaluations_ = 0;
};

/// greedy_cover over `pool` with lazy evaluation: the same picks (candidate indices into
/// the pool's sampling order) and final `state`. `excluded` as in greedy_cover.
std::vector<GreedyPick> lazy_greedy_cover(LazyPool& pool, const GreedyStop& stop,
                                          CoverageState& state,
                                          std::vector<std::uint8_t>* excluded = nullptr);

}  // namespace tabv::algorithms
