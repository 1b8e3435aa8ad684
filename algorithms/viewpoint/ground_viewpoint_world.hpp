#pragma once
// The ViewpointWorld of a running exploration: ground cells from the ground segments
// (Supp. 2, algorithms/ground/) and clearance from the two inflated views (Supp. 2, Fig. 3,
// algorithms/inflation/).

#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/viewpoint/viewpoint_world.hpp"

namespace tabv::algorithms {

/// Keep ViewpointOptions::terrestrial_sensor_height_m equal to GroundOptions::sensor_height_m
/// (both 0.25 m by default): terrestrial_blocked() finds the standing cell within the ground
/// segments' sensor height (plus a cell) below the sensor.
class GroundViewpointWorld final : public ViewpointWorld {
 public:
  /// Both must outlive this object (and be kept up to date by their owner). Rolling
  /// viewpoints stand at least `edge_margin_m` from their segment's edge (ground ESDF): pass
  /// the motion planner's MotionPlannerOptions::edge_margin_m, so that every rolling viewpoint
  /// offered is one the vehicle may drive to (a viewpoint on the margin was goal_blocked: 3-4
  /// of bm-mcts's first decisions on large_two_story, which then took off, 2026-12-16).
  GroundViewpointWorld(const GroundSegments& ground, const InflatedViews& views,
                       double edge_margin_m = 0.0)
      : ground_(ground), views_(views), edge_margin_m_(edge_margin_m) {}

  /// Ground cells of valid segments that are traversable (InflatedViews::traversable: the
  /// vehicle standing there is clear of inflated obstacles of the terrestrial view) and
  /// edge_margin_m inside their segment.
  void ground_cells_in(const Eigen::AlignedBox3d& box,
                       std::vector<std::int32_t>& out) const override {
    ground_.for_each_ground_cell(box, [&](std::int32_t index) {
      if (standable(index)) out.push_back(index);
    });
  }
  /// The bottom face of the ground cell, where the wheels touch (GroundSegments).
  [[nodiscard]] double ground_surface_z(std::int32_t index) const override {
    return ground_.surface_height(index);
  }
  [[nodiscard]] bool aerial_blocked(const Eigen::Vector3d& p) const override {
    return !views_.aerial_free(p);
  }
  /// A rolling sensor at `p` is clear when the ground cell it stands on (below p by at most
  /// the sensor height plus a cell) is traversable: the terrestrial view's body kernel is
  /// defined for the cell the vehicle stands on, not for the sensor's own cell.
  [[nodiscard]] bool terrestrial_blocked(const Eigen::Vector3d& p) const override {
    const auto cell = ground_.ground_cell_below(p);
    return !cell || !standable(*cell);
  }

 private:
  [[nodiscard]] bool standable(std::int32_t index) const {
    return views_.traversable(index) &&
           (edge_margin_m_ <= 0.0 || ground_.edge_distance(index) >= edge_margin_m_);
  }

  const GroundSegments& ground_;
  const InflatedViews& views_;
  double edge_margin_m_ = 0.0;
};

}  // namespace tabv::algorithms
