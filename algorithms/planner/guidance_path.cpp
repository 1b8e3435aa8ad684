#include "algorithms/planner/guidance_path.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {
namespace {

/// `warm` restricted to `groups`, with groups it lacks added where they cost least. `dirty`
/// receives the nodes whose edges differ from `warm`: the start, the neighbours of dropped
/// groups, inserted groups and their neighbours.
std::vector<int> order_from_warm_start(const GuidanceCosts& costs, const GuidanceStart& start,
                                       std::span<const int> groups, std::span<const int> warm,
                                       std::vector<int>& dirty) {
  std::vector<char> wanted(costs.n, 0);
  for (int g : groups) wanted[g] = 1;
  std::vector<int> order;
  order.reserve(groups.size());
  dirty.assign({kDirtyStart});
  bool dropped = false;
  for (int g : warm) {
    if (g < 0 || g >= costs.n || wanted[g] != 1) {
      dropped = true;
      continue;
    }
    if (dropped && !order.empty()) dirty.push_back(order.back());
    if (dropped || order.empty()) dirty.push_back(g);
    dropped = false;
    order.push_back(g);
    wanted[g] = 2;
  }
  if (dropped && !order.empty()) dirty.push_back(order.back());
  for (int g : groups) {
    if (wanted[g] != 1) continue;
    wanted[g] = 2;
    // Cheapest insertion of g between two consecutive nodes of start, order..., home.
    std::size_t best_at = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t at = 0; at <= order.size(); ++at) {
      const double before = at == 0 ? start.cost_to[g] : costs.at(order[at - 1], g);
      const double after = at == order.size() ? costs.home[g] : costs.at(g, order[at]);
      const double old = order.empty()        ? start.cost_home
                         : at == 0            ? start.cost_to[order[0]]
                         : at == order.size() ? costs.home[order[at - 1]]
                                              : costs.at(order[at - 1], order[at]);
      if (before + after - old < best) {
        best = before + after - old;
        best_at = at;
      }
    }
    order.insert(order.begin() + static_cast<std::ptrdiff_t>(best_at), g);
    dirty.push_back(g);
    if (best_at > 0) dirty.push_back(order[best_at - 1]);
    if (best_at + 1 < order.size()) dirty.push_back(order[best_at + 1]);
  }
  return order;
}

/// Double bridge on an open path: A B C D -> A C B D (three random cuts). `dirty` receives
/// the nodes at the three new junctions.
void double_bridge(std::vector<int>& order, std::mt19937_64& rng, std::vector<int>& dirty) {
  const int m = static_cast<int>(order.size());
  std::uniform_int_distribution<int> cut(1, m - 1);
  int c[3] = {cut(rng), cut(rng), cut(rng)};
  std::sort(c, c + 3);
  dirty.clear();
  if (c[0] == c[1] || c[1] == c[2]) return;
  std::rotate(order.begin() + c[0], order.begin() + c[1], order.begin() + c[2]);
  for (int j : {c[0], c[0] + (c[2] - c[1]), c[2]}) {
    if (j - 1 >= 0) dirty.push_back(order[j - 1]);
    if (j < m) dirty.push_back(order[j]);
  }
}

GuidancePath heuristic_path(const GuidanceCosts& costs, const GuidanceStart& start,
                            std::span<const int> groups, const GuidanceOptions& options,
                            std::span<const int> warm, const NeighbourLists* lists) {
  GuidancePath path;
  std::vector<int> dirty;
  if (warm.empty()) {
    path.order = nearest_neighbour_order(costs, start, groups);
  } else {
    path.order = order_from_warm_start(costs, start, groups, warm, dirty);
  }
  path.cost = improve_order(costs, start, path.order, lists, options, dirty);
  if (!warm.empty() || path.order.size() < 4) return path;
  std::mt19937_64 rng(options.kick_seed);
  for (int k = 0; k < options.kicks; ++k) {
    std::vector<int> trial = path.order;
    double_bridge(trial, rng, dirty);
    if (dirty.empty()) continue;
    const double c = improve_order(costs, start, trial, lists, options, dirty);
    if (c < path.cost - 1e-12 * std::max(1.0, path.cost)) {
      path.cost = c;
      path.order = std::move(trial);
    }
  }
  return path;
}

}  // namespace

void GuidanceOptions::validate() const {
  if (exact_max_groups < 0 || exact_max_groups > HeldKarpTable::kMaxGroups) {
    throw std::invalid_argument("guidance exact_max_groups must be in [0, " +
                                std::to_string(HeldKarpTable::kMaxGroups) + "], got " +
                                std::to_string(exact_max_groups));
  }
  if (neighbours < 1) {
    throw std::invalid_argument("guidance neighbours must be >= 1, got " +
                                std::to_string(neighbours));
  }
  if (kicks < 0) {
    throw std::invalid_argument("guidance kicks must be >= 0, got " + std::to_string(kicks));
  }
  if (max_passes < 1) {
    throw std::invalid_argument("guidance max_passes must be >= 1, got " +
                                std::to_string(max_passes));
  }
}

GuidancePath solve_guidance_path(const GuidanceCosts& costs, const GuidanceStart& start,
                                 std::span<const int> groups, const GuidanceOptions& options,
                                 std::span<const int> warm_start) {
  options.validate();
  costs.validate();
  if (static_cast<int>(groups.size()) <= options.exact_max_groups) {
    return HeldKarpTable(costs, groups).best_path(start, groups);
  }
  // Long paths: moves towards neighbour lists keep each pass linear in the path length.
  if (static_cast<int>(groups.size()) > 4 * options.neighbours) {
    const NeighbourLists lists = nearest_neighbours(costs, groups, options.neighbours);
    return heuristic_path(costs, start, groups, options, warm_start, &lists);
  }
  return heuristic_path(costs, start, groups, options, warm_start, nullptr);
}

GuidanceSolver::GuidanceSolver(GuidanceCosts costs, const GuidanceOptions& options)
    : costs_(std::move(costs)), options_(options) {
  options_.validate();
  costs_.validate();
  std::vector<int> all(costs_.n);
  std::iota(all.begin(), all.end(), 0);
  if (costs_.n <= options_.exact_max_groups) {
    table_.emplace(costs_, all);
  } else {
    lists_ = nearest_neighbours(costs_, all, options_.neighbours);
  }
}

GuidancePath GuidanceSolver::solve(const GuidanceStart& start, std::span<const int> groups,
                                   std::span<const int> warm_start) const {
  if (table_) return table_->best_path(start, groups);
  return heuristic_path(costs_, start, groups, options_, warm_start, &lists_);
}

}  // namespace tabv::algorithms
