#pragma once
// A resolved scene spec as solid axis-aligned boxes: the whole building before CGAL turns it
// into a mesh. Overlapping boxes are fine for rays and for the flood fill of the ground truth.

#include <Eigen/Geometry>
#include <vector>

#include "scenarios/spec.hpp"

namespace tabv::scenarios {

using Box = Eigen::AlignedBox3d;

/// Envelope (ground slab, exterior walls, roof), floor slabs minus their voids, solid storey
/// outside a floor's extent, walls with door openings, staircases (one solid block per step),
/// platforms, elevated regions, obstacles and the seed's furniture. No box is thinner than
/// 1e-6 m. Box order is fixed by the spec, so the mesh is deterministic.
[[nodiscard]] std::vector<Box> building_boxes(const SceneSpec& spec);

/// The seed's furniture as obstacles (FurnitureSpec: clearance from walls, doors, stairs, home
/// and each other). A piece that finds no free spot in 200 draws is left out.
[[nodiscard]] std::vector<ObstacleSpec> place_furniture(const SceneSpec& spec);

/// `outer` minus `holes` as disjoint rectangles (row bands merged along x).
[[nodiscard]] std::vector<Rect> subtract_rects(const Rect& outer, const std::vector<Rect>& holes);

/// Whether p lies inside a box by more than `margin`.
[[nodiscard]] bool inside_any(const std::vector<Box>& boxes, const Eigen::Vector3d& p,
                              double margin = 1e-9);

}  // namespace tabv::scenarios
