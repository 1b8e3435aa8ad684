#pragma once
// Raw candidate viewpoints of one frontier cluster: lines 1-2 of Alg. 1 (Supp. 1, Fig. 1).
// Aerial: cylindrical sampling around the cluster mean, radius in [d_min, d_max], azimuth
// within phi of the cluster normal, several heights. Terrestrial: traversable ground cells
// near the cluster with a fixed vertical offset and a minimum spacing. Both reject positions
// in inflated obstacles (the modality's inflation view) or in unknown space.

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "algorithms/frontier/frontier_cluster.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/viewpoint/viewpoint_options.hpp"
#include "algorithms/viewpoint/viewpoint_world.hpp"

namespace tabv::algorithms {

/// Whether a flying sensor may sit at `p`: its cell is known free in `grid` and `p` is not in
/// an inflated obstacle of the aerial view.
[[nodiscard]] bool aerial_position_valid(const OccupancyGrid& grid, const ViewpointWorld& world,
                                         const Eigen::Vector3d& p);

/// Whether a rolling sensor may sit at `p`: known free and not blocked in the terrestrial view.
[[nodiscard]] bool terrestrial_position_valid(const OccupancyGrid& grid,
                                              const ViewpointWorld& world,
                                              const Eigen::Vector3d& p);

/// The azimuths (rad) of the aerial cylinder: the normal's azimuth + k * step for
/// |k * step| <= phi, or the full circle when the normal's horizontal part is shorter than
/// options.min_normal_xy. Order: k = -K .. K (full circle: 0, step, 2 step, ...).
[[nodiscard]] std::vector<double> aerial_azimuths(const Eigen::Vector3d& normal,
                                                  const ViewpointOptions& options);

/// Raw aerial viewpoint positions (sensor positions, m): rings x azimuths x heights around
/// cluster.mean, heights clamped into the grid's box (duplicates after clamping dropped),
/// invalid positions (aerial_position_valid) rejected. Order: ring, azimuth, height.
[[nodiscard]] std::vector<Eigen::Vector3d> sample_aerial_positions(const OccupancyGrid& grid,
                                                                   const ViewpointWorld& world,
                                                                   const FrontierCluster& cluster,
                                                                   const ViewpointOptions& options);

/// Raw terrestrial viewpoint positions (sensor positions, m): for each ground cell, its centre
/// in xy at ground_surface_z + terrestrial_sensor_height_m, kept if within
/// terrestrial_radius_m of cluster.mean, at most `max_view_dz_m` above or below the cluster's
/// box (a rolling sensor cannot see farther up or down: range x tan(vertical FoV / 2), so
/// positions outside the band would see nothing and must not crowd out useful ones in the
/// thinning) and terrestrial_position_valid; then thinned, nearest to the mean first (ties by
/// cell index), so that no two are closer than terrestrial_min_spacing_m. Order: distance to
/// the mean, ascending.
[[nodiscard]] std::vector<Eigen::Vector3d> sample_terrestrial_positions(
    const OccupancyGrid& grid, const ViewpointWorld& world, const FrontierCluster& cluster,
    const ViewpointOptions& options,
    double max_view_dz_m = std::numeric_limits<double>::infinity());

}  // namespace tabv::algorithms
