#include "algorithms/motion/bimodal_search.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/paths/open_key.hpp"

namespace tabv::algorithms {
namespace {

using vehicle::Modality;

std::int32_t node_id(std::int32_t cell, Modality m) {
  return cell * 2 + (m == Modality::kAerial ? 1 : 0);
}
std::int32_t node_cell(std::int32_t id) { return id / 2; }
Modality node_modality(std::int32_t id) {
  return (id & 1) ? Modality::kAerial : Modality::kTerrestrial;
}

// The open list's order: smaller f first, on ties the larger g (deeper first), then the smaller
// id (deterministic); (f, g) as one integer key (open_key.hpp).
struct Entry {
  std::uint64_t key;
  std::int32_t id;
  Entry(float f, float g, std::int32_t i) : key(open_key(f, g)), id(i) {}
  [[nodiscard]] float g() const { return open_key_g(key); }
  bool operator>(const Entry& o) const { return key != o.key ? key > o.key : id > o.id; }
};

}  // namespace

void SearchScratch::begin(std::size_t nodes) {
  if (stamp_.size() != nodes || generation_ >= 0xFFFFFFF0u) {
    stamp_.assign(nodes, 0);
    g_.resize(nodes);
    parent_.resize(nodes);
    generation_ = 0;
  }
  generation_ += 2;  // every stamp is now below it: unseen
}

BimodalSearch::BimodalSearch(const OccupancyGrid& map, const GroundSegments& ground,
                             const InflatedViews& views, const vehicle::VehicleParams& params,
                             const MotionPlannerOptions& options, SearchScratch* scratch)
    : map_(map),
      ground_(ground),
      views_(views),
      params_(params),
      options_(options),
      scratch_(scratch) {
  takeoff_cells_ =
      std::max(1, static_cast<int>(std::lround(options.takeoff_height_m / map.resolution())));
}

bool BimodalSearch::drivable(std::int32_t cell) const {
  return ground_.is_ground(cell) && views_.traversable(cell) &&
         ground_.edge_distance(cell) >= options_.edge_margin_m;
}

bool BimodalSearch::flyable(std::int32_t cell) const {
  return map_.state(cell) == CellState::kFree && views_.aerial_free(cell);
}

std::int32_t BimodalSearch::ground_neighbour(const Eigen::Vector3i& c, int dx, int dy) const {
  const int max_step = ground_.max_step_cells();
  const std::int32_t from = map_.cell_to_index(c);
  for (int dz = -max_step; dz <= max_step; ++dz) {
    const Eigen::Vector3i n = c + Eigen::Vector3i(dx, dy, dz);
    if (!map_.contains_cell(n)) continue;
    const std::int32_t ni = map_.cell_to_index(n);
    if (drivable(ni) && ground_.step_ok(from, ni)) return ni;
  }
  return -1;
}

std::int32_t BimodalSearch::takeoff_cell(std::int32_t ground) const {
  const Eigen::Vector3i c = map_.index_to_cell(ground);
  // Every cell of the column above the take-off cell's bottom must be free of solid; the top
  // one must be flyable (the inflated view is blocked near the floor itself).
  for (int k = 1; k <= takeoff_cells_; ++k) {
    const Eigen::Vector3i up = c + Eigen::Vector3i(0, 0, k);
    if (!map_.contains_cell(up)) return -1;
    if (map_.state(map_.cell_to_index(up)) != CellState::kFree) return -1;
  }
  const std::int32_t top = map_.cell_to_index(c + Eigen::Vector3i(0, 0, takeoff_cells_));
  return flyable(top) ? top : -1;
}

SearchResult BimodalSearch::search(PathPoint start, PathPoint goal, bool aerial_target) const {
  SearchResult result;
  const double res = map_.resolution();
  // Costs are energy (power x time) or, for MotionObjective::kTime, time itself (power 1).
  const bool by_time = options_.objective == MotionObjective::kTime;
  const double pt = by_time ? 1.0 : params_.power_terrestrial;
  const double pa = by_time ? 1.0 : params_.power_aerial;
  const double vt = params_.max_speed_terrestrial_mps, va = params_.max_speed_aerial_mps;
  // Aerial moves toward a terrestrial target are penalised (Supp. 2), unless time is the cost.
  const double air_factor = aerial_target || by_time ? 1.0 : options_.aerial_penalty;
  const double per_m_ground = pt / vt, per_m_air = pa / va * air_factor;
  const double h_per_m = aerial_target ? pa / va : std::min(per_m_ground, per_m_air);
  // By time, a take-off and a landing cost what the trajectory gives them (their holds), and
  // the heuristic's "one more switch" is the shorter of the two (admissible).
  const double switch_cost = by_time ? std::min(params_.takeoff_time_s, params_.landing_time_s)
                                     : options_.mode_switch_cost_s * pa * air_factor;
  // A take-off climbs takeoff_height at the controller's climb speed
  // (VehicleParams::climb_speed_mps), metered as aerial.
  const double takeoff_cost =
      by_time ? params_.takeoff_time_s
              : switch_cost + options_.takeoff_height_m / params_.climb_speed_mps * pa * air_factor;
  // A landing descends the same height in the air.
  const double landing_cost =
      by_time ? params_.landing_time_s : switch_cost + options_.takeoff_height_m * per_m_air;
  // Admissible lower bounds on the cost to go (Euclidean distance at the cheapest rate, plus
  // what a terrestrial goal still forces): ground cells never change segment by rolling
  // (ground_segments.hpp: segments are the components of ground-connected cells, exactly the
  // terrestrial moves here), so a rolling node on another segment must still take off and
  // land, and a flying node must still land on the goal's segment, from the box of take-off
  // cells above it: it either flies there (at least its distance to the box at the aerial
  // rate) or lands and takes off once more on the way (at least one more landing + take-off).
  const Eigen::Vector3i goal_c = map_.index_to_cell(goal.cell);
  const bool goal_rolls = goal.modality == Modality::kTerrestrial;
  const int goal_segment = goal_rolls ? ground_.segment_id(goal.cell) : -1;
  Eigen::Vector3i land_lo = goal_c, land_hi = goal_c;  // take-off cells above the goal segment
  if (const GroundSegment* seg = ground_.segment(goal_segment)) {
    for (const std::int32_t cell : seg->cells) {
      const Eigen::Vector3i c = map_.index_to_cell(cell);
      land_lo = land_lo.cwiseMin(c);
      land_hi = land_hi.cwiseMax(c);
    }
  }
  land_lo.z() += takeoff_cells_;
  land_hi.z() += takeoff_cells_;
  const double air_extra = std::max(0.0, per_m_air - h_per_m);
  const double w = options_.heuristic_weight;  // > 1: weighted A*
  const bool reopen_never = w > 1.0;
  // A vehicle that only flies lands nowhere but on its goal (below): from the air, the rest is
  // flown to the take-off cell above the goal and landed there. The general bound prices that
  // flight at the rolling rate, 3.6x under it by energy, and the search floods the house.
  const bool lands_only_on_goal = options_.modalities == ModalitySet::kAerialOnly && goal_rolls;
  const Eigen::Vector3i goal_top = goal_c + Eigen::Vector3i(0, 0, takeoff_cells_);
  const auto heuristic = [&](std::int32_t cell, Modality m) {
    const Eigen::Vector3i c = map_.index_to_cell(cell);
    if (lands_only_on_goal && m == Modality::kAerial)
      return w * ((c - goal_top).cast<double>().norm() * res * per_m_air + landing_cost);
    const double h = (c - goal_c).cast<double>().norm() * res * h_per_m;
    if (!goal_rolls) return w * h;
    if (m == Modality::kAerial) {
      const Eigen::Vector3i out = (land_lo - c).cwiseMax(c - land_hi).cwiseMax(0);
      return w *
             (h + switch_cost +
              std::min(air_extra * out.cast<double>().norm() * res, landing_cost + takeoff_cost));
    }
    return w * (ground_.segment_id(cell) == goal_segment ? h : h + 2.0 * switch_cost);
  };

  SearchScratch local;
  SearchScratch& nodes = scratch_ != nullptr ? *scratch_ : local;
  nodes.begin(2 * static_cast<std::size_t>(map_.cell_count()));
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const std::int32_t start_id = node_id(start.cell, start.modality);
  const std::int32_t goal_id = node_id(goal.cell, goal.modality);
  nodes.open(start_id, 0.0f, -1);
  open.push({static_cast<float>(heuristic(start.cell, start.modality)), 0.0f, start_id});

  auto relax = [&](std::int32_t from, float g_from, std::int32_t cell, Modality m, double cost) {
    const std::int32_t id = node_id(cell, m);
    const auto g = static_cast<float>(g_from + cost);
    // With the plain heuristic (w = 1) a closed node is reopened if reached cheaper: the
    // landing bound is admissible but not everywhere consistent, and reopening keeps the
    // search optimal. Weighted A* (w > 1) never reopens, as usual: re-expansions would cost
    // more than they save (bench_motion), for a path a little further from the w bound.
    if (nodes.seen(id) && (nodes.g(id) <= g || (reopen_never && nodes.closed(id)))) return;
    nodes.open(id, g, from);
    open.push({static_cast<float>(g + heuristic(cell, m)), g, id});
  };

  // The 26 aerial neighbours: cell offset and move cost.
  struct AirMove {
    Eigen::Vector3i d;
    double cost;
  };
  std::vector<AirMove> air_moves;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx || dy || dz)
          air_moves.push_back(
              {{dx, dy, dz}, res * std::sqrt(double(dx * dx + dy * dy + dz * dz)) * per_m_air});

  while (!open.empty()) {
    const Entry top = open.top();
    open.pop();
    const struct {
      std::int32_t id;
      float g;
    } e{top.id, top.g()};
    if (nodes.closed(e.id) || e.g > nodes.g(e.id)) continue;  // a stale entry
    nodes.close(e.id);
    if (e.id == goal_id) break;
    if (result.expansions >= options_.max_expansions) {  // at most max_expansions expansions
      result.status = MotionStatus::kBudgetExhausted;
      return result;
    }
    ++result.expansions;
    const std::int32_t cell = node_cell(e.id);
    const Modality mode = node_modality(e.id);
    const Eigen::Vector3i c = map_.index_to_cell(cell);
    // A vehicle that only flies (`uav-only`, `fuel`) rolls nowhere: it takes off where it
    // stands and lands only on its goal (home).
    const bool aerial_only = options_.modalities == ModalitySet::kAerialOnly;
    if (mode == Modality::kTerrestrial) {
      const bool at_start = e.id == start_id;
      if (!aerial_target && !aerial_only) {
        // The lowest drivable cell of each xy neighbour's column within the step limit; a
        // diagonal move needs both cells it passes between drivable too (no corner cutting).
        for_each_rolling_move(c, [&](std::int32_t ni, int dx, int dy) {
          const int dz = map_.index_to_cell(ni).z() - c.z();
          const double len = res * std::sqrt(double(dx * dx + dy * dy + dz * dz));
          relax(e.id, e.g, ni, Modality::kTerrestrial, len * per_m_ground);
        });
      }
      if ((!aerial_target || at_start) && (!aerial_only || at_start) &&
          options_.modalities != ModalitySet::kTerrestrialOnly) {
        if (const std::int32_t up = takeoff_cell(cell); up >= 0)
          relax(e.id, e.g, up, Modality::kAerial, takeoff_cost);
      }
    } else {
      // A vehicle that never flies (`ugv-only`) and is in the air all the same (a scene's
      // preset flight ends there, often over floor its camera has not seen) only comes down:
      // no move climbs, and the air's cost makes it land on the nearest known floor.
      const bool descend_only = options_.modalities == ModalitySet::kTerrestrialOnly;
      for (const AirMove& mv : air_moves) {
        if (descend_only && mv.d.z() > 0) continue;
        const Eigen::Vector3i n = c + mv.d;
        if (!map_.contains_cell(n)) continue;
        const std::int32_t ni = map_.cell_to_index(n);
        if (flyable(ni)) relax(e.id, e.g, ni, Modality::kAerial, mv.cost);
      }
      if (!aerial_target && descend_only && e.id == start_id) {
        // Below the take-off height already (a landing interrupted by a new decision), such a
        // vehicle could reach no landing, as it may not climb back: it lands from where it is,
        // straight down onto the first drivable cell within the take-off height, every cell
        // between free (single_path_elevated scene seed 4, ugv-only, hovered at 0.47 m until
        // its energy was gone, 2026-12-25).
        for (int k = 1; k < takeoff_cells_; ++k) {
          const Eigen::Vector3i g = c - Eigen::Vector3i(0, 0, k);
          if (!map_.contains_cell(g)) break;
          const std::int32_t gi = map_.cell_to_index(g);
          if (drivable(gi)) {
            relax(e.id, e.g, gi, Modality::kTerrestrial, landing_cost);
            break;
          }
          if (map_.state(gi) != CellState::kFree) break;
        }
      }
      if (!aerial_target) {
        // Landing: straight down onto a drivable ground cell whose take-off cell is this one.
        const Eigen::Vector3i g = c - Eigen::Vector3i(0, 0, takeoff_cells_);
        if (map_.contains_cell(g)) {
          const std::int32_t gi = map_.cell_to_index(g);
          if (drivable(gi) && takeoff_cell(gi) == cell && (!aerial_only || node_id(gi, Modality::kTerrestrial) == goal_id))
            relax(e.id, e.g, gi, Modality::kTerrestrial, landing_cost);
        }
      }
    }
  }
  if (!nodes.closed(goal_id)) {
    result.status = MotionStatus::kNoPath;
    return result;
  }
  for (std::int32_t id = goal_id; id >= 0; id = nodes.parent(id))
    result.path.push_back({node_cell(id), node_modality(id)});
  std::reverse(result.path.begin(), result.path.end());
  result.status = MotionStatus::kOk;
  return result;
}

}  // namespace tabv::algorithms
