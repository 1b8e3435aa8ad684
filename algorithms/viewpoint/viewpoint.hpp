#pragma once
// Bimodal viewpoints and viewpoint groups (Sec. IV-A, Supp. 1): plain data. The generator
// (Alg. 1 of Supp. 1) fills them; the decision layer (algorithms/planner/) reads them.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "vehicle/model.hpp"

namespace tabv::algorithms {

/// A position and a yaw: P = (p, phi) of Sec. IV-A, or a robot pose.
struct ViewPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world frame, m (sensor position)
  double yaw_rad = 0.0;                                ///< about +z, rad
};

/// One viewpoint P_i = (p, phi) with the modality it is sensed in.
struct Viewpoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world frame, m (sensor position)
  double yaw_rad = 0.0;                                ///< the yaw maximising IG, rad
  vehicle::Modality modality = vehicle::Modality::kAerial;
  /// IG: number of the cluster's frontier voxels visible from here (Sec. IV-A, V-C).
  int ig = 0;
  /// Greedy marginal gain: the cells Alg. 1 added to its strategy's coverage with this
  /// viewpoint (../shared/notes/paper-gaps.md "Viewpoints").
  int gain = 0;

  [[nodiscard]] ViewPose pose() const { return {position, yaw_rad}; }
};

/// The two coverage strategies of Sec. IV-A.
enum class Strategy : std::uint8_t {
  kAerial,  ///< AS: aerial viewpoints only
  kHybrid,  ///< HS: terrestrial viewpoints first, topped up with aerial ones
};

[[nodiscard]] const char* to_string(Strategy s);  // "AS" / "HS"

/// G = {P_AS, P_HS}: all viewpoints generated for one frontier cluster (Sec. IV-A).
struct ViewpointGroup {
  int cluster_id = -1;
  int cluster_track = -1;  ///< FrontierCluster::track of the cluster (the frontier it continues)
  std::vector<Viewpoint> as;  ///< P_AS, in the greedy's selection order
  std::vector<Viewpoint> hs;  ///< P_HS, in the greedy's selection order
  /// Mean pose of all viewpoints of the group: the group's stand-in for group-to-group
  /// costs (Sec. IV-B). Filled by update_means().
  ViewPose mean;
  ViewPose mean_as;  ///< mean pose of P_AS (filled by update_means())
  ViewPose mean_hs;  ///< mean pose of P_HS (filled by update_means())

  [[nodiscard]] const std::vector<Viewpoint>& strategy(Strategy s) const {
    return s == Strategy::kAerial ? as : hs;
  }
  [[nodiscard]] bool empty() const { return as.empty() && hs.empty(); }
};

/// Mean position and circular-mean yaw of `viewpoints` (Sec. IV-B "average viewpoint").
/// An empty span gives the zero pose.
[[nodiscard]] ViewPose mean_pose(std::span<const Viewpoint> viewpoints);

/// Sets group.mean, group.mean_as and group.mean_hs from the viewpoints.
void update_means(ViewpointGroup& group);

}  // namespace tabv::algorithms
