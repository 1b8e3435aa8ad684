#pragma once
// A geometric stand-in for the topo-graph / A* path service: straight lines, with optional
// regions the terrestrial modality cannot enter. For tests, benchmarks and synthetic
// studies only; episodes use the map-based service (Supp. 3).

#include <Eigen/Geometry>
#include <vector>

#include "algorithms/cost/path_estimator.hpp"

namespace tabv::algorithms {

struct EuclideanPathOptions {
  Eigen::Vector3d home = Eigen::Vector3d::Zero();  ///< the home station p_H, m
  /// Regions (xy boxes; z is ignored) the terrestrial modality cannot enter, e.g. an elevated
  /// platform only aerial viewpoints reach (Supp. 8.3).
  std::vector<Eigen::AlignedBox2d> terrestrial_blocked;
  /// Return home: true: roll every stretch of the straight line home outside the blocked
  /// regions and fly the stretches inside them (a robot that rolled wherever it could);
  /// false: fly the whole way.
  bool return_terrestrial_where_possible = true;
};

/// length(): the Euclidean distance for every modality, except that a terrestrial segment
/// crossing a blocked region is infeasible (kInfeasibleLength).
class EuclideanPathEstimator final : public PathEstimator {
 public:
  explicit EuclideanPathEstimator(EuclideanPathOptions options = {});

  [[nodiscard]] double length(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              CostModality m) const override;
  [[nodiscard]] ReturnLegs return_home(const Eigen::Vector3d& from) const override;

  /// Length of the xy projection of segment a-b that lies inside blocked regions, as a
  /// fraction of the segment in [0, 1] (overlapping regions counted once per region).
  [[nodiscard]] double blocked_fraction(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

  [[nodiscard]] const EuclideanPathOptions& options() const { return options_; }

 private:
  EuclideanPathOptions options_;
};

}  // namespace tabv::algorithms
