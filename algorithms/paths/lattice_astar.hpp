#pragma once
// FUEL's pairwise path search (Zhou et al. 2021, the baseline of Supp. 8.1; FUEL's
// ViewNode::searchPath and its coarse Astar): the straight segment when it is free, else an
// A* over a coarse lattice anchored at the start (26 neighbours, each node and every grid cell
// along each step free in the aerial inflated view), reaching the goal once within one lattice
// step of it; a failed search reports a large fixed length, as FUEL does. FUEL's cost matrix
// is one such search between every pair of cluster viewpoints, so its cost grows with the
// square of the clusters (Supp. Fig. 11).
//
// Where FUEL stops a search after a wall-clock time (astar/max_search_time 1 ms), this one
// stops after a node-expansion budget: the same answer on any machine (issue 3).
// Not thread-safe: it keeps its scratch, and what it read of the map, between searches.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "algorithms/inflation/inflated_views.hpp"

namespace tabv::algorithms {

struct LatticeSearchOptions {
  double resolution_m = 0.4;       ///< FUEL ViewNode::searchPath: A* at 0.4 m
  /// FUEL's loop over decreasing resolutions holds 0.4 m alone; its second step is our
  /// choice: our doors (0.9 m, the aerial view inflated by 0.3 m) leave a corridor about
  /// 0.3 m wide, which a 0.4 m lattice misses about half the time. 0: no second search.
  double fine_resolution_m = 0.2;
  double heuristic_weight = 1.0e4;  ///< FUEL algorithm.xml astar/lambda_heu (best-first)
  /// Expansions before the search fails: FUEL's 1 ms budget at about 1 us per expansion.
  int max_expansions = 1000;
  double failure_length_m = 1000.0;  ///< FUEL's length when the search fails, m

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;

  template <class Visitor>
  void visit(Visitor&& v) {
    v("resolution_m", resolution_m, "FUEL ViewNode::searchPath's lattice step, m (FUEL: 0.4)");
    v("fine_resolution_m", fine_resolution_m,
      "second, finer lattice step after a failed search, m (chosen; 0: none)");
    v("heuristic_weight", heuristic_weight, "FUEL astar/lambda_heu (FUEL: 10000)");
    v("max_expansions", max_expansions,
      "expansions before a search fails (replaces FUEL's 1 ms astar/max_search_time)");
    v("failure_length_m", failure_length_m, "length of a failed search, m (FUEL: 1000)");
  }
};

struct LatticePath {
  bool found = false;     ///< false: length_m is failure_length_m
  bool straight = false;  ///< the straight segment was free
  double length_m = 0.0;
  int expansions = 0;
};

class LatticeAstar {
 public:
  /// `views` (and its grid) must outlive the searcher. Throws on bad options.
  explicit LatticeAstar(const InflatedViews& views, const LatticeSearchOptions& options = {});

  /// The straight segment, else the lattice at resolution_m, then at fine_resolution_m.
  [[nodiscard]] LatticePath search(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

  [[nodiscard]] const LatticeSearchOptions& options() const { return options_; }

 private:
  /// One A* over the lattice of step `res` anchored at a; expansions add to out.expansions.
  [[nodiscard]] bool lattice(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double res,
                             LatticePath& out);
  /// Whether the samples of the step from p to q (every grid cell's length; q itself is the
  /// node's own test, Lattice::Node::node_free) are aerially free.
  [[nodiscard]] bool between_free(const Eigen::Vector3d& p, const Eigen::Vector3d& q) const;

  /// One lattice (an anchor and a step) over the map's box, with what searches on it have
  /// read of the map: a node's own freeness and each of its 26 steps' (between_free). Both are
  /// functions of the map, the anchor and the step alone, so they stay valid for every search
  /// from the same anchor at the same step until the grid integrates another update
  /// (OccupancyGrid::update_count): FUEL's cost matrix and its refinement search from one
  /// viewpoint to many in a row. A reused test gives the value a fresh one would: the same
  /// searches, fewer map reads.
  struct Lattice {
    bool valid = false;
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
    std::uint64_t map_updates = 0;
    Eigen::Vector3i lo = Eigen::Vector3i::Zero(), hi = Eigen::Vector3i::Zero(),
                    dims = Eigen::Vector3i::Zero();
    /// One lattice node, packed so that a step reads one place in memory.
    struct Node {
      std::uint32_t stamp = 0;       ///< 2 gen open, 2 gen + 1 closed (this search's gen)
      float g = 0.0F;                ///< best cost so far, m (while stamp is this search's)
      std::uint32_t node_epoch = 0;  ///< node_free is valid while this is the epoch
      std::uint32_t edge_epoch = 0;  ///< edge_tested, edge_free are valid while this is it
      std::uint32_t edge_tested = 0;  ///< bit d: step d from this node tested
      std::uint32_t edge_free = 0;    ///< bit d: and found free
      std::uint8_t node_free = 0;
    };
    std::vector<Node> nodes;
    std::uint32_t generation = 0;  ///< of searches (no clearing per search)
    std::uint32_t epoch = 0;  ///< of map reads (reset with the lattice)
  };
  /// The lattice of step `res` (resolution_m or fine_resolution_m) anchored at a; reset when
  /// the map has changed or the anchor is another.
  Lattice& lattice_for(const Eigen::Vector3d& a, double res);

  const InflatedViews& views_;
  LatticeSearchOptions options_;
  Lattice lattices_[2];  ///< at resolution_m, at fine_resolution_m
  /// The open list's storage, kept between searches (a binary heap by std::push_heap and
  /// std::pop_heap: the moves std::priority_queue makes).
  struct OpenEntry {
    std::uint64_t f_bits, g_bits;
    std::int64_t i;
  };
  std::vector<OpenEntry> open_;
};

}  // namespace tabv::algorithms
