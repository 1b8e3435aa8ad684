#pragma once
// A* on the voxel map (Supp. 3.2 i): the accurate path length between two nearby points.
// - aerial: 3-D, 26-connected, over cells free in the aerial inflated view (Supp. 2 Fig. 3(c));
// - terrestrial: over ground cells (ground_segments.hpp), xy 8-connected with steps within
//   max_step (the segments' own connectivity), over cells free in the terrestrial view.
// Steps cost the Euclidean distance between cell centres; the heuristic is the grid's own
// free-space optimum to the goal (3-D octile distance; consistent, so the first goal pop is
// optimal, and tight, so open space costs few expansions). The reported
// length adds the straight offsets from `a` to the start cell's reference point and from the
// goal cell's to `b` (aerial: cell centres; terrestrial: GroundSegments::sensor_position).
//
// The search is bounded by a node-EXPANSION budget, never wall time (issue 3: results must not
// depend on machine load), and by a box: the bounding box of a and b grown by box_margin_m. A box
// that a plane of cells the search may not enter splits between a and b (a wall whose door lies
// outside the box, a floor slab) is answered kNoPath before any expansion: exact, since every
// path inside the box crosses that plane (a third of the searches that would exhaust their
// budget in large_two_story are these: README Performance).
// Not thread-safe: one VoxelAstar per thread (it keeps per-cell scratch between searches).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "algorithms/inflation/inflated_views.hpp"

namespace tabv::algorithms {

struct VoxelSearchOptions {
  /// Node expansions before the search gives up with kBudgetExhausted. Replaces the paper's
  /// "time threshold" (Supp. 3.2 i; not given). 8000 expansions: at most a few ms of one
  /// core, enough for a detour through a door within dis_thres (tests/bench/bench_paths.cpp).
  int max_expansions = 8000;
  double box_margin_m = 1.5;  ///< search box = bbox(a, b) grown by this, m (not given)
  /// Terrestrial search: how far below a query point its ground cell may be, m. Covers a
  /// rolling sensor (0.25 m) and a hovering vehicle over the floor it would land on.
  double terrestrial_max_drop_m = 3.0;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("max_expansions", max_expansions, "Node expansions before the search gives up with kBudgetExhausted.");
    v("box_margin_m", box_margin_m, "search box = bbox(a, b) grown by this, m (not given)");
    v("terrestrial_max_drop_m", terrestrial_max_drop_m, "terrestrial search: largest drop searched below a cell, m (chosen)");
  }
};

enum class SearchStatus : std::uint8_t {
  kFound,              ///< a path; length_m is its length
  kNoPath,             ///< the search space (inside the box) holds no path
  kBudgetExhausted,    ///< max_expansions reached before the goal
  kBadEndpoint,        ///< an end is outside the grid, not free, or (terrestrial) not on ground
  kDifferentSegments,  ///< terrestrial: the ends stand on different ground segments: no
                       ///< ground path exists anywhere in the current map
};

[[nodiscard]] const char* to_string(SearchStatus s);

struct VoxelPath {
  SearchStatus status = SearchStatus::kNoPath;
  double length_m = 0.0;  ///< valid when status == kFound
  int expansions = 0;
  std::vector<std::int32_t> cells;  ///< grid indices start .. goal when found
};

class VoxelAstar {
 public:
  /// `views` (and the grid and ground it refers to) must outlive the searcher.
  explicit VoxelAstar(const InflatedViews& views, const VoxelSearchOptions& options = {});

  /// Aerial path a -> b. Start and goal cells must be known free (inflation is not required
  /// of the ends, so a vehicle close to a wall can still leave); every other cell on the path
  /// must be free in the aerial view.
  [[nodiscard]] VoxelPath aerial(const Eigen::Vector3d& a, const Eigen::Vector3d& b);
  /// Terrestrial path between the ground cells below a and b (terrestrial_max_drop_m).
  [[nodiscard]] VoxelPath terrestrial(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

  [[nodiscard]] const VoxelSearchOptions& options() const { return options_; }
  void set_max_expansions(int n) { options_.max_expansions = n; }

 private:
  /// Inclusive cell-coordinate bounds of a search.
  struct CellBox {
    Eigen::Vector3i lo, hi;
    [[nodiscard]] bool contains(const Eigen::Vector3i& c) const {
      return (c.array() >= lo.array()).all() && (c.array() <= hi.array()).all();
    }
  };
  /// Offsets a search may step by, with their lengths (m) and the grid-index difference.
  struct Step {
    Eigen::Vector3i offset;
    float length_m;
    std::int32_t index_delta = 0;  ///< offset . strides (the grid's dims never change)
  };
  /// One open-list entry: the open_key of (f, g) and the cell.
  struct OpenItem {
    std::uint64_t key;
    std::int32_t cell;
  };
  /// A cell's search state, together: its stamp and g are read for every neighbour.
  struct Scratch {
    std::uint32_t stamp = 0;  ///< 2 gen: open, 2 gen + 1: closed
    float g = 0.0f;
  };

  /// A* from start to goal over `steps`, entering a cell only if passable(index) or it is
  /// the goal; heuristic_cells(goal - cell) is a consistent lower bound in cells. Fills
  /// status, expansions, cells and the cell-to-cell length.
  template <class Passable, class Heuristic>
  VoxelPath search(std::int32_t start, std::int32_t goal, const CellBox& box,
                   const std::vector<Step>& steps, Passable&& passable,
                   Heuristic&& heuristic_cells);
  /// Whether some plane of the box across an axis that every step crosses one cell at a time,
  /// strictly between start and goal, holds no cell passable(index) admits: every path inside
  /// the box would have to enter that plane, so there is none (an exact proof of kNoPath).
  template <class Passable>
  [[nodiscard]] bool walled_off(const Eigen::Vector3i& start, const Eigen::Vector3i& goal,
                                const CellBox& box, const std::vector<Step>& steps,
                                Passable&& passable) const;
  [[nodiscard]] CellBox search_box(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  void next_generation();

  const InflatedViews& views_;
  VoxelSearchOptions options_;
  std::vector<Step> aerial_steps_;       ///< the 26 neighbours
  std::vector<Step> terrestrial_steps_;  ///< xy 8-neighbours x dz in [-step, step]
  // Per-cell scratch, valid where the stamp is this search's generation (no clearing per search).
  std::vector<Scratch> scratch_;
  std::vector<std::int32_t> parent_;
  std::vector<OpenItem> open_;  ///< the open list's storage, kept between searches
  std::uint32_t generation_ = 0;
};

}  // namespace tabv::algorithms
