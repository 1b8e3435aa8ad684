#pragma once
// The ground truth of a scene: its explorable free-space voxels (issue 2, "Scenes"), the
// coverage denominator of every episode (CONTRACTS.md, summary.csv `coverage`). Derived from
// the mesh only, so imported meshes get the same truth as generated buildings. Never read by
// algorithms/ (ARCHITECTURE.md).

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "scenarios/scene.hpp"

namespace tabv::scenarios {

struct GroundTruthOptions {
  double resolution_m = 0.1;  ///< voxel edge (issue 2 default: the map's 0.1 m)
};

/// Explorable voxels: free (no triangle meets the voxel's interior) and 6-connected to the
/// voxel just above home. The grid covers the mesh's bounding box plus one voxel on each side.
struct GroundTruth {
  double resolution_m = 0.1;
  Eigen::Vector3d origin{0, 0, 0};       ///< min corner of voxel (0,0,0), metres
  Eigen::Vector3i dims{0, 0, 0};         ///< voxels along x, y, z
  std::vector<std::uint8_t> explorable;  ///< 1 = explorable; x fastest, then y, then z
  std::size_t explorable_count = 0;

  [[nodiscard]] double explorable_volume_m3() const;
  /// False outside the grid.
  [[nodiscard]] bool is_explorable(const Eigen::Vector3d& p) const;
  /// Index into `explorable` of the voxel holding p, or -1 outside the grid.
  [[nodiscard]] std::ptrdiff_t index_of(const Eigen::Vector3d& p) const;
};

/// Height above home of the voxel the flood fill starts from: home sits on the floor surface.
inline constexpr double kHomeSeedLift_m = 0.15;

/// Voxelizes the mesh (per triangle over its bounding-box voxels, exact strict separating-axis
/// test; a triangle lying on a voxel face marks only the voxel behind it, on its solid side)
/// and flood-fills from home.
/// Throws InputError(scene.spec_path, "home", ...) when home is outside the mesh bounds or inside
/// geometry, and InputError(scene.spec_path, "mesh", "not closed: free space from home reaches
/// the bounding box") when the fill escapes.
[[nodiscard]] GroundTruth compute_ground_truth(const Scene& scene,
                                               const GroundTruthOptions& options = {});

}  // namespace tabv::scenarios
