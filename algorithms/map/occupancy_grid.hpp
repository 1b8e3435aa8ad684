#pragma once
// The robot's map: a dense voxel grid over the scene's exploration box with OctoMap's
// occupancy semantics (Sec. IV; issue 3 "Map"). Cells are addressed by octomap::OcTreeKey
// exactly as an octomap::OcTree of the same resolution addresses them, so the grid and an
// OcTree agree voxel for voxel, and the grid exports to an OcTree (map_export.hpp).
// A dense array because every later step (IG ray casts, frontier checks, A*) queries the map
// millions of times: an array read instead of an octree descent.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cassert>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "algorithms/map/key_box.hpp"
#include "algorithms/map/ray_keys.hpp"
#include "vehicle/model.hpp"

namespace tabv::algorithms {

/// OctoMap's sensor model; the defaults are OctoMap's own (AbstractOccupancyOcTree's
/// constructor: prob_hit 0.7, prob_miss 0.4, clamping 0.1192 / 0.971, occupancy 0.5).
struct OccupancyGridOptions {
  double resolution_m = 0.1;           ///< voxel edge; FUEL's and the paper's 0.1 m
  double prob_hit = 0.7;               ///< P(occupied | endpoint)
  double prob_miss = 0.4;              ///< P(occupied | ray passed through)
  double clamping_thres_min = 0.1192;  ///< lower clamp of a cell's probability
  double clamping_thres_max = 0.971;   ///< upper clamp of a cell's probability
  double occupancy_thres = 0.5;        ///< probability >= this counts as occupied
  /// false (OctoMap's insertPointCloud(discretize = true)): a hit's free cells are traced to
  /// its endpoint cell's centre. true: to the hit point itself. Tracing to the centre, a ray
  /// grazing a floor runs inside the floor's own voxel layer for the last half voxel of
  /// height (0.05 m / tan(angle): 0.6 m at 5 deg) and clears floor voxels other rays found
  /// solid; the exploration stack traces to the hit point (ExplorationStackOptions).
  bool trace_to_hit_point = false;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("resolution_m", resolution_m, "voxel edge, m (FUEL's and the paper's 0.1 m)");
    v("prob_hit", prob_hit, "P(occupied | endpoint) (OctoMap default)");
    v("prob_miss", prob_miss, "P(occupied | ray passed through) (OctoMap default)");
    v("clamping_thres_min", clamping_thres_min, "lower clamp (OctoMap default)");
    v("clamping_thres_max", clamping_thres_max, "upper clamp (OctoMap default)");
    v("occupancy_thres", occupancy_thres, "occupied at or above this (OctoMap default)");
    v("trace_to_hit_point", trace_to_hit_point, "chosen: free cells traced to the hit point");
  }
};

/// A cell's state as the planner sees it.
enum class CellState : std::uint8_t { kUnknown, kFree, kOccupied };

/// What one update changed: every cell whose CellState changed (each once, in the order the
/// update touched them), its state before, and the key box enclosing them (empty when
/// nothing changed).
struct MapUpdate {
  std::vector<std::int32_t> changed;
  std::vector<CellState> previous;  ///< previous[i]: state of changed[i] before the update
  KeyBox changed_box;
  /// Cells that received a log-odds update (changed or not); as OcTree::updateNode, a miss on a
  /// cell already at the lower clamp is none.
  std::int32_t updated_cells = 0;
  /// Cells whose recorded hit top (OccupancyGrid::hit_top) rose in this update, each once,
  /// whatever their state: a surface's height is known better than its cell's.
  std::vector<std::int32_t> raised_tops;

  [[nodiscard]] bool empty() const { return changed.empty(); }
};

class OccupancyGrid {
 public:
  /// Covers every voxel whose interior meets `box` (metres). Throws std::invalid_argument
  /// naming the bad value for an empty box, a non-positive resolution, probabilities outside
  /// (0, 1) or out of order, or a box beyond the OcTree's key range.
  explicit OccupancyGrid(const Eigen::AlignedBox3d& box, const OccupancyGridOptions& options = {});

  /// Integrates one scan with octomap::OcTree::insertPointCloud(discretize = true) semantics:
  /// hit endpoints are discretized to their cell centres (duplicate endpoint cells traced
  /// once); each ray's cells (computeRayKeys: origin cell to the cell before the endpoint)
  /// are free, hit endpoint cells occupied; misses (hit = 0) clear up to their endpoint at max
  /// range without an occupied cell. One update per cell per scan; occupied wins over free.
  /// Rays are clipped to the grid's box. Throws std::invalid_argument if the scan's endpoint
  /// and hit arrays differ in size.
  MapUpdate update(const vehicle::Scan& scan);

  /// One update per listed cell (indices; duplicates collapse, occupied wins over free), the
  /// same integration `update(scan)` ends with. For building maps by hand (tests) and for
  /// callers that compute their own ray cells. Throws std::out_of_range for a bad index.
  MapUpdate update_cells(std::span<const std::int32_t> free_cells,
                         std::span<const std::int32_t> occupied_cells);

  // ---- Geometry (all inline; keys as octomap::OcTree::coordToKey) ------------------------
  [[nodiscard]] double resolution() const { return tracer_.resolution(); }
  [[nodiscard]] const OccupancyGridOptions& options() const { return options_; }
  [[nodiscard]] const Eigen::AlignedBox3d& box() const { return box_; }  ///< as given, metres
  [[nodiscard]] const KeyBox& key_box() const { return key_box_; }       ///< keys of all cells
  [[nodiscard]] const Eigen::Vector3i& dims() const { return dims_; }    ///< cells per axis
  [[nodiscard]] std::int32_t cell_count() const { return cell_count_; }
  [[nodiscard]] std::int32_t stride(int axis) const { return strides_[axis]; }  ///< index step
  [[nodiscard]] const RayKeyTracer& tracer() const { return tracer_; }

  [[nodiscard]] bool contains(const octomap::OcTreeKey& key) const {
    return key_box_.contains(key);
  }
  [[nodiscard]] bool contains(const Eigen::Vector3d& p) const {
    const auto k = coord_to_key(p);
    return k && contains(*k);
  }
  /// Local cell coordinates (0 .. dims-1 inside the grid).
  [[nodiscard]] bool contains_cell(const Eigen::Vector3i& c) const {
    return (c.array() >= 0).all() && (c.array() < dims_.array()).all();
  }

  /// The OcTree key of a point (coordToKeyChecked); nullopt beyond the tree's key range.
  [[nodiscard]] std::optional<octomap::OcTreeKey> coord_to_key(const Eigen::Vector3d& p) const {
    return tracer_.coord_to_key(p.cast<float>());
  }
  /// Centre of a key's cell, metres (OcTree::keyToCoord).
  [[nodiscard]] Eigen::Vector3d key_to_coord(const octomap::OcTreeKey& key) const {
    return {tracer_.key_to_coord(key[0]), tracer_.key_to_coord(key[1]),
            tracer_.key_to_coord(key[2])};
  }
  /// Precondition contains(key).
  [[nodiscard]] std::int32_t key_to_index(const octomap::OcTreeKey& key) const {
    assert(contains(key));
    return (key[0] - key_box_.min[0]) + strides_[1] * (key[1] - key_box_.min[1]) +
           strides_[2] * (key[2] - key_box_.min[2]);
  }
  [[nodiscard]] Eigen::Vector3i index_to_cell(std::int32_t index) const {
    assert(index >= 0 && index < cell_count_);
    const std::int32_t z = index / strides_[2];
    const std::int32_t rest = index - z * strides_[2];
    const std::int32_t y = rest / strides_[1];
    return {rest - y * strides_[1], y, z};
  }
  /// Precondition contains_cell(cell).
  [[nodiscard]] std::int32_t cell_to_index(const Eigen::Vector3i& c) const {
    return c.x() + strides_[1] * c.y() + strides_[2] * c.z();
  }
  [[nodiscard]] octomap::OcTreeKey cell_to_key(const Eigen::Vector3i& c) const {
    return {static_cast<octomap::key_type>(key_box_.min[0] + c.x()),
            static_cast<octomap::key_type>(key_box_.min[1] + c.y()),
            static_cast<octomap::key_type>(key_box_.min[2] + c.z())};
  }
  [[nodiscard]] octomap::OcTreeKey index_to_key(std::int32_t index) const {
    return cell_to_key(index_to_cell(index));
  }
  [[nodiscard]] Eigen::Vector3d index_to_coord(std::int32_t index) const {
    return key_to_coord(index_to_key(index));
  }
  /// The index of the cell holding `p`; nullopt outside the grid.
  [[nodiscard]] std::optional<std::int32_t> coord_to_index(const Eigen::Vector3d& p) const {
    const auto k = coord_to_key(p);
    if (!k || !contains(*k)) return std::nullopt;
    return key_to_index(*k);
  }

  // ---- Occupancy (hot: inline array reads) -------------------------------------------------
  /// Log-odds of a known cell; kUnknownLogOdds for a cell never updated.
  [[nodiscard]] float log_odds(std::int32_t index) const { return log_odds_[index]; }
  [[nodiscard]] bool is_known(std::int32_t index) const {
    return log_odds_[index] >= clamp_min_log_;
  }
  /// Precondition 0 <= index < cell_count().
  [[nodiscard]] CellState state(std::int32_t index) const {
    const float v = log_odds_[index];
    if (v >= occupancy_thres_log_) return CellState::kOccupied;  // OcTree::isNodeOccupied
    return v >= clamp_min_log_ ? CellState::kFree : CellState::kUnknown;
  }
  /// Keys outside the grid are unknown (as an OcTree without a node there).
  [[nodiscard]] CellState state(const octomap::OcTreeKey& key) const {
    return contains(key) ? state(key_to_index(key)) : CellState::kUnknown;
  }
  [[nodiscard]] CellState state(const Eigen::Vector3d& p) const {
    const auto i = coord_to_index(p);
    return i ? state(*i) : CellState::kUnknown;
  }
  [[nodiscard]] std::int32_t known_count() const { return known_count_; }

  /// The highest hit point a scan has put in this cell, m, quantized down to 1/kTopSteps of a
  /// cell; NaN if no scan's hit fell in it (update_cells records none). A floor's voxel says
  /// only that its top lies somewhere in the cell's 0.1 m: the ground's step test reads the
  /// measured top instead (GroundOptions::measured_step_heights), so that a 0.15 m stair
  /// tread below a slab is not one cell's step.
  [[nodiscard]] double hit_top(std::int32_t index) const {
    const std::uint8_t q = hit_top_[index];
    if (q == 0) return std::numeric_limits<double>::quiet_NaN();
    return key_to_coord(index_to_key(index)).z() +
           resolution() * ((q - 1) / double(kTopSteps) - 0.5);
  }
  /// hit_top as stored: 0 none, else 1 + the top's height above the cell's bottom in
  /// 1/kTopSteps of a cell (rounded down).
  [[nodiscard]] std::uint8_t hit_top_code(std::int32_t index) const { return hit_top_[index]; }
  /// Resolution of hit_top within a cell (1/20 of 0.1 m: 5 mm).
  static constexpr int kTopSteps = 20;
  /// How many updates (update or update_cells) the grid has integrated: a search that caches
  /// what it read of the map keys the cache on this.
  [[nodiscard]] std::uint64_t update_count() const { return update_count_; }

  /// Stored value of a never-updated cell (below every clamped log-odds).
  static constexpr float kUnknownLogOdds = -std::numeric_limits<float>::infinity();

 private:
  enum ScanMark : std::uint8_t { kMarkFree = 1, kMarkOccupied = 2, kMarkTopRaised = 4 };

  /// Records a hit at height z in the cell (its key's z); marks the cell when its top rose.
  void record_hit_top(std::int32_t index, int key_z, float z);

  void mark(std::int32_t index, std::uint8_t what) {
    if (scan_marks_[index] == 0) touched_.push_back(index);
    scan_marks_[index] |= what;
  }
  MapUpdate integrate_touched();

  OccupancyGridOptions options_;
  Eigen::AlignedBox3d box_;
  RayKeyTracer tracer_;
  KeyBox key_box_;
  Eigen::Vector3i dims_;
  std::int32_t strides_[3] = {1, 0, 0};
  std::int32_t cell_count_ = 0;
  std::int32_t known_count_ = 0;
  std::uint64_t update_count_ = 0;

  // Log-odds constants as OctoMap stores them (float, octomap::logodds).
  float hit_log_, miss_log_, clamp_min_log_, clamp_max_log_, occupancy_thres_log_;

  std::vector<float> log_odds_;  ///< per cell; kUnknownLogOdds until first updated
  /// per cell: 0 no hit, else 1 + the highest hit's height in the cell in 1/kTopSteps (floor)
  std::vector<std::uint8_t> hit_top_;
  // Per-scan scratch (not map state): marks of the cells touched by the scan being
  // integrated, all zero between updates; touched_ lists them once each.
  std::vector<std::uint8_t> scan_marks_;
  std::vector<std::int32_t> touched_;
};

}  // namespace tabv::algorithms
