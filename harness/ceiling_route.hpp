#pragma once
// The preset routes of a scene's ceiling (issue 12, "the ceiling, honestly"): what a budget
// that binds on travel allows at best. Built from the ground truth (the harness's privilege;
// never seen by algorithms/), for any building: waypoints on a lattice through the explorable
// space (every 2.5 m in x and y; in the air every 2 m in height, counted from 1 m above home,
// below home too; on the ground home's floor), a tour through them from home (nearest neighbour
// on the free space's shortest paths, then 2-opt), each leg the shortest path there,
// string-pulled. A budget cuts the tour at the last waypoint from which the shortest way home
// still fits.

#include <Eigen/Core>
#include <vector>

#include "scenarios/scene.hpp"
#include "scenarios/truth.hpp"
#include "vehicle/model.hpp"

namespace tabv::harness {

struct CeilingRouteOptions {
  double waypoint_spacing_m = 2.5;  ///< lattice in x and y (chosen: about half the LiDAR range)
  double level_spacing_m = 2.0;     ///< aerial lattice in height (about one storey)
  /// From every solid voxel, m: the body's half-diagonal (0.21 m) + margin, so that a 0.9 m door
  /// is passed (its middle cells are 0.3 m from the jambs on the 0.2 m planning grid).
  double aerial_clearance_m = 0.3;
  double ground_clearance_m = 0.3;  ///< in x and y on the floor (the terrestrial inflation)
};

/// A tour through the scene's explorable space, home to home, as body-centre points.
struct CeilingRoute {
  vehicle::Modality modality = vehicle::Modality::kAerial;
  std::vector<Eigen::Vector3d> points;  ///< the body centre: home first and last
  [[nodiscard]] double length_m() const;
};

/// The full tour in `modality` (aerial: through every storey; terrestrial: home's floor only,
/// as a wheeled robot cannot climb stairs). Empty points if no waypoint is reachable.
[[nodiscard]] CeilingRoute full_ceiling_route(const scenarios::Scene& scene,
                                              const scenarios::GroundTruth& truth,
                                              vehicle::Modality modality,
                                              const vehicle::VehicleParams& params,
                                              const CeilingRouteOptions& options = {});

/// The tour cut for a budget: the longest prefix ending at a waypoint from which the shortest
/// way home still fits in `max_length_m`, then that way home. (The same search as
/// full_ceiling_route; the budget turns into a length: v x min(T, E / P) less transitions.)
[[nodiscard]] CeilingRoute budget_ceiling_route(const scenarios::Scene& scene,
                                                const scenarios::GroundTruth& truth,
                                                vehicle::Modality modality,
                                                const vehicle::VehicleParams& params,
                                                double max_length_m,
                                                const CeilingRouteOptions& options = {});

}  // namespace tabv::harness
