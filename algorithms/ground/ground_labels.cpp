// GroundSegments: the labelling of ground-consistent cells into segments (incremental BFS,
// Supp. 2): growth with id inheritance, merges into the older id, split detection and re-growth.
#include <algorithm>
#include <deque>

#include "algorithms/ground/ground_segments.hpp"

namespace tabv::algorithms {
namespace {

/// Lost groups larger than this are not checked locally: the segment is re-grown.
constexpr std::size_t kMaxLocalGroup = 64;
/// How far (cells, in xy) around a lost group the local reconnection search may go.
constexpr int kLocalMargin = 3;

}  // namespace

template <class F>
void GroundSegments::for_each_neighbour(std::int32_t index, F&& f) const {
  const Eigen::Vector3i c = grid_.index_to_cell(index);
  for (int dz = -max_step_cells_; dz <= max_step_cells_; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const Eigen::Vector3i n(c.x() + dx, c.y() + dy, c.z() + dz);
        if (!grid_.contains_cell(n)) continue;
        const std::int32_t ni = grid_.cell_to_index(n);
        if (step_ok(index, ni)) f(ni);
      }
}

template <class F>
void GroundSegments::for_each_connected(std::int32_t index, F&& f) const {
  for_each_neighbour(index, [&](std::int32_t n) {
    if (bits_[n] & kConsistent) f(n);
  });
}

void GroundSegments::track(std::int32_t index) {
  if (scratch_[index] & kTracked) return;
  scratch_[index] |= kTracked | (is_ground(index) ? kWasGround : 0);
  tracked_.push_back(index);
}

void GroundSegments::relabel(std::int32_t index, int id) {
  track(index);
  label_[index] = id;
}

int GroundSegments::new_segment() {
  GroundSegment s;
  s.id = static_cast<int>(segments_.size());
  segments_.push_back(std::move(s));
  return segments_.back().id;
}

void GroundSegments::merge_into(int target, int other, std::vector<int>& touched) {
  if (other == target) return;
  GroundSegment& from = segments_[other];
  GroundSegment& to = segments_[target];
  for (const std::int32_t c : from.cells)
    if (label_[c] == other) {
      relabel(c, target);
      to.cells.push_back(c);
    }
  from.cells.clear();
  touched.push_back(other);
}

void GroundSegments::grow(std::int32_t seed, int id, std::vector<int>& touched) {
  std::deque<std::int32_t> queue{seed};
  relabel(seed, id);
  segments_[id].cells.push_back(seed);
  while (!queue.empty()) {
    const std::int32_t c = queue.front();
    queue.pop_front();
    for_each_connected(c, [&](std::int32_t n) {
      const int l = label_[n];
      if (l == id) return;
      if (l >= 0) {
        // A new cell bridges to another segment: merge into the older (smaller) id.
        const int keep = std::min(l, id);
        merge_into(keep, std::max(l, id), touched);
        id = keep;
        return;
      }
      relabel(n, id);
      segments_[id].cells.push_back(n);
      queue.push_back(n);
    });
  }
  touched.push_back(id);
}

void GroundSegments::absorb(std::span<const std::int32_t> added, std::vector<int>& touched) {
  for (const std::int32_t cell : added) {
    if (label_[cell] >= 0 || !(bits_[cell] & kConsistent)) continue;  // grown already
    int inherit = -1;  // the oldest neighbouring segment
    for_each_connected(cell, [&](std::int32_t n) {
      const int l = label_[n];
      if (l >= 0 && (inherit < 0 || l < inherit)) inherit = l;
    });
    grow(cell, inherit >= 0 ? inherit : new_segment(), touched);
  }
}

bool GroundSegments::still_connected(int id, std::span<const std::int32_t> lost) {
  for (const std::int32_t c : lost) scratch_[c] |= kLost;
  bool connected = true;
  std::vector<std::int32_t> group, targets, reached;
  for (const std::int32_t seed : lost) {
    if (!connected) break;
    if (scratch_[seed] & kVisited) continue;
    // One connected group of lost cells.
    group.assign(1, seed);
    scratch_[seed] |= kVisited;
    for (std::size_t k = 0; k < group.size() && group.size() <= kMaxLocalGroup; ++k)
      for_each_neighbour(group[k], [&](std::int32_t n) {
        if ((scratch_[n] & kLost) && !(scratch_[n] & kVisited)) {
          scratch_[n] |= kVisited;
          group.push_back(n);
        }
      });
    if (group.size() > kMaxLocalGroup) {
      connected = false;
      break;
    }
    // Its remaining neighbours in the segment, and the box the reconnection may use.
    targets.clear();
    Eigen::Vector3i lo = grid_.index_to_cell(seed), hi = lo;
    for (const std::int32_t g : group) {
      const Eigen::Vector3i c = grid_.index_to_cell(g);
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
      for_each_neighbour(g, [&](std::int32_t n) {
        if (label_[n] == id && !(scratch_[n] & kTarget)) {
          scratch_[n] |= kTarget;
          targets.push_back(n);
        }
      });
    }
    const Eigen::Vector3i margin(kLocalMargin, kLocalMargin,
                                 kLocalMargin * std::max(1, max_step_cells_));
    lo -= margin;
    hi += margin;
    // BFS from one target over the segment's cells inside the box; all targets reached?
    std::size_t found = 0;
    if (!targets.empty()) {
      reached.assign(1, targets.front());
      scratch_[targets.front()] |= kQueued;
      for (std::size_t k = 0; k < reached.size() && found < targets.size(); ++k) {
        if (scratch_[reached[k]] & kTarget) ++found;
        for_each_neighbour(reached[k], [&](std::int32_t n) {
          if (label_[n] != id || (scratch_[n] & kQueued)) return;
          const Eigen::Vector3i c = grid_.index_to_cell(n);
          if ((c.array() < lo.array()).any() || (c.array() > hi.array()).any()) return;
          scratch_[n] |= kQueued;
          reached.push_back(n);
        });
      }
      for (const std::int32_t r : reached) scratch_[r] &= static_cast<std::uint8_t>(~kQueued);
    }
    for (const std::int32_t t : targets) scratch_[t] &= static_cast<std::uint8_t>(~kTarget);
    if (found < targets.size()) connected = false;
  }
  for (const std::int32_t c : lost) scratch_[c] &= static_cast<std::uint8_t>(~(kLost | kVisited));
  return connected;
}

void GroundSegments::regrow(int id, std::vector<int>& touched) {
  // The segment's remaining cells, split into connected parts by BFS.
  std::vector<std::int32_t> rest;
  for (const std::int32_t c : segments_[id].cells)
    if (label_[c] == id) rest.push_back(c);
  segments_[id].cells.clear();
  std::vector<std::vector<std::int32_t>> parts;
  for (const std::int32_t seed : rest) {
    if (scratch_[seed] & kVisited) continue;
    std::vector<std::int32_t> part{seed};
    scratch_[seed] |= kVisited;
    for (std::size_t k = 0; k < part.size(); ++k)
      for_each_connected(part[k], [&](std::int32_t n) {
        if (label_[n] == id && !(scratch_[n] & kVisited)) {
          scratch_[n] |= kVisited;
          part.push_back(n);
        }
      });
    parts.push_back(std::move(part));
  }
  for (const std::int32_t c : rest) scratch_[c] &= static_cast<std::uint8_t>(~kVisited);
  touched.push_back(id);
  if (parts.empty()) return;
  // The largest part keeps the id (ties: the part found first, i.e. holding the earliest cell).
  std::size_t keep = 0;
  for (std::size_t p = 1; p < parts.size(); ++p)
    if (parts[p].size() > parts[keep].size()) keep = p;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const int pid = p == keep ? id : new_segment();
    if (pid != id)
      for (const std::int32_t c : parts[p]) relabel(c, pid);
    segments_[pid].cells = std::move(parts[p]);
    touched.push_back(pid);
  }
}

void GroundSegments::reconnect(
    const std::vector<std::pair<std::int32_t, std::uint8_t>>& height_changed,
    std::vector<int>& touched) {
  // The old heights of the cells whose height changed (their neighbours' are current).
  std::vector<std::pair<std::int32_t, std::uint8_t>> old(height_changed);
  std::sort(old.begin(), old.end());
  const auto old_height = [&](std::int32_t cell) {
    const auto it = std::lower_bound(old.begin(), old.end(), std::make_pair(cell, std::uint8_t{0}));
    return it != old.end() && it->first == cell ? it->second : height_[cell];
  };
  std::vector<int> split;                                // segments that lost a connection
  std::vector<std::pair<std::int32_t, std::int32_t>> gained;  // cells newly connected
  for (const auto& [cell, was] : height_changed) {
    if (!(bits_[cell] & kConsistent) || label_[cell] < 0) continue;  // the labelling saw it
    const Eigen::Vector3i c = grid_.index_to_cell(cell);
    for (int dz = -max_step_cells_; dz <= max_step_cells_; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Eigen::Vector3i nc(c.x() + dx, c.y() + dy, c.z() + dz);
          if ((dx == 0 && dy == 0) || !grid_.contains_cell(nc)) continue;
          const std::int32_t n = grid_.cell_to_index(nc);
          if (!(bits_[n] & kConsistent) || label_[n] < 0) continue;
          const bool before = within_step(cell, was, n, old_height(n));
          const bool now = step_ok(cell, n);
          if (before && !now) split.push_back(label_[cell]);
          if (!before && now) gained.emplace_back(cell, n);
        }
  }
  std::sort(split.begin(), split.end());
  split.erase(std::unique(split.begin(), split.end()), split.end());
  for (const int id : split) regrow(id, touched);
  for (const auto& [a, b] : gained) {
    const int la = label_[a], lb = label_[b];
    if (la >= 0 && lb >= 0 && la != lb) merge_into(std::min(la, lb), std::max(la, lb), touched);
  }
}

void GroundSegments::finish(std::vector<int>& touched, GroundUpdate& result) {
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  if (esdf_fresh_.size() < segments_.size()) {
    esdf_.resize(segments_.size());
    esdf_fresh_.resize(segments_.size(), 0);
  }
  for (const int id : touched) {
    GroundSegment& s = segments_[id];
    std::erase_if(s.cells, [&](std::int32_t c) { return label_[c] != id; });
    const bool valid = static_cast<int>(s.cells.size()) >= options_.min_segment_cells;
    if (valid != s.valid)
      for (const std::int32_t c : s.cells) track(c);  // before the flip: old status recorded
    s.valid = valid;
    s.min_z_cell = s.max_z_cell = 0;
    for (std::size_t k = 0; k < s.cells.size(); ++k) {
      const int z = grid_.index_to_cell(s.cells[k]).z();
      s.min_z_cell = k == 0 ? z : std::min(s.min_z_cell, z);
      s.max_z_cell = k == 0 ? z : std::max(s.max_z_cell, z);
    }
    esdf_fresh_[id] = 0;
    esdf_[id] = GroundEsdf();
    (s.cells.empty() ? result.removed_segments : result.changed_segments).push_back(id);
  }
  for (const std::int32_t c : tracked_) {
    const bool was = (scratch_[c] & kWasGround) != 0;
    if (was != is_ground(c)) result.changed.push_back(c);
    scratch_[c] &= static_cast<std::uint8_t>(~(kTracked | kWasGround));
  }
  tracked_.clear();
}

}  // namespace tabv::algorithms
