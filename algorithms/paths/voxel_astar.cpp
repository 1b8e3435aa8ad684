#include "algorithms/paths/voxel_astar.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include "algorithms/paths/octile.hpp"
#include "algorithms/paths/open_key.hpp"

namespace tabv::algorithms {

const char* to_string(SearchStatus s) {
  switch (s) {
    case SearchStatus::kFound:
      return "found";
    case SearchStatus::kNoPath:
      return "no_path";
    case SearchStatus::kBudgetExhausted:
      return "budget_exhausted";
    case SearchStatus::kBadEndpoint:
      return "bad_endpoint";
    case SearchStatus::kDifferentSegments:
      return "different_segments";
  }
  return "?";
}

void VoxelSearchOptions::validate() const {
  if (max_expansions < 1)
    throw std::invalid_argument(
        "VoxelSearchOptions.max_expansions = " + std::to_string(max_expansions) + ": must be >= 1");
  if (!(box_margin_m >= 0.0))
    throw std::invalid_argument(
        "VoxelSearchOptions.box_margin_m = " + std::to_string(box_margin_m) + ": must be >= 0");
  if (!(terrestrial_max_drop_m >= 0.0))
    throw std::invalid_argument("VoxelSearchOptions.terrestrial_max_drop_m = " +
                                std::to_string(terrestrial_max_drop_m) + ": must be >= 0");
}

VoxelAstar::VoxelAstar(const InflatedViews& views, const VoxelSearchOptions& options)
    : views_(views), options_(options) {
  options_.validate();
  const OccupancyGrid& grid = views_.grid();
  const double res = grid.resolution();
  const int step = views_.ground().max_step_cells();
  const auto delta = [&grid](int dx, int dy, int dz) {
    return dx * grid.stride(0) + dy * grid.stride(1) + dz * grid.stride(2);
  };
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx != 0 || dy != 0 || dz != 0)
          aerial_steps_.push_back(
              {{dx, dy, dz},
               static_cast<float>(res * std::sqrt(double(dx * dx + dy * dy + dz * dz))),
               delta(dx, dy, dz)});
  for (int dz = -step; dz <= step; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx != 0 || dy != 0)
          terrestrial_steps_.push_back(
              {{dx, dy, dz},
               static_cast<float>(res * std::sqrt(double(dx * dx + dy * dy + dz * dz))),
               delta(dx, dy, dz)});
}

void VoxelAstar::next_generation() {
  if (scratch_.empty()) {
    const auto n = static_cast<std::size_t>(views_.grid().cell_count());
    scratch_.assign(n, Scratch{});
    parent_.assign(n, -1);
  }
  if (generation_ >= std::numeric_limits<std::uint32_t>::max() / 2 - 1) {
    std::fill(scratch_.begin(), scratch_.end(), Scratch{});
    generation_ = 0;
  }
  ++generation_;
}

VoxelAstar::CellBox VoxelAstar::search_box(const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b) const {
  const OccupancyGrid& grid = views_.grid();
  const double res = grid.resolution();
  const Eigen::Vector3d origin = grid.index_to_coord(0);
  const Eigen::Vector3d lo = a.cwiseMin(b) - Eigen::Vector3d::Constant(options_.box_margin_m);
  const Eigen::Vector3d hi = a.cwiseMax(b) + Eigen::Vector3d::Constant(options_.box_margin_m);
  CellBox box;
  for (int i = 0; i < 3; ++i) {
    box.lo[i] = std::max(0, static_cast<int>(std::floor((lo[i] - origin[i]) / res + 0.5)));
    box.hi[i] =
        std::min(grid.dims()[i] - 1, static_cast<int>(std::floor((hi[i] - origin[i]) / res + 0.5)));
  }
  return box;
}

namespace {

/// Shortest 26-connected path length between cells offset by d, in cells: the exact optimum
/// in free space, hence a consistent A* heuristic for the aerial moves (and for terrestrial
/// moves when steps are at most one cell, a subset of them).
float octile_3d(const Eigen::Vector3i& d) {
  return static_cast<float>(octile_distance(d.cast<double>()));
}

/// A lower bound for terrestrial moves with steps over one cell: the xy 8-connected optimum
/// (each move's xy part is an 8-connected move no longer than it) or the straight line.
float terrestrial_bound(const Eigen::Vector3i& d) {
  const int a = std::max(std::abs(d.x()), std::abs(d.y()));
  const int b = std::min(std::abs(d.x()), std::abs(d.y()));
  const double xy = b * std::sqrt(2.0) + (a - b);
  return static_cast<float>(std::max(xy, d.cast<double>().norm()));
}

}  // namespace

template <class Passable>
bool VoxelAstar::walled_off(const Eigen::Vector3i& start, const Eigen::Vector3i& goal,
                            const CellBox& box, const std::vector<Step>& steps,
                            Passable&& passable) const {
  const OccupancyGrid& grid = views_.grid();
  for (int k = 0; k < 3; ++k) {
    // Only an axis every step crosses one cell at a time: no path can jump over a plane of it.
    if (std::any_of(steps.begin(), steps.end(),
                    [k](const Step& s) { return std::abs(s.offset[k]) > 1; }))
      continue;
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const std::int32_t si = grid.stride(i), sj = grid.stride(j);
    for (int c = std::min(start[k], goal[k]) + 1; c < std::max(start[k], goal[k]); ++c) {
      Eigen::Vector3i corner;
      corner[k] = c;
      corner[i] = box.lo[i];
      corner[j] = box.lo[j];
      const std::int32_t base = grid.cell_to_index(corner);
      bool open = false;
      for (int b = 0; b <= box.hi[j] - box.lo[j] && !open; ++b)
        for (int a = 0; a <= box.hi[i] - box.lo[i]; ++a)
          if (passable(base + a * si + b * sj)) {
            open = true;
            break;
          }
      if (!open) return true;
    }
  }
  return false;
}

template <class Passable, class Heuristic>
VoxelPath VoxelAstar::search(std::int32_t start, std::int32_t goal, const CellBox& box,
                             const std::vector<Step>& steps, Passable&& passable,
                             Heuristic&& heuristic_cells) {
  const OccupancyGrid& grid = views_.grid();
  VoxelPath path;
  // A plane across the box with no enterable cell between the ends: the search below would
  // exhaust the box (or its budget) without a path. Proving it here costs at most one scan of
  // each plane, against up to max_expansions expansions of 26 neighbours each.
  if (walled_off(grid.index_to_cell(start), grid.index_to_cell(goal), box, steps, passable)) {
    path.status = SearchStatus::kNoPath;
    return path;
  }
  next_generation();
  const std::uint32_t open_mark = 2 * generation_, closed_mark = 2 * generation_ + 1;
  const Eigen::Vector3i goal_c = grid.index_to_cell(goal);
  const auto res = static_cast<float>(grid.resolution());
  auto h = [&](const Eigen::Vector3i& c) { return res * heuristic_cells(goal_c - c); };
  // The steps reach at most this far from a cell along each axis: a cell at least that far
  // inside the box has every neighbour inside it.
  Eigen::Vector3i reach = Eigen::Vector3i::Zero();
  for (const Step& s : steps) reach = reach.cwiseMax(s.offset.cwiseAbs());
  const Eigen::Vector3i inner_lo = box.lo + reach, inner_hi = box.hi - reach;

  // Min-heap on f; among equal f the larger g first (deeper nodes: fewer ties expanded), as one
  // integer key (open_key.hpp). std::push_heap / pop_heap with this order on a vector kept
  // between searches: the moves of std::priority_queue (which is those two calls on its
  // container), without its allocations.
  const auto later = [](const OpenItem& a, const OpenItem& b) { return a.key > b.key; };
  std::vector<OpenItem>& open = open_;
  open.clear();
  auto push = [&](float f, float g, std::int32_t cell) {
    open.push_back({open_key(f, g), cell});
    std::push_heap(open.begin(), open.end(), later);
  };
  scratch_[start] = {open_mark, 0.0f};
  parent_[start] = -1;
  push(h(grid.index_to_cell(start)), 0.0f, start);
  while (!open.empty()) {
    const std::int32_t u = open.front().cell;
    std::pop_heap(open.begin(), open.end(), later);
    open.pop_back();
    if (scratch_[u].stamp == closed_mark) continue;
    if (u == goal) {
      path.status = SearchStatus::kFound;
      path.length_m = scratch_[u].g;
      for (std::int32_t v = u; v >= 0; v = parent_[v]) path.cells.push_back(v);
      std::reverse(path.cells.begin(), path.cells.end());
      return path;
    }
    if (path.expansions >= options_.max_expansions) {
      path.status = SearchStatus::kBudgetExhausted;
      return path;
    }
    ++path.expansions;
    scratch_[u].stamp = closed_mark;
    const Eigen::Vector3i c = grid.index_to_cell(u);
    const float gu = scratch_[u].g;
    const bool inner = (c.array() >= inner_lo.array()).all() && (c.array() <= inner_hi.array()).all();
    for (const Step& s : steps) {
      if (!inner && !box.contains(c + s.offset)) continue;
      const std::int32_t v = u + s.index_delta;
      Scratch& sv = scratch_[v];
      if (sv.stamp == closed_mark) continue;
      const float nd = gu + s.length_m;
      if (sv.stamp == open_mark && nd >= sv.g) continue;
      if (v != goal && !passable(v)) continue;
      sv = {open_mark, nd};
      parent_[v] = u;
      push(nd + h(c + s.offset), nd, v);
    }
  }
  path.status = SearchStatus::kNoPath;
  return path;
}

VoxelPath VoxelAstar::aerial(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const OccupancyGrid& grid = views_.grid();
  const auto start = grid.coord_to_index(a);
  const auto goal = grid.coord_to_index(b);
  VoxelPath path;
  if (!start || !goal || grid.state(*start) != CellState::kFree ||
      grid.state(*goal) != CellState::kFree) {
    path.status = SearchStatus::kBadEndpoint;
    return path;
  }
  if (*start == *goal) {
    path.status = SearchStatus::kFound;
    path.length_m = (a - b).norm();
    path.cells = {*start};
    return path;
  }
  path = search(
      *start, *goal, search_box(a, b), aerial_steps_,
      [this](std::int32_t i) { return views_.aerial_free(i); }, octile_3d);
  if (path.status == SearchStatus::kFound)
    path.length_m +=
        (a - grid.index_to_coord(*start)).norm() + (grid.index_to_coord(*goal) - b).norm();
  return path;
}

VoxelPath VoxelAstar::terrestrial(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const GroundSegments& ground = views_.ground();
  const auto start = ground.ground_cell_below(a, options_.terrestrial_max_drop_m);
  const auto goal = ground.ground_cell_below(b, options_.terrestrial_max_drop_m);
  VoxelPath path;
  if (!start || !goal) {
    path.status = SearchStatus::kBadEndpoint;
    return path;
  }
  if (ground.segment_id(*start) != ground.segment_id(*goal)) {
    path.status = SearchStatus::kDifferentSegments;
    return path;
  }
  const Eigen::Vector3d ps = ground.sensor_position(*start), pg = ground.sensor_position(*goal);
  if (*start == *goal) {
    path.status = SearchStatus::kFound;
    path.length_m = (a - ps).norm() + (pg - b).norm();
    path.cells = {*start};
    return path;
  }
  const OccupancyGrid& grid = views_.grid();
  // Within the ends' segment: with measured step heights, two segments may touch across a
  // step too high to roll (with whole cells, neighbouring ground cells share a segment).
  const int segment = ground.segment_id(*start);
  const auto passable = [this, &ground, segment](std::int32_t i) {
    return views_.traversable(i) && ground.segment_id(i) == segment;
  };
  const CellBox box = search_box(grid.index_to_coord(*start), grid.index_to_coord(*goal));
  path = ground.max_step_cells() <= 1
             ? search(*start, *goal, box, terrestrial_steps_, passable, octile_3d)
             : search(*start, *goal, box, terrestrial_steps_, passable, terrestrial_bound);
  if (path.status == SearchStatus::kFound) path.length_m += (a - ps).norm() + (pg - b).norm();
  return path;
}

}  // namespace tabv::algorithms
