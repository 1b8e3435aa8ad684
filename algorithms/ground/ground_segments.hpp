#pragma once
// Ground segments of the voxel map by incremental BFS (Supp. 2, Fig. 2(b); PARAMETERS.md
// "Motion planning"). The terrain the terrestrial modality can roll on, found online from the
// map instead of assuming a floor at z = 0.
//
// Definitions (one grid cell = one voxel of OccupancyGrid):
// - A *surface cell* is a known-free cell whose cell directly below is occupied (or is a
//   known-free one-voxel hole in a floor: at least 7 of the 8 xy neighbours of that cell
//   occupied; grazing rays carve such holes), with no occupied cell in the `headroom_m` above
//   it (the vehicle's body fits). The vehicle sits on
//   the bottom face of a surface cell ("the robot sits on the ground cell"); while rolling its
//   sensor is `sensor_height_m` above that face (../shared/notes/paper-gaps.md).
// - Two surface cells are *ground-connected* when they are xy 8-neighbours and their heights
//   differ by at most `max_step_m` (the allowed step height). A cell's height is its bottom
//   face (whole cells), or with `measured_step_heights` the highest hit point the scans put in
//   the occupied cell it stands on (OccupancyGrid::hit_top; the cell's bottom where none was
//   recorded): a 0.1 m map cannot tell a 0.15 m stair tread below a slab from a one-cell step.
// - A surface cell is a *ground-consistent cell* when at least `min_similar_neighbours` of
//   the surface cells in its (2 window_radius_cells + 1)^2 xy window sit within `max_step_m`
//   of its height (Supp. 2: "a sufficient number of neighboring voxels at a similar height
//   within a local window").
// - A *segment* is a connected component of ground-consistent cells under ground
//   connectivity. A segment with fewer than `min_segment_cells` cells is kept (so that it can
//   grow) but is not ground ("the small red patch in Fig. 2(b)"). So stair treads whose rise
//   exceeds `max_step_m` are separate (small, hence rejected) segments, and a staircase with
//   a rise within `max_step_m` joins the floors it links into one segment.
//
// Incremental (Supp. 2: "When a new portion of the grid map is built, we use BFS to continue
// expanding ground segments"): per MapUpdate, first the surface status of the cells a changed
// cell can affect (itself, the cell above, headroom - 1 cells below) is re-evaluated; then the
// consistency of the cells whose window holds a cell whose surface status changed. A new
// ground-consistent cell inherits the id of a ground-connected neighbour's segment and BFS grows
// that segment over the new cells; a new cell joining two segments merges them into the older
// (smaller) id. A segment that lost cells is checked locally (do the remaining neighbours of each
// connected group of lost cells still connect near it?); only if not is it re-grown by BFS, and
// if it split, its largest part keeps the id and the rest get new ids.
// (ground_segments.cpp: cell tests and queries; ground_labels.cpp: the labelling.)
//
// Each valid segment also has its ground ESDF (ground_esdf.hpp), computed on the first query
// after the segment changed.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "algorithms/ground/ground_esdf.hpp"
#include "algorithms/map/occupancy_grid.hpp"

namespace tabv::algorithms {

/// Ground segmentation parameters. The paper gives none of these values (Supp. 2 names the
/// rule only); chosen for a 0.1 m map and a wheeled TABV of ~0.25-0.3 m radius.
struct GroundOptions {
  /// Allowed step height between ground-connected cells, m. 0.1 m = one voxel at 0.1 m: a
  /// ramp or a sensor-noise ridge joins, a 0.17 m stair riser does not (not given).
  double max_step_m = 0.1;
  /// Free space needed above a surface cell's bottom face, m: the body (not given; the
  /// sensor sits at 0.25 m, so 0.3 m). Rounded up to whole cells.
  double headroom_m = 0.3;
  /// Half-size of the local xy window, cells (1: a 3 x 3 window).
  int window_radius_cells = 1;
  /// Surface cells at a similar height needed in the window (the cell itself excluded) for a
  /// cell to be ground-consistent. 5 of 8: straight edges stay ground, lone spikes and
  /// one-cell-wide ridges do not (not given).
  int min_similar_neighbours = 5;
  /// Segments with fewer cells are not ground: 0.5 m^2 at 0.1 m (not given).
  int min_segment_cells = 50;
  /// Sensor height above the surface while rolling, m (paper-gaps "Vehicle and sensing").
  double sensor_height_m = 0.25;
  /// Holes in a segment's footprint at most this wide in x and in y (m, whole cells) are no
  /// edge of its ground ESDF (GroundEsdf's bridged_hole_cells): a floor seen from afar or from
  /// the air is speckled with cells no ray hit, and every such cell would otherwise hold its
  /// neighbours within the motion planner's edge margin, so that a rolling robot could not
  /// enter the floor it needs to see up close. 0: every hole is an edge.
  double bridged_hole_m = 0.0;
  /// Step heights from the measured hit points (the file comment) instead of whole cells.
  /// The motion search, the path shortcut and the terrestrial voxel search then roll only
  /// between ground-connected cells (with whole cells every two neighbouring ground cells
  /// within the step are, so for them nothing changes).
  bool measured_step_heights = false;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("max_step_m", max_step_m, "Allowed step height between ground-connected cells, m.");
    v("headroom_m", headroom_m, "free space needed above a surface cell's bottom face, m (chosen)");
    v("window_radius_cells", window_radius_cells, "Half-size of the local xy window, cells (1: a 3 x 3 window).");
    v("min_similar_neighbours", min_similar_neighbours, "surface cells of similar height needed in the window for ground (Supp. 3; chosen)");
    v("min_segment_cells", min_segment_cells, "Segments with fewer cells are not ground: 0.5 m^2 at 0.1 m (not given).");
    v("sensor_height_m", sensor_height_m, "Sensor height above the surface while rolling, m (paper-gaps 'Vehicle and sensing').");
    v("bridged_hole_m", bridged_hole_m, "holes in the ground this wide or less are no edge of its ESDF, m (chosen)");
    v("measured_step_heights", measured_step_heights, "step heights from the measured hit points, not whole cells (chosen)");
  }
};

/// One ground segment (valid or not).
struct GroundSegment {
  int id = -1;
  std::vector<std::int32_t> cells;  ///< grid indices of its cells (no particular order)
  bool valid = false;               ///< cells.size() >= min_segment_cells: counts as ground
  int min_z_cell = 0;               ///< lowest / highest cell layer (grid cell z) of its cells
  int max_z_cell = 0;
};

/// What one GroundSegments::update changed.
struct GroundUpdate {
  /// Cells whose is_ground() changed (either way), each once.
  std::vector<std::int32_t> changed;
  std::vector<int> changed_segments;  ///< ids whose cells or validity changed, ascending
  std::vector<int> removed_segments;  ///< ids that no longer exist, ascending

  [[nodiscard]] bool empty() const { return changed.empty() && changed_segments.empty(); }
};

class GroundSegments {
 public:
  /// Segments the whole of `grid` once. `grid` must outlive this object; pass every
  /// MapUpdate the grid returns to update(), in order. Throws std::invalid_argument on bad
  /// options (GroundOptions::validate).
  explicit GroundSegments(const OccupancyGrid& grid, const GroundOptions& options = {});

  /// Brings the segments up to date with one grid update (see the file comment).
  GroundUpdate update(const MapUpdate& map_update);

  // ---- Per cell (grid index; precondition 0 <= index < grid.cell_count()) ------------------
  /// Whether the cell is a cell of a valid segment: the vehicle can stand on it.
  [[nodiscard]] bool is_ground(std::int32_t index) const {
    const int s = label_[index];
    return s >= 0 && segments_[s].valid;
  }
  /// Id of the valid segment holding the cell; -1 if it is not ground.
  [[nodiscard]] int segment_id(std::int32_t index) const {
    return is_ground(index) ? label_[index] : -1;
  }
  /// Id of any segment (valid or too small) holding the cell; -1 if none.
  [[nodiscard]] int raw_segment_id(std::int32_t index) const { return label_[index]; }
  /// Whether the cell is a surface cell (see the file comment), from the current map.
  [[nodiscard]] bool is_surface(std::int32_t index) const;
  /// Height of the face the vehicle stands on (bottom of the cell), m.
  [[nodiscard]] double surface_height(std::int32_t index) const;
  /// The height the step test compares (file comment), m; for a cell that is no surface
  /// cell, surface_height.
  [[nodiscard]] double step_height(std::int32_t index) const;
  /// Where the sensor is while rolling on this cell: the cell's xy centre,
  /// surface_height + sensor_height_m.
  [[nodiscard]] Eigen::Vector3d sensor_position(std::int32_t index) const;
  /// The ground ESDF at a ground cell (distance to its segment's edge, m; 0 on the edge);
  /// -1 for a cell that is not ground. Computes the segment's field if it changed since the
  /// last query (not thread-safe).
  [[nodiscard]] double edge_distance(std::int32_t index) const;
  /// The ground ESDF of a valid segment (computed on demand, as edge_distance); an empty field
  /// for an unknown or invalid id.
  [[nodiscard]] const GroundEsdf& esdf(int id) const;

  // ---- Queries by position ---------------------------------------------------------------
  /// The ground cell the vehicle would stand on at `p`: the first ground cell in p's column
  /// from p's cell down to `max_drop_m` below p (default: sensor height plus one cell, so a
  /// rolling sensor position finds its cell). nullopt if none or p is outside the grid.
  [[nodiscard]] std::optional<std::int32_t> ground_cell_below(const Eigen::Vector3d& p) const;
  [[nodiscard]] std::optional<std::int32_t> ground_cell_below(const Eigen::Vector3d& p,
                                                              double max_drop_m) const;
  /// Calls visit(index) for every ground cell whose centre lies in `box` (m), in ascending
  /// index order.
  template <class Visit>
  void for_each_ground_cell(const Eigen::AlignedBox3d& box, Visit&& visit) const;

  // ---- Segments --------------------------------------------------------------------------
  /// nullptr if no segment has this id.
  [[nodiscard]] const GroundSegment* segment(int id) const;
  /// Ids of the valid segments, ascending.
  [[nodiscard]] std::vector<int> valid_segment_ids() const;
  /// Number of ground cells (cells of valid segments).
  [[nodiscard]] std::int64_t ground_cell_count() const;

  /// Whether the step between two surface cells is within max_step_m: always with whole cells
  /// (callers pair cells at most max_step_cells() apart), by their measured heights otherwise.
  [[nodiscard]] bool step_ok(std::int32_t a, std::int32_t b) const {
    return !options_.measured_step_heights || within_step(a, height_[a], b, height_[b]);
  }
  /// Whether two ground cells are ground-connected neighbours (file comment).
  [[nodiscard]] bool ground_connected(std::int32_t a, std::int32_t b) const;
  [[nodiscard]] int headroom_cells() const { return headroom_cells_; }
  [[nodiscard]] int max_step_cells() const { return max_step_cells_; }
  [[nodiscard]] const GroundOptions& options() const { return options_; }
  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }

 private:
  /// Per-cell state bits.
  enum Bits : std::uint8_t { kConsistent = 1, kSurface = 2 };
  /// Per-cell scratch bits, all zero between calls.
  enum Scratch : std::uint8_t {
    kQueued = 1,
    kTracked = 2,
    kWasGround = 4,
    kVisited = 8,
    kLost = 16,
    kTarget = 32
  };

  [[nodiscard]] bool compute_consistent(std::int32_t index) const;  ///< from the kSurface bits
  /// The step height of a surface cell from the map, as height_ stores it (file comment).
  [[nodiscard]] std::uint8_t measure_height(std::int32_t index) const;
  /// Whether two cells' step heights, `qa` and `qb` as height_ stores them, differ by at most
  /// the step (true with whole cells: the callers only pair cells within max_step_cells).
  [[nodiscard]] bool within_step(std::int32_t a, std::uint8_t qa, std::int32_t b,
                                 std::uint8_t qb) const;

  /// Regrows the segments whose cells lost a ground connection because their heights changed
  /// and merges those that gained one (the update's step 4).
  void reconnect(const std::vector<std::pair<std::int32_t, std::uint8_t>>& height_changed,
                 std::vector<int>& touched);
  /// A one-voxel hole in a floor the wheels roll over (see ground_segments.cpp).
  [[nodiscard]] bool bridged(const Eigen::Vector3i& cell) const;
  /// Calls f(neighbour) for the geometric ground neighbours (xy 8-neighbours, |dz| <= step).
  template <class F>
  void for_each_neighbour(std::int32_t index, F&& f) const;
  template <class F>
  void for_each_connected(std::int32_t index, F&& f) const;  ///< consistent neighbours
  /// Remembers the cell's is_ground() before this update first changes it.
  void track(std::int32_t index);
  void relabel(std::int32_t index, int id);
  int new_segment();
  void merge_into(int target, int other, std::vector<int>& touched);
  void grow(std::int32_t seed, int id, std::vector<int>& touched);
  void absorb(std::span<const std::int32_t> added, std::vector<int>& touched);
  /// Whether removing `lost` (cells that were in segment `id`, already unlabelled) cannot have
  /// split it: each connected group of them has its remaining neighbours connected nearby.
  [[nodiscard]] bool still_connected(int id, std::span<const std::int32_t> lost);
  void regrow(int id, std::vector<int>& touched);
  /// Compacts the touched segments, sets validity, fills `result`.
  void finish(std::vector<int>& touched, GroundUpdate& result);

  const OccupancyGrid& grid_;
  GroundOptions options_;
  int headroom_cells_ = 3;
  int max_step_cells_ = 1;
  std::vector<std::uint8_t> bits_;        ///< per cell: Bits
  /// per surface cell with measured_step_heights: 1 + the height of what it stands on above
  /// its own bottom less one cell, in 1/OccupancyGrid::kTopSteps of a cell; 0 elsewhere
  std::vector<std::uint8_t> height_;
  std::vector<int> label_;                ///< per cell: segment id, -1 none
  std::vector<std::uint8_t> scratch_;     ///< per cell: Scratch bits
  std::vector<std::int32_t> tracked_;     ///< cells with kTracked set
  std::vector<GroundSegment> segments_;   ///< by id; id == index; dead ones have no cells
  mutable std::vector<GroundEsdf> esdf_;  ///< by id, valid where esdf_fresh_
  mutable std::vector<char> esdf_fresh_;
};

template <class Visit>
void GroundSegments::for_each_ground_cell(const Eigen::AlignedBox3d& box, Visit&& visit) const {
  const double r = grid_.resolution();
  const Eigen::Vector3i dims = grid_.dims();
  const Eigen::Vector3d origin = grid_.index_to_coord(0);  // centre of cell (0, 0, 0)
  Eigen::Vector3i lo, hi;
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::max(0, static_cast<int>(std::ceil((box.min()[i] - origin[i]) / r - 1e-9)));
    hi[i] =
        std::min(dims[i] - 1, static_cast<int>(std::floor((box.max()[i] - origin[i]) / r + 1e-9)));
    if (lo[i] > hi[i]) return;
  }
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const std::int32_t index = grid_.cell_to_index({x, y, z});
        if (is_ground(index)) visit(index);
      }
}

}  // namespace tabv::algorithms
