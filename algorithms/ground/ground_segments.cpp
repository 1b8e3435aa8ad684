// GroundSegments: options, cell tests, the update's re-evaluation, and queries. The labelling
// (BFS growth, merges, splits) is in ground_labels.cpp.
#include "algorithms/ground/ground_segments.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {
namespace {

[[noreturn]] void bad(const std::string& field, double value, const std::string& need) {
  throw std::invalid_argument("GroundOptions." + field + " = " + std::to_string(value) +
                              ": must be " + need);
}

}  // namespace

void GroundOptions::validate() const {
  if (!(max_step_m >= 0.0)) bad("max_step_m", max_step_m, ">= 0");
  if (!(headroom_m >= 0.0)) bad("headroom_m", headroom_m, ">= 0");
  if (window_radius_cells < 1) bad("window_radius_cells", window_radius_cells, ">= 1");
  const int window = (2 * window_radius_cells + 1) * (2 * window_radius_cells + 1) - 1;
  if (min_similar_neighbours < 0 || min_similar_neighbours > window)
    bad("min_similar_neighbours", min_similar_neighbours,
        "in [0, " + std::to_string(window) + "] for the window");
  if (min_segment_cells < 1) bad("min_segment_cells", min_segment_cells, ">= 1");
  if (!(sensor_height_m >= 0.0)) bad("sensor_height_m", sensor_height_m, ">= 0");
  if (!(bridged_hole_m >= 0.0) || !std::isfinite(bridged_hole_m))
    bad("bridged_hole_m", bridged_hole_m, ">= 0 and finite");
}

GroundSegments::GroundSegments(const OccupancyGrid& grid, const GroundOptions& options)
    : grid_(grid), options_(options) {
  options_.validate();
  const double r = grid_.resolution();
  headroom_cells_ = std::max(1, static_cast<int>(std::ceil(options_.headroom_m / r - 1e-9)));
  // Whole cells: a step of k cells is within the limit for k <= max_step / r. Measured: two
  // tops at most max_step apart lie in layers at most ceil(max_step / r) apart.
  max_step_cells_ = options_.measured_step_heights
                        ? static_cast<int>(std::ceil(options_.max_step_m / r - 1e-9))
                        : static_cast<int>(std::floor(options_.max_step_m / r + 1e-9));
  const auto n = static_cast<std::size_t>(grid_.cell_count());
  bits_.assign(n, 0);
  label_.assign(n, -1);
  scratch_.assign(n, 0);
  if (options_.measured_step_heights) height_.assign(n, 0);
  for (std::int32_t i = 0; i < grid_.cell_count(); ++i)
    if (is_surface(i)) {
      bits_[i] |= kSurface;
      if (options_.measured_step_heights) height_[i] = measure_height(i);
    }
  std::vector<std::int32_t> added;
  for (std::int32_t i = 0; i < grid_.cell_count(); ++i)
    if (compute_consistent(i)) {
      bits_[i] |= kConsistent;
      added.push_back(i);
    }
  std::vector<int> touched;
  absorb(added, touched);
  GroundUpdate ignored;
  finish(touched, ignored);
}

bool GroundSegments::is_surface(std::int32_t index) const {
  if (grid_.state(index) != CellState::kFree) return false;
  const Eigen::Vector3i c = grid_.index_to_cell(index);
  if (c.z() == 0) return false;
  const std::int32_t sz = grid_.stride(2);
  if (grid_.state(index - sz) != CellState::kOccupied && !bridged(c)) return false;
  const int top = std::min(grid_.dims().z() - 1, c.z() + headroom_cells_ - 1);
  for (int z = c.z() + 1; z <= top; ++z)
    if (grid_.state(index + (z - c.z()) * sz) == CellState::kOccupied) return false;
  return true;
}

// A one-cell hole in a floor: rays that graze a floor clear some of its cells (OctoMap's
// free-space carving up to the cell before each hit), most where the floor lies on a voxel
// boundary. The wheels (0.1 m radius, 0.3 m apart) roll over a gap of one voxel, so a free cell
// whose own floor cell is known free but with at least kBridgeNeighbours of its 8 xy neighbours
// standing on occupied cells at the same height counts as standing too. A straight edge of a
// real drop gives its outside cells 3 such neighbours, a corner 1: edges stay edges.
bool GroundSegments::bridged(const Eigen::Vector3i& c) const {
  constexpr int kBridgeNeighbours = 7;
  if (grid_.state(grid_.cell_to_index(c - Eigen::Vector3i(0, 0, 1))) != CellState::kFree) return false;
  int standing = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      if (dx == 0 && dy == 0) continue;
      const Eigen::Vector3i n(c.x() + dx, c.y() + dy, c.z() - 1);
      if (grid_.contains_cell(n) && grid_.state(grid_.cell_to_index(n)) == CellState::kOccupied) ++standing;
    }
  return standing >= kBridgeNeighbours;
}

// What the surface cell stands on: the top of the occupied cell below as the scans' hit points
// measured it; for a bridged hole the highest of its standing neighbours' measured tops. Where
// none was measured, the cell's bottom face (the whole-cell height): code kTopSteps + 1.
std::uint8_t GroundSegments::measure_height(std::int32_t index) const {
  constexpr auto kWholeCell = static_cast<std::uint8_t>(OccupancyGrid::kTopSteps + 1);
  const std::int32_t below = index - grid_.stride(2);
  if (grid_.state(below) == CellState::kOccupied) {
    const std::uint8_t code = grid_.hit_top_code(below);
    return code != 0 ? code : kWholeCell;
  }
  const Eigen::Vector3i c = grid_.index_to_cell(below);
  std::uint8_t best = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const Eigen::Vector3i n(c.x() + dx, c.y() + dy, c.z());
      if ((dx == 0 && dy == 0) || !grid_.contains_cell(n)) continue;
      const std::int32_t ni = grid_.cell_to_index(n);
      if (grid_.state(ni) == CellState::kOccupied) best = std::max(best, grid_.hit_top_code(ni));
    }
  return best != 0 ? best : kWholeCell;
}

bool GroundSegments::within_step(std::int32_t a, std::uint8_t qa, std::int32_t b,
                                 std::uint8_t qb) const {
  if (!options_.measured_step_heights || qa == 0 || qb == 0) return true;
  // Heights in 1/kTopSteps of a cell, from each cell's layer and its code (file comment).
  constexpr int k = OccupancyGrid::kTopSteps;
  const int sz = grid_.stride(2);
  const long ha = long{a / sz} * k + qa, hb = long{b / sz} * k + qb;
  return std::abs(ha - hb) <= options_.max_step_m / grid_.resolution() * k + 1e-6;
}

bool GroundSegments::compute_consistent(std::int32_t index) const {
  if (!(bits_[index] & kSurface)) return false;
  const Eigen::Vector3i c = grid_.index_to_cell(index);
  const int w = options_.window_radius_cells;
  int similar = 0;
  for (int dy = -w; dy <= w; ++dy)
    for (int dx = -w; dx <= w; ++dx) {
      if (dx == 0 && dy == 0) continue;
      for (int dz = -max_step_cells_; dz <= max_step_cells_; ++dz) {
        const Eigen::Vector3i n(c.x() + dx, c.y() + dy, c.z() + dz);
        if (!grid_.contains_cell(n)) continue;
        const std::int32_t ni = grid_.cell_to_index(n);
        if ((bits_[ni] & kSurface) && step_ok(index, ni)) {
          ++similar;
          break;  // one per column of the window
        }
      }
    }
  return similar >= options_.min_similar_neighbours;
}

bool GroundSegments::ground_connected(std::int32_t a, std::int32_t b) const {
  const Eigen::Vector3i d = grid_.index_to_cell(a) - grid_.index_to_cell(b);
  return std::abs(d.x()) <= 1 && std::abs(d.y()) <= 1 && (d.x() != 0 || d.y() != 0) &&
         std::abs(d.z()) <= max_step_cells_ && step_ok(a, b);
}

GroundUpdate GroundSegments::update(const MapUpdate& map_update) {
  GroundUpdate result;
  const bool measured = options_.measured_step_heights;
  if (map_update.empty() && (!measured || map_update.raised_tops.empty())) return result;
  auto queue = [&](const Eigen::Vector3i& n, std::vector<std::int32_t>& out) {
    if (!grid_.contains_cell(n)) return;
    const std::int32_t i = grid_.cell_to_index(n);
    if (scratch_[i] & kQueued) return;
    scratch_[i] |= kQueued;
    out.push_back(i);
  };
  auto unqueue = [&](const std::vector<std::int32_t>& cells) {
    for (const std::int32_t i : cells) scratch_[i] &= static_cast<std::uint8_t>(~kQueued);
  };
  // 1) Surface status reads the cell, the cell below and headroom - 1 cells above: a changed
  //    cell can change the status of itself, the cell above and headroom - 1 cells below.
  //    A raised top changes the measured height of the same cells (measure_height).
  std::vector<std::int32_t> candidates;
  const auto queue_around = [&](std::int32_t changed) {
    const Eigen::Vector3i c = grid_.index_to_cell(changed);
    for (int dz = -(headroom_cells_ - 1); dz <= 1; ++dz)
      queue(c + Eigen::Vector3i(0, 0, dz), candidates);
    // bridged() reads the floor cells of the xy neighbours.
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx != 0 || dy != 0) queue(c + Eigen::Vector3i(dx, dy, 1), candidates);
  };
  for (const std::int32_t changed : map_update.changed) queue_around(changed);
  if (measured)
    for (const std::int32_t raised : map_update.raised_tops) queue_around(raised);
  unqueue(candidates);
  std::vector<std::int32_t> surface_changed;
  std::vector<std::pair<std::int32_t, std::uint8_t>> height_changed;  // cell, its old height
  for (const std::int32_t i : candidates) {
    const bool now = is_surface(i);
    if (now == ((bits_[i] & kSurface) != 0)) {
      if (!now || !measured) continue;
      const std::uint8_t q = measure_height(i);
      if (q == height_[i]) continue;
      height_changed.emplace_back(i, height_[i]);
      height_[i] = q;
      continue;
    }
    bits_[i] ^= kSurface;
    if (measured) height_[i] = now ? measure_height(i) : 0;
    surface_changed.push_back(i);
  }
  // 2) Consistency reads the surface bits of the cell's window at heights +- step.
  candidates.clear();
  const int w = options_.window_radius_cells;
  const auto queue_window = [&](std::int32_t s) {
    const Eigen::Vector3i c = grid_.index_to_cell(s);
    for (int dz = -max_step_cells_; dz <= max_step_cells_; ++dz)
      for (int dy = -w; dy <= w; ++dy)
        for (int dx = -w; dx <= w; ++dx) queue(c + Eigen::Vector3i(dx, dy, dz), candidates);
  };
  for (const std::int32_t s : surface_changed) queue_window(s);
  for (const auto& [s, old] : height_changed) queue_window(s);
  unqueue(candidates);
  std::vector<std::int32_t> added, lost;
  for (const std::int32_t i : candidates) {
    const bool now = compute_consistent(i);
    if (now == ((bits_[i] & kConsistent) != 0)) continue;
    bits_[i] ^= kConsistent;
    if (now) {
      added.push_back(i);
    } else if (label_[i] >= 0) {
      lost.push_back(i);
    }
  }
  // 3) Labels: unlabel the lost cells, re-grow segments they may have split, absorb new cells.
  std::vector<std::pair<int, std::int32_t>> lost_by_segment;
  for (const std::int32_t i : lost) {
    lost_by_segment.emplace_back(label_[i], i);
    relabel(i, -1);
  }
  std::sort(lost_by_segment.begin(), lost_by_segment.end());
  std::vector<int> touched;
  std::vector<std::int32_t> group;
  for (std::size_t k = 0; k < lost_by_segment.size();) {
    const int id = lost_by_segment[k].first;
    group.clear();
    for (; k < lost_by_segment.size() && lost_by_segment[k].first == id; ++k)
      group.push_back(lost_by_segment[k].second);
    if (still_connected(id, group))
      touched.push_back(id);
    else
      regrow(id, touched);
  }
  absorb(added, touched);
  // 4) Cells whose height changed but stayed ground-consistent: their connections.
  if (!height_changed.empty()) reconnect(height_changed, touched);
  finish(touched, result);
  return result;
}

double GroundSegments::step_height(std::int32_t index) const {
  if (!options_.measured_step_heights || height_[index] == 0) return surface_height(index);
  return surface_height(index) +
         grid_.resolution() * ((height_[index] - 1) / double(OccupancyGrid::kTopSteps) - 1.0);
}

double GroundSegments::surface_height(std::int32_t index) const {
  return grid_.index_to_coord(index).z() - 0.5 * grid_.resolution();
}

Eigen::Vector3d GroundSegments::sensor_position(std::int32_t index) const {
  Eigen::Vector3d p = grid_.index_to_coord(index);
  p.z() = surface_height(index) + options_.sensor_height_m;
  return p;
}

const GroundEsdf& GroundSegments::esdf(int id) const {
  static const GroundEsdf kEmpty;
  const GroundSegment* s = segment(id);
  if (s == nullptr || !s->valid) return kEmpty;
  if (esdf_.size() < segments_.size()) {
    esdf_.resize(segments_.size());
    esdf_fresh_.resize(segments_.size(), 0);
  }
  if (!esdf_fresh_[id]) {
    std::vector<Eigen::Vector2i> footprint;
    footprint.reserve(s->cells.size());
    for (const std::int32_t i : s->cells) {
      const Eigen::Vector3i c = grid_.index_to_cell(i);
      footprint.emplace_back(c.x(), c.y());
    }
    esdf_[id] = GroundEsdf(
        footprint, grid_.resolution(),
        static_cast<int>(std::floor(options_.bridged_hole_m / grid_.resolution() + 1e-9)));
    esdf_fresh_[id] = 1;
  }
  return esdf_[id];
}

double GroundSegments::edge_distance(std::int32_t index) const {
  const int id = segment_id(index);
  if (id < 0) return -1.0;
  const Eigen::Vector3i c = grid_.index_to_cell(index);
  return esdf(id).distance({c.x(), c.y()});
}

std::optional<std::int32_t> GroundSegments::ground_cell_below(const Eigen::Vector3d& p) const {
  return ground_cell_below(p, options_.sensor_height_m + grid_.resolution());
}

std::optional<std::int32_t> GroundSegments::ground_cell_below(const Eigen::Vector3d& p,
                                                              double max_drop_m) const {
  const auto start = grid_.coord_to_index(p);
  if (!start) return std::nullopt;
  const Eigen::Vector3i c = grid_.index_to_cell(*start);
  const double bottom = p.z() - max_drop_m;
  for (int z = c.z(); z >= 0; --z) {
    const std::int32_t i = grid_.cell_to_index({c.x(), c.y(), z});
    if (grid_.index_to_coord(i).z() + 0.5 * grid_.resolution() < bottom) break;  // cell top
    if (is_ground(i)) return i;
  }
  return std::nullopt;
}

const GroundSegment* GroundSegments::segment(int id) const {
  if (id < 0 || id >= static_cast<int>(segments_.size()) || segments_[id].cells.empty())
    return nullptr;
  return &segments_[id];
}

std::vector<int> GroundSegments::valid_segment_ids() const {
  std::vector<int> ids;
  for (const auto& s : segments_)
    if (s.valid && !s.cells.empty()) ids.push_back(s.id);
  return ids;
}

std::int64_t GroundSegments::ground_cell_count() const {
  std::int64_t n = 0;
  for (const auto& s : segments_)
    if (s.valid) n += static_cast<std::int64_t>(s.cells.size());
  return n;
}

}  // namespace tabv::algorithms
