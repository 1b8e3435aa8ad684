#include "algorithms/map/occupancy_grid.hpp"

#include <octomap/octomap_utils.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {
namespace {

void require_probability(const char* name, double p) {
  if (!(p > 0.0 && p < 1.0)) {
    std::ostringstream msg;
    msg << "OccupancyGridOptions." << name << " = " << p << " must lie in (0, 1)";
    throw std::invalid_argument(msg.str());
  }
}

void validate(const OccupancyGridOptions& o) {
  if (!(o.resolution_m > 0.0) || !std::isfinite(o.resolution_m))
    throw std::invalid_argument("OccupancyGridOptions.resolution_m = " +
                                std::to_string(o.resolution_m) + " must be positive");
  require_probability("prob_hit", o.prob_hit);
  require_probability("prob_miss", o.prob_miss);
  require_probability("clamping_thres_min", o.clamping_thres_min);
  require_probability("clamping_thres_max", o.clamping_thres_max);
  require_probability("occupancy_thres", o.occupancy_thres);
  if (o.prob_hit < 0.5)
    throw std::invalid_argument("OccupancyGridOptions.prob_hit = " + std::to_string(o.prob_hit) +
                                " must be >= 0.5 (a hit raises the log-odds)");
  if (o.prob_miss > 0.5)
    throw std::invalid_argument("OccupancyGridOptions.prob_miss = " + std::to_string(o.prob_miss) +
                                " must be <= 0.5 (a miss lowers the log-odds)");
  if (!(o.clamping_thres_min < o.clamping_thres_max))
    throw std::invalid_argument(
        "OccupancyGridOptions.clamping_thres_min = " + std::to_string(o.clamping_thres_min) +
        " must be below clamping_thres_max = " + std::to_string(o.clamping_thres_max));
}

std::string describe(const Eigen::AlignedBox3d& box) {
  std::ostringstream s;
  s << "[" << box.min().transpose() << "] .. [" << box.max().transpose() << "]";
  return s.str();
}

}  // namespace

OccupancyGrid::OccupancyGrid(const Eigen::AlignedBox3d& box, const OccupancyGridOptions& options)
    : options_(options), box_(box), tracer_((validate(options), options.resolution_m)) {
  if (box.isEmpty() || !box.min().allFinite() || !box.max().allFinite() ||
      (box.sizes().array() <= 0.0).any())
    throw std::invalid_argument("OccupancyGrid box " + describe(box) + " is empty or not finite");
  // Cells whose interior meets the box: from the key holding min to the key holding max,
  // minus that last key when max lies exactly on its lower face.
  for (int i = 0; i < 3; ++i) {
    const int lo = tracer_.coord_to_key_unchecked(box.min()[i]);
    int hi = tracer_.coord_to_key_unchecked(box.max()[i]);
    if (tracer_.key_to_coord(hi) - 0.5 * options.resolution_m >= box.max()[i] - 1e-9) --hi;
    if (lo < 0 || hi >= 2 * RayKeyTracer::kTreeMaxVal || hi < lo)
      throw std::invalid_argument("OccupancyGrid box " + describe(box) +
                                  " lies beyond the OcTree key range at resolution " +
                                  std::to_string(options.resolution_m));
    key_box_.min[i] = static_cast<octomap::key_type>(lo);
    key_box_.max[i] = static_cast<octomap::key_type>(hi);
    dims_[i] = hi - lo + 1;
  }
  key_box_.is_empty = false;
  const std::int64_t cells = std::int64_t{dims_.x()} * dims_.y() * dims_.z();
  if (cells > std::numeric_limits<std::int32_t>::max() / 2)
    throw std::invalid_argument("OccupancyGrid box " + describe(box) + " needs " +
                                std::to_string(cells) + " cells, too many");
  cell_count_ = static_cast<std::int32_t>(cells);
  strides_[1] = dims_.x();
  strides_[2] = dims_.x() * dims_.y();

  hit_log_ = octomap::logodds(options.prob_hit);
  miss_log_ = octomap::logodds(options.prob_miss);
  clamp_min_log_ = octomap::logodds(options.clamping_thres_min);
  clamp_max_log_ = octomap::logodds(options.clamping_thres_max);
  occupancy_thres_log_ = octomap::logodds(options.occupancy_thres);

  log_odds_.assign(static_cast<std::size_t>(cell_count_), kUnknownLogOdds);
  scan_marks_.assign(static_cast<std::size_t>(cell_count_), 0);
  hit_top_.assign(static_cast<std::size_t>(cell_count_), 0);
}

void OccupancyGrid::record_hit_top(std::int32_t index, int key_z, float z) {
  const double bottom = tracer_.key_to_coord(key_z) - 0.5 * resolution();
  const double fraction = std::clamp((z - bottom) / resolution(), 0.0, 1.0);
  const auto q = static_cast<std::uint8_t>(
      1 + std::min(kTopSteps - 1, static_cast<int>(std::floor(fraction * kTopSteps))));
  if (q <= hit_top_[index]) return;
  hit_top_[index] = q;
  scan_marks_[index] |= kMarkTopRaised;  // the hit marks the cell touched as well
}

MapUpdate OccupancyGrid::update(const vehicle::Scan& scan) {
  if (scan.hit.size() != scan.endpoints.size())
    throw std::invalid_argument("Scan has " + std::to_string(scan.endpoints.size()) +
                                " endpoints but " + std::to_string(scan.hit.size()) + " hit flags");
  const Eigen::Vector3f origin = scan.sensor_pose.translation().cast<float>();
  // OcTree::updateNode's early abort: a miss cannot lower a known cell already at the lower
  // clamp, so it is not an update at all (the same log-odds, fewer cells to integrate). A hit on
  // that cell later in the scan still marks it (occupied wins either way).
  auto mark_free = [this](std::int32_t index) {
    const float value = log_odds_[index];
    if (value <= clamp_min_log_ && value != kUnknownLogOdds) return;
    mark(index, kMarkFree);
  };
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.hit[i]) {
      // computeDiscreteUpdate: the endpoint becomes its cell's centre; a cell already
      // marked occupied by this scan was an earlier duplicate endpoint (same ray, skip).
      const auto key = tracer_.coord_to_key(scan.endpoints[i]);
      if (!key) continue;
      if (contains(*key)) {
        const std::int32_t index = key_to_index(*key);
        const bool duplicate = scan_marks_[index] & kMarkOccupied;
        mark(index, kMarkOccupied);
        record_hit_top(index, (*key)[2], scan.endpoints[i].z());
        if (duplicate) continue;
      }
      tracer_.trace_indices(origin,
                            options_.trace_to_hit_point ? scan.endpoints[i] : tracer_.key_to_point(*key),
                            key_box_, strides_, mark_free);
    } else {
      // A miss clears its ray up to max range (OcTree: the endpoint's cell stays untouched).
      tracer_.trace_indices(origin, scan.endpoints[i], key_box_, strides_, mark_free);
    }
  }
  return integrate_touched();
}

MapUpdate OccupancyGrid::update_cells(std::span<const std::int32_t> free_cells,
                                      std::span<const std::int32_t> occupied_cells) {
  auto check = [this](std::int32_t index) {
    if (index < 0 || index >= cell_count_) {
      // Leave the scratch clean before throwing.
      for (const std::int32_t t : touched_) scan_marks_[t] = 0;
      touched_.clear();
      throw std::out_of_range("cell index " + std::to_string(index) + " outside 0.." +
                              std::to_string(cell_count_ - 1));
    }
  };
  for (const std::int32_t i : free_cells) {
    check(i);
    mark(i, kMarkFree);
  }
  for (const std::int32_t i : occupied_cells) {
    check(i);
    mark(i, kMarkOccupied);
  }
  return integrate_touched();
}

MapUpdate OccupancyGrid::integrate_touched() {
  ++update_count_;
  MapUpdate result;
  result.updated_cells = static_cast<std::int32_t>(touched_.size());
  for (const std::int32_t index : touched_) {
    const CellState before = state(index);
    // OcTree::updateNode: a new node starts at log-odds 0; add the hit / miss log-odds in
    // float and clamp (updateNodeLogOdds). Occupied wins (computeUpdate erases free keys that
    // are also occupied).
    float value = log_odds_[index];
    if (before == CellState::kUnknown) {
      value = 0.0f;
      ++known_count_;
    }
    value += (scan_marks_[index] & kMarkOccupied) ? hit_log_ : miss_log_;
    if (value < clamp_min_log_) value = clamp_min_log_;
    if (value > clamp_max_log_) value = clamp_max_log_;
    log_odds_[index] = value;
    if (scan_marks_[index] & kMarkTopRaised) result.raised_tops.push_back(index);
    scan_marks_[index] = 0;
    if (state(index) != before) {
      result.changed.push_back(index);
      result.previous.push_back(before);
      result.changed_box.extend(index_to_key(index));
    }
  }
  touched_.clear();
  return result;
}

}  // namespace tabv::algorithms
