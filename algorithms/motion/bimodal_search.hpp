#pragma once
// The motion planner's front end (Sec. VI, Supp. 2): a best-first search over (cell, modality)
// with modality-aware moves. Terrestrial moves go between 8-connected ground cells of the
// ground segments (height change within the wheel's step limit), free in the terrestrial view
// and at least the edge margin from the segment's edge (ground ESDF); aerial moves go between
// 26-connected cells free in the aerial inflated view; a take-off rises from a ground cell to the
// take-off height, a landing descends onto a ground cell. Unknown space is never free.
// Heading is not a search dimension: the two-wheeled vehicle turns in place, so any sequence of
// straight terrestrial moves is executable without sideways motion (the back end turns it at
// each vertex).

#include <cstdint>
#include <vector>

#include "algorithms/motion/motion_planner.hpp"

namespace tabv::algorithms {

struct PathPoint {
  std::int32_t cell = -1;  ///< terrestrial: the ground cell; aerial: the body centre's cell
  vehicle::Modality modality = vehicle::Modality::kTerrestrial;
};

struct SearchResult {
  MotionStatus status = MotionStatus::kNoPath;
  std::vector<PathPoint> path;  ///< start to goal
  int expansions = 0;
};

/// The search's per-node state (cost so far, parent, open/closed), dense over the map's
/// (cell, modality) nodes and reused from one search to the next: a search starts a new
/// generation instead of clearing the arrays (12 bytes per node, allocated once).
class SearchScratch {
 public:
  /// Starts a search over `nodes` nodes: every node unseen.
  void begin(std::size_t nodes);
  [[nodiscard]] bool seen(std::int32_t id) const { return stamp_[id] >= generation_; }
  [[nodiscard]] bool closed(std::int32_t id) const { return stamp_[id] == generation_ + 1; }
  [[nodiscard]] float g(std::int32_t id) const { return g_[id]; }
  [[nodiscard]] std::int32_t parent(std::int32_t id) const { return parent_[id]; }
  void open(std::int32_t id, float g, std::int32_t parent) {
    stamp_[id] = generation_;
    g_[id] = g;
    parent_[id] = parent;
  }
  void close(std::int32_t id) { stamp_[id] = generation_ + 1; }

 private:
  std::vector<std::uint32_t> stamp_;  ///< generation_: open, generation_ + 1: closed, below: unseen
  std::vector<float> g_;
  std::vector<std::int32_t> parent_;
  std::uint32_t generation_ = 0;
};

class BimodalSearch {
 public:
  /// `scratch`: state reused across searches (see SearchScratch); nullptr: a fresh one per
  /// search. One scratch must not serve two searches at the same time.
  BimodalSearch(const OccupancyGrid& map, const GroundSegments& ground, const InflatedViews& views,
                const vehicle::VehicleParams& params, const MotionPlannerOptions& options,
                SearchScratch* scratch = nullptr);

  /// Whether a rolling vehicle may be on this ground cell (ground, traversable, edge margin).
  [[nodiscard]] bool drivable(std::int32_t cell) const;
  /// Whether a flying body centre may be in this cell (aerial view free).
  [[nodiscard]] bool flyable(std::int32_t cell) const;
  /// The take-off cell above ground cell `ground` (takeoff_height above its surface), if the
  /// column up to it is flyable from there; -1 otherwise.
  [[nodiscard]] std::int32_t takeoff_cell(std::int32_t ground) const;
  /// The lowest drivable cell of the column at xy offset (dx, dy) from cell `c` within the
  /// wheel's step limit (GroundSegments::step_ok); -1 if none.
  [[nodiscard]] std::int32_t ground_neighbour(const Eigen::Vector3i& c, int dx, int dy) const;
  /// The rolling moves from ground cell `c`: `visit(next_cell, dx, dy)` for each xy neighbour's
  /// ground_neighbour, a diagonal only when both cells it passes between are drivable too (no
  /// corner cutting). The one rule of where a rolling vehicle may go (search() and
  /// BimodalMotionPlanner::floor_lookout).
  template <class Visit>
  void for_each_rolling_move(const Eigen::Vector3i& c, Visit&& visit) const {
    std::int32_t next[3][3];
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        next[dx + 1][dy + 1] = (dx || dy) ? ground_neighbour(c, dx, dy) : -1;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const std::int32_t ni = next[dx + 1][dy + 1];
        if (ni < 0) continue;
        if (dx && dy && (next[dx + 1][1] < 0 || next[1][dy + 1] < 0)) continue;
        visit(ni, dx, dy);
      }
  }

  /// Searches from `start` to `goal`. `aerial_target`: only aerial moves (plus a take-off from
  /// the start cell when rolling), and no landing. At most options.max_expansions nodes are
  /// expanded (kBudgetExhausted beyond).
  [[nodiscard]] SearchResult search(PathPoint start, PathPoint goal, bool aerial_target) const;

 private:
  const OccupancyGrid& map_;
  const GroundSegments& ground_;
  const InflatedViews& views_;
  vehicle::VehicleParams params_;
  MotionPlannerOptions options_;
  SearchScratch* scratch_;
  int takeoff_cells_ = 5;
};

}  // namespace tabv::algorithms
