#include "algorithms/frontier/frontier_finder.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "algorithms/frontier/cluster_geometry.hpp"
#include "algorithms/frontier/sort_indices.hpp"

namespace tabv::algorithms {
namespace {

void validate(const FrontierOptions& o) {
  if (o.min_cluster_cells < 1)
    throw std::invalid_argument("FrontierOptions.min_cluster_cells = " +
                                std::to_string(o.min_cluster_cells) + " must be >= 1");
  if (o.down_sample < 1)
    throw std::invalid_argument("FrontierOptions.down_sample = " + std::to_string(o.down_sample) +
                                " must be >= 1");
  if (!(o.max_cluster_radius_xy_m > 0.0))
    throw std::invalid_argument("FrontierOptions.max_cluster_radius_xy_m = " +
                                std::to_string(o.max_cluster_radius_xy_m) + " must be positive");
}

}  // namespace

FrontierFinder::FrontierFinder(const OccupancyGrid& grid, const FrontierOptions& options)
    : grid_(grid), options_((validate(options), options)) {
  const auto n = static_cast<std::size_t>(grid.cell_count());
  int k = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx != 0 || dy != 0 || dz != 0)
          neighbour_offsets_[k++] = dx * grid.stride(0) + dy * grid.stride(1) + dz * grid.stride(2);
  label_.assign(n, kNotFrontier);
  visited_mark_.assign(n, 0);
  previous_track_.assign(n, -1);
  std::vector<std::int32_t> seeds;
  Eigen::Vector3i cell;
  for (cell.z() = 0; cell.z() < grid.dims().z(); ++cell.z()) {
    for (cell.y() = 0; cell.y() < grid.dims().y(); ++cell.y()) {
      for (cell.x() = 0; cell.x() < grid.dims().x(); ++cell.x()) {
        const std::int32_t i = grid.cell_to_index(cell);
        if (compute_frontier(i, cell)) {
          label_[i] = kUngrouped;
          ++frontier_count_;
          seeds.push_back(i);
        }
      }
    }
  }
  FrontierUpdate ignored;
  regrow(seeds, ignored);
  assign_tracks();
}

bool FrontierFinder::compute_frontier(std::int32_t index, const Eigen::Vector3i& cell) const {
  if (grid_.state(index) != CellState::kFree) return false;
  const Eigen::Vector3i& dims = grid_.dims();
  for (int axis = 0; axis < 3; ++axis) {
    const std::int32_t stride = grid_.stride(axis);
    if (cell[axis] > 0 && grid_.state(index - stride) == CellState::kUnknown) return true;
    if (cell[axis] + 1 < dims[axis] && grid_.state(index + stride) == CellState::kUnknown)
      return true;
  }
  return false;
}

FrontierUpdate FrontierFinder::update(const MapUpdate& map_update) {
  FrontierUpdate result;
  if (map_update.changed.empty()) return result;

  // 1. Frontier status of the changed cells and, where a cell stopped being unknown, of its
  //    6-neighbours (a free <-> occupied change leaves the neighbours' status alone). Each
  //    cell is evaluated once. A region with a cell that stopped being frontier dies.
  std::vector<std::int32_t> gained;
  std::vector<int> dead;
  auto recompute = [&](std::int32_t i, const Eigen::Vector3i& cell) {
    if (visited_mark_[i]) return;
    visited_mark_[i] = 1;
    visited_.push_back(i);
    const bool was = label_[i] != kNotFrontier;
    const bool now = compute_frontier(i, cell);
    if (now == was) return;
    if (now) {
      label_[i] = kUngrouped;
      ++frontier_count_;
      gained.push_back(i);
    } else {
      if (label_[i] >= 0) dead.push_back(label_[i]);
      label_[i] = kNotFrontier;
      --frontier_count_;
    }
  };
  const bool know_previous = map_update.previous.size() == map_update.changed.size();
  const Eigen::Vector3i& dims = grid_.dims();
  for (std::size_t k = 0; k < map_update.changed.size(); ++k) {
    const std::int32_t c = map_update.changed[k];
    const Eigen::Vector3i cell = grid_.index_to_cell(c);
    recompute(c, cell);
    if (know_previous && map_update.previous[k] != CellState::kUnknown) continue;
    for (int axis = 0; axis < 3; ++axis) {
      const std::int32_t stride = grid_.stride(axis);
      Eigen::Vector3i n = cell;
      if (cell[axis] > 0) {
        n[axis] = cell[axis] - 1;
        recompute(c - stride, n);
      }
      if (cell[axis] + 1 < dims[axis]) {
        n[axis] = cell[axis] + 1;
        recompute(c + stride, n);
      }
    }
  }
  for (const std::int32_t i : visited_) visited_mark_[i] = 0;
  visited_.clear();

  // 2. Dissolve the dead regions (any cell changed or stopped being frontier; a frontier cell
  //    whose state changed stops being one, as it was free).
  std::sort(dead.begin(), dead.end());
  dead.erase(std::unique(dead.begin(), dead.end()), dead.end());
  std::vector<std::int32_t> seeds = std::move(gained);
  for (const int slot : dead) dissolve(slot, &seeds, &result);
  std::sort(result.removed.begin(), result.removed.end(),
            [](const FrontierCluster& a, const FrontierCluster& b) { return a.id < b.id; });
  std::erase_if(clusters_, [&](const FrontierCluster& c) {
    return std::binary_search(
        result.removed.begin(), result.removed.end(), c,
        [](const FrontierCluster& a, const FrontierCluster& b) { return a.id < b.id; });
  });

  // 3. Regrow over the remaining cells of dissolved regions and the new frontier cells, then
  //    give each new cluster the track it continues.
  regrow(seeds, result);
  assign_tracks();
  for (const std::int32_t c : tracked_cells_) previous_track_[c] = -1;
  tracked_cells_.clear();
  return result;
}

void FrontierFinder::assign_tracks() {
  // The largest share first (ties to the smaller id): each previous track goes to one successor.
  std::sort(claims_.begin(), claims_.end(), [](const TrackClaim& a, const TrackClaim& b) {
    return a.shared != b.shared ? a.shared > b.shared : a.id < b.id;
  });
  std::vector<int> taken;
  for (const TrackClaim& claim : claims_) {
    auto it = std::lower_bound(clusters_.begin(), clusters_.end(), claim.id,
                               [](const FrontierCluster& c, int id) { return c.id < id; });
    if (it == clusters_.end() || it->id != claim.id) continue;  // dissolved again meanwhile
    const bool free_track =
        claim.track >= 0 && std::find(taken.begin(), taken.end(), claim.track) == taken.end();
    it->track = free_track ? claim.track : claim.id;
    if (free_track) taken.push_back(claim.track);
  }
  claims_.clear();
}

int FrontierFinder::allocate_region() {
  if (!free_slots_.empty()) {
    const int slot = free_slots_.back();
    free_slots_.pop_back();
    return slot;
  }
  regions_.emplace_back();
  return static_cast<int>(regions_.size()) - 1;
}

void FrontierFinder::dissolve(int slot, std::vector<std::int32_t>* seeds, FrontierUpdate* result) {
  Region& region = regions_[slot];
  if (!region.alive) return;
  auto release = [&](const std::vector<std::int32_t>& cells) {
    for (const std::int32_t c : cells) {
      if (label_[c] == kNotFrontier) continue;  // lost this update
      label_[c] = kUngrouped;
      if (seeds != nullptr) seeds->push_back(c);
    }
  };
  if (region.cluster_id >= 0) {
    const auto it = std::lower_bound(clusters_.begin(), clusters_.end(), region.cluster_id,
                                     [](const FrontierCluster& c, int id) { return c.id < id; });
    if (it == clusters_.end() || it->id != region.cluster_id)
      throw std::logic_error("FrontierFinder: region without its cluster " +
                             std::to_string(region.cluster_id));
    if (result == nullptr)
      throw std::logic_error("FrontierFinder: dissolving a cluster without a result");
    release(it->cells);
    for (const std::int32_t c : it->cells) {
      if (label_[c] == kNotFrontier) continue;
      previous_track_[c] = it->track;
      tracked_cells_.push_back(c);
    }
    FrontierCluster removed = std::move(*it);  // *it keeps its id: clusters_ stays sorted
    result->removed.push_back(std::move(removed));
  } else {
    release(region.cells);
  }
  region.alive = false;
  region.cluster_id = -1;
  region.cells.clear();
  free_slots_.push_back(slot);
}

void FrontierFinder::regrow(std::vector<std::int32_t>& seeds, FrontierUpdate& result) {
  sort_indices(seeds);
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  for (const std::int32_t s : seeds)
    if (label_[s] == kUngrouped) grow(s, result);
}

void FrontierFinder::grow(std::int32_t seed, FrontierUpdate& result) {
  const int slot = allocate_region();
  queue_.clear();
  queue_.push_back(seed);
  label_[seed] = slot;
  std::int32_t* const label = label_.data();
  auto visit = [&](std::int32_t ni) {
    const std::int32_t l = label[ni];
    if (l == kNotFrontier || l == slot) return;
    if (l == kUngrouped) {
      label[ni] = slot;
      queue_.push_back(ni);
    } else if (regions_[l].cluster_id < 0) {
      // A small region touching new frontier cells joins them.
      std::vector<std::int32_t> absorbed = std::move(regions_[l].cells);
      regions_[l].cells.clear();
      dissolve(l, nullptr, nullptr);  // frees the slot (no cells left to release)
      for (const std::int32_t x : absorbed) {
        label[x] = slot;
        queue_.push_back(x);
      }
    }
  };
  const Eigen::Vector3i last = grid_.dims() - Eigen::Vector3i::Ones();
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const std::int32_t c = queue_[head];
    const Eigen::Vector3i cell = grid_.index_to_cell(c);
    if ((cell.array() > 0).all() && (cell.array() < last.array()).all()) {
      for (const std::int32_t offset : neighbour_offsets_) visit(c + offset);  // interior
      continue;
    }
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const Eigen::Vector3i n = cell + Eigen::Vector3i(dx, dy, dz);
          if ((dx != 0 || dy != 0 || dz != 0) && grid_.contains_cell(n))
            visit(grid_.cell_to_index(n));
        }
      }
    }
  }
  result.grown_cells += static_cast<std::int32_t>(queue_.size());

  std::vector<std::int32_t> cells = queue_;
  sort_indices(cells);
  if (static_cast<int>(cells.size()) < options_.min_cluster_cells) {
    Region& region = regions_[slot];
    region.cells = std::move(cells);
    region.cluster_id = -1;
    region.alive = true;
    return;
  }
  std::vector<FrontierCluster> pieces = split_cluster_xy(grid_, std::move(cells), options_);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const int s = k == 0 ? slot : allocate_region();
    for (const std::int32_t c : pieces[k].cells) label_[c] = s;
    Region& region = regions_[s];
    region.cells.clear();  // a cluster's cells live in the cluster
    region.cluster_id = next_id_++;
    region.alive = true;
    pieces[k].id = region.cluster_id;
    pieces[k].track = pieces[k].id;  // until assign_tracks() finds what it continues
    // The previous track most of its cells carried (ties to the smaller track).
    std::vector<std::pair<int, std::int32_t>> shares;
    for (const std::int32_t c : pieces[k].cells) {
      const int t = previous_track_[c];
      if (t < 0) continue;
      auto at = std::find_if(shares.begin(), shares.end(),
                             [t](const auto& e) { return e.first == t; });
      if (at == shares.end())
        shares.emplace_back(t, 1);
      else
        ++at->second;
    }
    TrackClaim claim{pieces[k].id, -1, 0};
    for (const auto& [t, n] : shares)
      if (n > claim.shared || (n == claim.shared && t < claim.track)) claim = {pieces[k].id, t, n};
    claims_.push_back(claim);
    result.added_ids.push_back(region.cluster_id);
    clusters_.push_back(std::move(pieces[k]));  // ids increase: clusters_ stays sorted
  }
}

const FrontierCluster* FrontierFinder::find(int id) const {
  const auto it = std::lower_bound(clusters_.begin(), clusters_.end(), id,
                                   [](const FrontierCluster& c, int v) { return c.id < v; });
  return it != clusters_.end() && it->id == id ? &*it : nullptr;
}

int FrontierFinder::cluster_id_of(std::int32_t index) const {
  const int slot = label_[index];
  return slot >= 0 ? regions_[slot].cluster_id : -1;
}

std::vector<std::vector<std::int32_t>> FrontierFinder::small_regions() const {
  std::vector<std::vector<std::int32_t>> result;
  for (const Region& r : regions_)
    if (r.alive && r.cluster_id < 0) result.push_back(r.cells);
  std::sort(result.begin(), result.end());
  return result;
}

std::int32_t FrontierFinder::covered_count(const FrontierCluster& cluster) const {
  std::int32_t covered = 0;
  for (const std::int32_t c : cluster.cells) {
    if (c < 0 || c >= grid_.cell_count())
      throw std::out_of_range("cluster " + std::to_string(cluster.id) + " has cell index " +
                              std::to_string(c) + " outside this grid");
    covered += label_[c] == kNotFrontier ? 1 : 0;
  }
  return covered;
}

}  // namespace tabv::algorithms
