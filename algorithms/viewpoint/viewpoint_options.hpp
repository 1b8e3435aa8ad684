#pragma once
// Options of bimodal viewpoint generation (Alg. 1 of Supp. 1). The paper gives the shape of
// the sampling (Sec. IV-A, Supp. 1: cylindrical sampling in [d_min, d_max] and phi around the
// normal at several heights; ground cells with a fixed vertical offset and a minimum spacing)
// and the greedy's two thresholds (95 %, 15 %), but not the sampling values: those follow
// ../shared/notes/paper-gaps.md "Viewpoints" and "Vehicle and sensing".

namespace tabv::algorithms {

struct ViewpointOptions {
  // ---- Raw aerial viewpoints: cylinder around the cluster mean (Supp. 1, Fig. 1 (2)) -----
  double aerial_radius_min_m = 1.0;  ///< d_min (not given; paper-gaps: 1.0 m)
  double aerial_radius_max_m = 3.0;  ///< d_max (not given; paper-gaps: 3.0 m)
  int aerial_rings = 4;              ///< radii evenly from d_min to d_max (paper-gaps: 4)
  /// phi: azimuths within +- this of the cluster normal's azimuth (paper-gaps: 90 deg).
  double aerial_azimuth_half_range_deg = 90.0;
  double aerial_azimuth_step_deg = 15.0;  ///< azimuth spacing (paper-gaps: 15 deg)
  /// Height layers: mean z + k * step for k centred on 0 (3 layers: -0.5, 0, +0.5 m;
  /// paper-gaps), clamped into the map's box.
  int aerial_height_layers = 3;
  double aerial_height_step_m = 0.5;
  /// A normal whose horizontal part is shorter than this has no meaningful azimuth (a cluster
  /// lying flat, e.g. over a floor edge): its azimuths then span the full circle.
  double min_normal_xy = 0.2;

  // ---- Raw terrestrial viewpoints: ground cells near the cluster (Supp. 1, Fig. 1 (3)) ----
  /// Ground cells whose viewpoint lies within this distance of the cluster mean (3-D), m
  /// (not given; paper-gaps: 3.0 m).
  double terrestrial_radius_m = 3.0;
  /// Minimum distance between two terrestrial viewpoints, m (not given; paper-gaps: 0.5 m).
  double terrestrial_min_spacing_m = 0.5;
  /// The fixed vertical offset: sensor height above the ground surface while rolling, m
  /// (not given; paper-gaps "Vehicle and sensing": 0.25 m).
  double terrestrial_sensor_height_m = 0.25;

  // ---- Information gain and yaw (Supp. 1: "yaw optimization similar to [FUEL]") ----------
  /// Candidate yaws: the direction to the cluster mean plus multiples of this step; the one
  /// with the largest IG wins, ties to the smallest turn from the mean direction. Sensors
  /// with a 360 deg FoV face the cluster mean (any yaw sees the same).
  double yaw_step_deg = 15.0;
  /// Count visibility on the cluster's downsampled cells (FUEL's filtered cells), each
  /// weighted by the number of the cluster's cells in its block, so that IG is still a count
  /// of frontier voxels (Sec. V-C) at a fraction of the ray casts. false: every cell.
  bool use_downsampled = true;
  /// The block edge of FrontierCluster::downsampled, in cells: must equal the frontier
  /// finder's FrontierOptions::down_sample (checked against the cluster's size).
  int down_sample = 3;
  /// A viewpoint must see at least this many of its cluster's cells (not given; paper-gaps,
  /// FUEL's min_visib_num 15).
  int min_visible_cells = 15;

  // ---- The greedy of Alg. 1 (Supp. 1, lines 6-8) --------------------------------------
  double coverage_target = 0.95;    ///< stop once this fraction of C is covered (Alg. 1)
  double min_gain_fraction = 0.15;  ///< stop when the best Delta IG < this x C.size (Alg. 1)
  /// Alg. 1 removes the viewpoints AS selected from P_air (line 12) before HS tops up from
  /// P_air (line 23). Read literally, HS can never reuse an AS viewpoint; we read each
  /// strategy as drawing from the full raw set (false, the default), because a shared best
  /// aerial viewpoint belongs in both alternatives. true: the literal reading.
  bool hs_excludes_as_viewpoints = false;
  /// The FoV of a terrestrial viewpoint in the planner's model (Supp. 10 "about half"): true,
  /// the upper half [0, +v/2] (vehicle::planning_fov; paper-gaps, corrected); false, the half
  /// about the horizon [-v/4, +v/4] (the withdrawn reading, kept for comparison).
  bool terrestrial_fov_upper_half = true;
  /// What "visible" means for a frontier cell (Sec. V-C's IG, the greedy's coverage): false,
  /// a clear line of sight to the cell (FUEL's test); true, only where a ray reaches the
  /// unknown side the frontier faces and so can make it known (VisibilityEvaluator::reveals:
  /// the beam through the cell enters unknown space just behind it, or a ray to an unknown
  /// neighbour meets unknown space before anything occupied). A frontier sheet over the top of a box or a ledge has its unknown
  /// side below it: a rolling sensor under that top sees the free cells over it, never the
  /// top, and with false its viewpoints promise a gain no scan can deliver. Off: over every
  /// built-in scene's cells at 10 seeds it covers -0.006 (-0.019 .. +0.006; README).
  bool reveal_unknown_side = false;

  /// Throws std::invalid_argument naming the first bad field and its value.
  void validate() const;

  /// Calls v(name, field) for every field (loading, validation, run records).
  template <class Visitor>
  void visit(Visitor&& v) {
    v("aerial_radius_min_m", aerial_radius_min_m, "d_min (not given; paper-gaps: 1.0 m)");
    v("aerial_radius_max_m", aerial_radius_max_m, "d_max (not given; paper-gaps: 3.0 m)");
    v("aerial_rings", aerial_rings, "radii evenly from d_min to d_max (paper-gaps: 4)");
    v("aerial_azimuth_half_range_deg", aerial_azimuth_half_range_deg, "phi: azimuths within +- this of the cluster normal's azimuth (paper-gaps: 90 deg).");
    v("aerial_azimuth_step_deg", aerial_azimuth_step_deg, "azimuth spacing (paper-gaps: 15 deg)");
    v("aerial_height_layers", aerial_height_layers, "height layers around the cluster mean z (paper-gaps: 3)");
    v("aerial_height_step_m", aerial_height_step_m, "height layer spacing, m (paper-gaps: 0.5 m)");
    v("min_normal_xy", min_normal_xy, "a normal with a shorter horizontal part has no azimuth (chosen)");
    v("terrestrial_radius_m", terrestrial_radius_m, "ground cells within this of the cluster mean, m (paper-gaps: 3.0 m)");
    v("terrestrial_min_spacing_m", terrestrial_min_spacing_m, "Minimum distance between two terrestrial viewpoints, m (not given; paper-gaps: 0.5 m).");
    v("terrestrial_sensor_height_m", terrestrial_sensor_height_m, "terrestrial viewpoint height above the ground, m (paper-gaps: 0.25 m)");
    v("yaw_step_deg", yaw_step_deg, "candidate yaw spacing, deg (Supp. 1, FUEL-like yaw optimisation; chosen)");
    v("use_downsampled", use_downsampled, "count visibility on the cluster's downsampled cells (FUEL; chosen)");
    v("down_sample", down_sample, "downsampling block edge, cells (FUEL; chosen 3)");
    v("min_visible_cells", min_visible_cells, "a viewpoint sees at least this many cluster cells (paper-gaps: 15)");
    v("coverage_target", coverage_target, "stop once this fraction of C is covered (Alg. 1)");
    v("min_gain_fraction", min_gain_fraction, "stop when the best Delta IG < this x C.size (Alg. 1)");
    v("hs_excludes_as_viewpoints", hs_excludes_as_viewpoints, "Alg. 1: HS greedy leaves out the AS viewpoints (chosen: false)");
    v("terrestrial_fov_upper_half", terrestrial_fov_upper_half, "Supp. 10, paper-gaps: a rolling viewpoint sees the upper half (false: the half about the horizon)");
    v("reveal_unknown_side", reveal_unknown_side, "a frontier cell counts as visible only where a ray reaches its unknown side (false: a ray to the cell, FUEL's test; chosen)");
  }
};

}  // namespace tabv::algorithms
