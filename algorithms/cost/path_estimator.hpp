#pragma once
// The path-estimate service the decision layer asks for path lengths (Sec. V-C, Supp. 3).
// Implemented by the topo-graph / A* service (issue 3); EuclideanPathEstimator
// (euclidean_path_estimator.hpp) is a geometric stand-in for tests and benchmarks.

#include <Eigen/Core>

#include "algorithms/cost/cost_model.hpp"

namespace tabv::algorithms {

/// The "large cost" of Supp. 3.2 iii): the length reported when no path is known, m.
/// Finite on purpose, so sums and penalties stay finite; any move over it is infeasible.
inline constexpr double kInfeasibleLength = 1.0e6;

[[nodiscard]] inline bool is_feasible_length(double length_m) {
  return length_m < 0.5 * kInfeasibleLength;
}

/// A conservative way home (Supp. 4 ii): the lengths along the topo-graph path home, split by
/// the modality the robot recorded on each stretch, and the same route with each flown run
/// whose two ends stand on one connected ground segment rolled instead (the cheapest feasible
/// modality per leg: a flight over rollable floor is rolled home; issue 12).
struct ReturnLegs {
  double terrestrial_m = 0.0;  ///< length rolled
  double aerial_m = 0.0;       ///< length flown
  bool feasible = true;        ///< false: no way home is known
  int flights = 0;             ///< maximal flown runs (each a take-off and a landing)
  /// The route with the rollable flown runs rolled (each at its terrestrial path estimate).
  double rolled_terrestrial_m = 0.0;
  double rolled_aerial_m = 0.0;
  int rolled_flights = 0;
};

/// Time and energy of a return: each stretch at its modality's speed and power (eq. 3-4);
/// an infeasible return costs kInfeasibleLength flown. `rolled`: the variant with the
/// rollable flown runs rolled.
[[nodiscard]] inline Cost return_cost(const ReturnLegs& legs, const CostModel& model, bool rolled = false) {
  if (!legs.feasible) return model.move(kInfeasibleLength, 0.0, CostModality::kAerial);
  return model.move(rolled ? legs.rolled_terrestrial_m : legs.terrestrial_m, 0.0, CostModality::kTerrestrial) +
         model.move(rolled ? legs.rolled_aerial_m : legs.aerial_m, 0.0, CostModality::kAerial);
}

/// Path lengths between points. Implementations are deterministic (expansion budgets, never
/// wall-clock limits) and const-callable; caches are an implementation's business.
class PathEstimator {
 public:
  virtual ~PathEstimator() = default;

  /// Length (m) of a path from `a` to `b` for modality `m`: kTerrestrial along ground
  /// segments, kAerial through free space, kAverage the modality-agnostic estimate used for
  /// the guidance path (Sec. V-C). kInfeasibleLength when no path is known.
  [[nodiscard]] virtual double length(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      CostModality m) const = 0;

  /// Length between two viewpoint groups represented by the points `a` (of cluster
  /// `cluster_a`) and `b` (of `cluster_b`). Services cache these per cluster pair and update
  /// them when clusters change (Supp. 5); the default asks length().
  [[nodiscard]] virtual double group_length(int cluster_a, const Eigen::Vector3d& a, int cluster_b,
                                            const Eigen::Vector3d& b, CostModality m) const {
    (void)cluster_a;
    (void)cluster_b;
    return length(a, b, m);
  }

  /// FUEL's pairwise search (lattice_astar.hpp): the length FUEL's cost matrix would hold for
  /// a flight from `a` to `b`, a search on the map itself; its failures report a large fixed
  /// length. The default, for estimators without a map, asks length(a, b, kAerial).
  [[nodiscard]] virtual double lattice_length(const Eigen::Vector3d& a,
                                              const Eigen::Vector3d& b) const {
    return length(a, b, CostModality::kAerial);
  }

  /// The conservative way home from `from`: the topo-graph path to the home station, each
  /// stretch in the modality recorded there (Supp. 4 ii).
  [[nodiscard]] virtual ReturnLegs return_home(const Eigen::Vector3d& from) const = 0;
};

}  // namespace tabv::algorithms
