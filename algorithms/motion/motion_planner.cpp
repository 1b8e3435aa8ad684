#include "algorithms/motion/motion_planner.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/motion/bimodal_search.hpp"
#include "algorithms/motion/path_shortcut.hpp"
#include "algorithms/motion/piecewise_trajectory.hpp"
#include "algorithms/motion/smooth_drive.hpp"

namespace tabv::algorithms {
namespace {

using vehicle::Modality;

constexpr double kYawEpsilon = 1e-6;  ///< turns smaller than this (rad) are not made

// The nearest cell within `radius` cells (by distance, then index) that satisfies `ok`; -1 if none.
template <class Ok>
std::int32_t snap(const OccupancyGrid& map, std::int32_t cell, int radius, Ok&& ok) {
  if (cell >= 0 && ok(cell)) return cell;
  if (cell < 0) return -1;
  const Eigen::Vector3i c = map.index_to_cell(cell);
  std::int32_t best = -1;
  int best_d2 = 1 << 30;
  for (int dz = -radius; dz <= radius; ++dz)
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx) {
        const int d2 = dx * dx + dy * dy + dz * dz;
        if (d2 > radius * radius || d2 >= best_d2) continue;
        const Eigen::Vector3i n = c + Eigen::Vector3i(dx, dy, dz);
        if (!map.contains_cell(n)) continue;
        const std::int32_t ni = map.cell_to_index(n);
        if (ok(ni)) {
          best = ni;
          best_d2 = d2;
        }
      }
  return best;
}

// The limits a trajectory keeps in the air (95% of the vehicle's speeds: the controllers'
// tracking headroom).
PieceLimits air_limits_of(const vehicle::VehicleParams& p) {
  return {0.95 * p.max_speed_aerial_mps, p.max_accel_aerial_mps2,
          0.95 * p.max_yaw_rate_aerial_radps, p.max_yaw_accel_radps2};
}

}  // namespace

const char* to_string(MotionStatus s) {
  switch (s) {
    case MotionStatus::kOk:
      return "ok";
    case MotionStatus::kStartBlocked:
      return "start_blocked";
    case MotionStatus::kGoalBlocked:
      return "goal_blocked";
    case MotionStatus::kNoPath:
      return "no_path";
    case MotionStatus::kBudgetExhausted:
      return "budget_exhausted";
  }
  return "unknown";
}

void MotionPlannerOptions::validate() const {
  const auto check = [](const char* name, double value, bool ok) {
    if (!std::isfinite(value) || !ok)
      throw std::invalid_argument(std::string("MotionPlannerOptions.") + name + " = " +
                                  std::to_string(value));
  };
  check("aerial_penalty", aerial_penalty, aerial_penalty > 0.0);
  check("mode_switch_cost_s", mode_switch_cost_s, mode_switch_cost_s >= 0.0);
  check("edge_margin_m", edge_margin_m, edge_margin_m >= 0.0);
  check("takeoff_height_m", takeoff_height_m, takeoff_height_m > 0.0);
  check("goal_snap_m", goal_snap_m, goal_snap_m >= 0.0);
  check("max_expansions", max_expansions, max_expansions >= 0);
  check("heuristic_weight (must be >= 1)", heuristic_weight, heuristic_weight >= 1.0);
  check("drive_min_corner_radius_m (must be > 0)", drive.min_corner_radius_m,
        drive.min_corner_radius_m > 0.0);
  check("drive_corner_radius_m (must be >= drive_min_corner_radius_m)", drive.corner_radius_m,
        drive.corner_radius_m >= drive.min_corner_radius_m);
  check("drive_max_corner_turn_rad (must be in [0, pi))", drive.max_corner_turn_rad,
        drive.max_corner_turn_rad >= 0.0 && drive.max_corner_turn_rad < 3.14159);
}

BimodalMotionPlanner::BimodalMotionPlanner(const OccupancyGrid& map, const GroundSegments& ground,
                                           const InflatedViews& views,
                                           const vehicle::VehicleParams& params,
                                           const MotionPlannerOptions& options)
    : map_(map),
      ground_(ground),
      views_(views),
      params_(params),
      options_(options),
      scratch_(std::make_unique<SearchScratch>()) {
  options_.validate();
  params_.validate();
}

BimodalMotionPlanner::BimodalMotionPlanner(BimodalMotionPlanner&&) noexcept = default;
BimodalMotionPlanner::~BimodalMotionPlanner() = default;

MotionPlan BimodalMotionPlanner::plan(const MotionStart& start, const MotionGoal& goal) const {
  return plan(start, goal, options_.objective);
}

MotionPlan BimodalMotionPlanner::plan(const MotionStart& start, const MotionGoal& goal,
                                      MotionObjective objective) const {
  MotionPlan plan = plan_from(start, goal, objective);
  if (!options_.brake_first || start.modality != Modality::kAerial || !plan.ok()) return plan;
  // A plan that keeps some of the velocity (its first leg within 90 deg of it) is left as it
  // is: the controller sheds the rest on the way, and braking to rest would cost what it
  // keeps. A plan that starts at rest (it turns back, or begins with a hover turn or a
  // landing) has the vehicle stop first anyway: it brakes where it really will, when the
  // velocity would carry it more than half a cell (v^2 / 2a) off the plan's start.
  const double a = params_.max_accel_aerial_mps2;
  if (plan.trajectory->sample(0.0).velocity.norm() > 1e-9) return plan;
  const double speed = start.velocity.norm();
  if (speed * speed / (2.0 * a) <= 0.5 * map_.resolution()) return plan;
  const Eigen::Vector3d stop = start.position + start.velocity * (speed / (2.0 * a));
  if (!views_.aerial_line_free(start.position, stop)) return plan;
  MotionPlan after = plan_from({stop, Eigen::Vector3d::Zero(), start.yaw, Modality::kAerial},
                               goal, objective);
  after.expansions += plan.expansions;
  if (!after.ok()) {
    plan.expansions = after.expansions;
    return plan;
  }
  auto braked = std::make_unique<PiecewiseTrajectory>();
  braked->append_run(start.position, {stop}, start.yaw, start.yaw, Modality::kAerial,
                     air_limits_of(params_), speed);
  braked->append_trajectory(static_cast<const PiecewiseTrajectory&>(*after.trajectory));
  after.trajectory = std::move(braked);
  return after;
}

MotionPlan BimodalMotionPlanner::plan_from(const MotionStart& start, const MotionGoal& goal,
                                           MotionObjective objective) const {
  MotionPlan plan;
  MotionPlannerOptions options = options_;
  options.objective = objective;
  const BimodalSearch search(map_, ground_, views_, params_, options, scratch_.get());
  const int snap_cells =
      std::max(1, static_cast<int>(std::lround(options_.goal_snap_m / map_.resolution())));
  auto drivable = [&](std::int32_t c) { return search.drivable(c); };
  auto ground_ok = [&](std::int32_t c) { return ground_.is_ground(c) && views_.traversable(c); };
  auto flyable = [&](std::int32_t c) { return search.flyable(c); };
  auto index_of = [&](const Eigen::Vector3d& p) -> std::int32_t {
    const auto i = map_.coord_to_index(p);
    return i ? *i : -1;
  };

  // The cell whose bottom face is `height` below p: where the wheels are (would be).
  const double half_cell = 0.5 * map_.resolution();
  auto surface_cell = [&](const Eigen::Vector3d& p, double height) {
    return index_of(p - Eigen::Vector3d(0, 0, height - half_cell));
  };

  // Start: the ground cell under the wheels, or the body's cell in the air.
  PathPoint from{-1, start.modality};
  if (start.modality == Modality::kTerrestrial) {
    const auto g = ground_.ground_cell_below(start.position);
    const std::int32_t under = g ? *g : surface_cell(start.position, params_.rest_height_m());
    from.cell = snap(map_, under, snap_cells, ground_ok);
    // A start within the edge margin (ground seen since moved its segment's edge under the
    // wheels: holes in a speckled floor ahead) may have no rolling move that leads out, and
    // every plan from it, the way home included, fails. The vehicle is there; the margin keeps
    // plans off edges, it is no wall: such a start rolls on from the nearest drivable cell
    // within the goal's snap (single_path_elevated scene seed 3, ugv-only seed 4, held in a
    // doorway until the time limit, 2026-12-25).
    if (from.cell >= 0 && !search.drivable(from.cell))
      if (const std::int32_t d = snap(map_, under, snap_cells, drivable); d >= 0) from.cell = d;
    // Rolling where no ground is near (a tread, a patch too small to be ground, a segment
    // the map has since shrunk): the plan starts with a take-off from where the vehicle is.
    if (from.cell < 0 && under >= 0 && ground_.is_surface(under) &&
        options_.modalities != ModalitySet::kTerrestrialOnly)
      from = {search.takeoff_cell(under), Modality::kAerial};
  } else {
    // A vehicle pushed into the inflation (tracking error near a wall and a door's lintel) is
    // still in known free space: the nearest flyable cell is within the inflation radius of
    // it, so such a start may snap that much farther than a goal (else every plan from there,
    // the way home included, fails and the vehicle hovers until the budget is gone). So may a
    // start in an occupied cell (a body cannot be inside a solid: the cell holds a surface the
    // body touches; large_two_story E1200/T400, uav-only seed 3, hovered start_blocked 30 s
    // under the upper storey's slab until its energy was gone), to a flyable cell on its own
    // side: the straight line there meets no other occupied cell. A start in an unknown cell
    // keeps the goal's snap.
    const std::int32_t here_cell = index_of(start.position);
    const CellState here_state = here_cell >= 0 ? map_.state(here_cell) : CellState::kUnknown;
    const int start_snap =
        snap_cells +
        (here_state != CellState::kUnknown
             ? static_cast<int>(std::ceil(views_.options().aerial_radius_m / map_.resolution()))
             : 0);
    // The cells the line crosses: the map's own index walk (RayKeyTracer::trace_indices).
    const std::int32_t strides[3] = {map_.stride(0), map_.stride(1), map_.stride(2)};
    auto on_own_side = [&](std::int32_t c) {
      if (!flyable(c)) return false;
      if (here_state != CellState::kOccupied) return true;
      bool through_solid = false;
      map_.tracer().trace_indices(start.position.cast<float>(), map_.index_to_coord(c).cast<float>(),
                                  map_.key_box(), strides, [&](std::int32_t i) {
                                    if (i != here_cell && map_.state(i) == CellState::kOccupied)
                                      through_solid = true;
                                  });
      return !through_solid;
    };
    from.cell = snap(map_, here_cell, start_snap, on_own_side);
  }
  // A terrestrial-only vehicle in the air (after a scene's preset flight) comes down and lands
  // (BimodalSearch: its only aerial moves).
  if (from.cell < 0) {
    plan.status = MotionStatus::kStartBlocked;
    return plan;
  }
  if (options_.modalities == ModalitySet::kTerrestrialOnly &&
      goal.modality != Modality::kTerrestrial) {
    plan.status = MotionStatus::kGoalBlocked;
    return plan;
  }
  // Goal: the ground cell under a terrestrial viewpoint's sensor, or the body centre's cell.
  PathPoint to{-1, goal.modality};
  if (goal.modality == Modality::kTerrestrial) {
    const auto g = ground_.ground_cell_below(goal.sensor_position);
    to.cell =
        snap(map_, g ? *g : surface_cell(goal.sensor_position, params_.sensor_height_ground_m),
             snap_cells, drivable);
  } else {
    to.cell = snap(
        map_, index_of(goal.sensor_position - Eigen::Vector3d(0, 0, params_.sensor_mount_z_m())),
        snap_cells, flyable);
  }
  if (to.cell < 0) {
    plan.status = MotionStatus::kGoalBlocked;
    return plan;
  }

  const SearchResult found = search.search(from, to, goal.modality == Modality::kAerial);
  plan.expansions = found.expansions;
  plan.status = found.status;
  if (found.status != MotionStatus::kOk) return plan;

  const PathShortcut shortcut(map_, ground_, views_, search, params_);
  auto traj = std::make_unique<PiecewiseTrajectory>();
  const PieceLimits ground_limits{
      0.95 * params_.max_speed_terrestrial_mps, params_.max_accel_terrestrial_mps2,
      0.95 * params_.max_yaw_rate_terrestrial_radps, params_.max_yaw_accel_radps2};
  const PieceLimits air_limits = air_limits_of(params_);
  Eigen::Vector3d here = start.position;
  double yaw = start.yaw;
  Modality mode = start.modality;
  auto add = [&](const Eigen::Vector3d& p, double y, Modality m, const PieceLimits& l,
                 double min_s = 0.0) {
    traj->append(here, p, yaw, y, m, l, min_s);
    here = p;
    yaw = traj->end_yaw();
    mode = m;
  };

  // The cell the vehicle is in now: its run starts from where the vehicle is, not from the
  // cell's centre (no turn and creep to the centre after every replan).
  const auto start_index = map_.coord_to_index(start.position);
  const auto in_start_cell = [&](const PathPoint& p) {
    if (!start_index) return false;
    const Eigen::Vector3i a = map_.index_to_cell(*start_index), b = map_.index_to_cell(p.cell);
    return p.modality == Modality::kAerial ? a == b : a.head<2>() == b.head<2>();
  };

  // The path as runs of one modality, each with its vertices after shortcutting (what is
  // driven or flown to); the first run starts from where the vehicle is, not its cell's centre.
  struct Run {
    std::size_t first = 0;  // index into found.path
    Modality modality = Modality::kTerrestrial;
    std::vector<Eigen::Vector3d> points;
  };
  std::vector<Run> runs;
  for (std::size_t i = 0; i < found.path.size();) {
    std::size_t j = i;
    while (j + 1 < found.path.size() && found.path[j + 1].modality == found.path[i].modality) ++j;
    Run run{i, found.path[i].modality, {}};
    for (const std::int32_t v : shortcut.simplify(found.path, i, j))
      run.points.push_back(shortcut.position({v, run.modality}));
    if (i == 0 && in_start_cell(found.path[0])) run.points.erase(run.points.begin());
    runs.push_back(std::move(run));
    i = j + 1;
  }
  // The heading of a drive's first move of 2 cm or more from where it starts (its landing).
  const auto first_heading = [&](const Run& drive) -> std::optional<double> {
    const Eigen::Vector3d landing = shortcut.position(found.path[drive.first]);
    for (const Eigen::Vector3d& p : drive.points) {
      const Eigen::Vector3d d = p - landing;
      if (d.head<2>().norm() >= 0.02) return std::atan2(d.y(), d.x());
    }
    return std::nullopt;
  };

  for (std::size_t r = 0; r < runs.size(); ++r) {
    const Run& run = runs[r];
    const Modality m = run.modality;
    const PieceLimits& limits = m == Modality::kAerial ? air_limits : ground_limits;
    if (m != mode) {
      // A take-off rises to the take-off cell; a landing descends onto the ground cell: the
      // controller's transitions (straight up / straight down), given time to happen.
      const Eigen::Vector3d p = shortcut.position(found.path[run.first]);
      if (m == Modality::kAerial)
        add(p, yaw, Modality::kAerial, air_limits, params_.takeoff_time_s);
      else
        add(p, yaw, Modality::kTerrestrial, ground_limits, params_.landing_time_s);
    }

    if (m == Modality::kTerrestrial && options_.smooth_drive) {
      // One smooth drive (smooth_drive.hpp): arcs at the corners where the map allows, a stop
      // and a turn in place only where it does not. A first drive keeps the speed the vehicle
      // already has along its heading (a replan while rolling does not brake to rest).
      const bool rolling_now = traj->empty() && start.modality == Modality::kTerrestrial;
      const double forward_speed =
          rolling_now ? start.velocity.x() * std::cos(yaw) + start.velocity.y() * std::sin(yaw)
                      : 0.0;
      const auto curve_ok = [&](const std::vector<Eigen::Vector3d>& pts) {
        return shortcut.ground_curve_ok(pts);
      };
      bool first = true;
      const DriveStartMotion motion{std::abs(forward_speed), limits.max_yaw_rate_radps,
                                    limits.max_accel_mps2};
      const auto line_ok = [&](const std::vector<Eigen::Vector3d>& pts) {
        return shortcut.ground_curve_ok(pts, /*margin=*/false);
      };
      // The last stretch arrives facing the viewpoint where the map allows (no final turn).
      const bool to_view = r + 1 == runs.size() && !goal.any_yaw;
      for (const DriveStep& step :
           to_view ? plan_smooth_drive_to_heading(here, yaw, run.points, goal.yaw, options_.drive,
                                                  curve_ok, line_ok, motion)
                   : plan_smooth_drive(here, yaw, run.points, options_.drive, curve_ok, motion)) {
        if (step.turn_in_place)
          traj->append_turn(here, yaw, step.yaw, m, limits);
        else  // the first drive keeps the speed the vehicle has in its direction
          traj->append_drive(
              step.elements, m, limits,
              first ? std::max(0.0, step.reverse ? -forward_speed : forward_speed) : 0.0,
              step.reverse);
        first = false;
        here = traj->end_position();
        yaw = traj->end_yaw();
        mode = m;
      }
    } else if (m == Modality::kTerrestrial) {
      // Nonholonomic, the simple way: turn in place to the piece's heading, then drive straight
      // along it, at full speed between an acceleration and a braking ramp.
      for (const Eigen::Vector3d& p : run.points) {
        const Eigen::Vector3d d = p - here;
        if (d.head<2>().norm() < 0.02) continue;
        const double heading = std::atan2(d.y(), d.x());
        if (std::abs(wrap_pi(heading - yaw)) > kYawEpsilon) {
          traj->append_turn(here, yaw, heading, m, limits);
          yaw = traj->end_yaw();
          mode = m;
        }
        traj->append_run(here, {p}, heading, heading, m, limits);
        here = traj->end_position();
        yaw = traj->end_yaw();
        mode = m;
      }
    } else {
      // Bimodal yaw planning (Sec. VI): in the air the yaw is free of the path, so the turn is
      // spread over the flight in proportion to distance: toward the viewpoint's yaw on the
      // last flight; on a flight that lands, toward the heading of the drive after the
      // landing (free in the air, while on the wheels it is a stop and a turn in place: a
      // 180 deg turn 3.5 s).
      double target = r + 1 == runs.size() && !goal.any_yaw ? goal.yaw : yaw;
      if (r + 1 < runs.size())
        if (const auto heading = first_heading(runs[r + 1])) target = *heading;
      double turn = wrap_pi(target - yaw);
      std::vector<Eigen::Vector3d> legs;  // the vertices actually flown to (moves of >= 2 cm)
      double flown_m = 0.0;
      for (const Eigen::Vector3d& p : run.points) {
        const double len = (p - (legs.empty() ? here : legs.back())).norm();
        if (len < 0.02) continue;
        legs.push_back(p);
        flown_m += len;
      }
      // A flight that lands: only the turn its own (rest-to-rest, straight) duration covers;
      // the drive after the landing turns the rest on the wheels (landing_turn_on_ground).
      if (options_.landing_turn_on_ground && r + 1 < runs.size()) {
        const double v = air_limits.max_speed_mps, a = air_limits.max_accel_mps2;
        const double t_flight =
            flown_m >= v * v / a ? flown_m / v + v / a : 2.0 * std::sqrt(flown_m / a);
        const double free_turn = air_limits.max_yaw_rate_radps * t_flight;
        turn = std::clamp(turn, -free_turn, free_turn);
      }
      if (!legs.empty()) {
        // One run through the flight's vertices (no stop at each); a first flight keeps the
        // speed the vehicle already has along it.
        const double v_start =
            traj->empty() && start.modality == Modality::kAerial
                ? std::max(0.0, start.velocity.dot((legs.front() - here).normalized()))
                : 0.0;
        traj->append_run(here, legs, yaw, yaw + turn, m, limits, v_start);
        here = traj->end_position();
        yaw = traj->end_yaw();
        mode = m;
      }
    }
  }
  // Face the viewpoint (in place; on the wheels a turn in place, in the air a hover turn).
  const PieceLimits& end_limits = mode == Modality::kAerial ? air_limits : ground_limits;
  if (!goal.any_yaw && std::abs(wrap_pi(goal.yaw - yaw)) > kYawEpsilon)
    traj->append_turn(here, yaw, goal.yaw, mode, end_limits);
  else if (traj->empty())
    add(here, yaw, mode, end_limits);  // already there: a plan of one still piece
  plan.trajectory = std::move(traj);
  return plan;
}

std::optional<BimodalMotionPlanner::FloorLookout> BimodalMotionPlanner::floor_lookout(
    const MotionStart& start, const Eigen::Vector3d& target) const {
  if (start.modality != Modality::kTerrestrial) return std::nullopt;
  const BimodalSearch search(map_, ground_, views_, params_, options_, nullptr);
  const auto under = ground_.ground_cell_below(start.position);
  if (!under) return std::nullopt;
  const int snap_cells =
      std::max(1, static_cast<int>(std::lround(options_.goal_snap_m / map_.resolution())));
  const std::int32_t first =
      snap(map_, *under, snap_cells, [&](std::int32_t c) { return search.drivable(c); });
  if (first < 0) return std::nullopt;
  // A drivable cell keeps the edge margin from its segment's edge, which holes of unknown
  // floor are: look this many cells out for them.
  const int reach =
      static_cast<int>(std::ceil(options_.edge_margin_m / map_.resolution())) + 2;
  // The directions in which unknown floor (the solid under a cell of the vehicle's level) lies
  // within `reach` of cell c, with nothing occupied on the way; the one nearest the target's
  // direction, or none.
  auto unknown_floor_direction = [&](std::int32_t cell) -> std::optional<double> {
    const Eigen::Vector3i c = map_.index_to_cell(cell);
    const Eigen::Vector3d to_target = target - ground_.sensor_position(cell);
    std::optional<double> best_yaw;
    double best_dot = -2.0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        if (!dx && !dy) continue;
        for (int k = 1; k <= reach; ++k) {
          const Eigen::Vector3i n = c + Eigen::Vector3i(k * dx, k * dy, 0);
          const Eigen::Vector3i floor = n - Eigen::Vector3i::UnitZ();
          if (!map_.contains_cell(n) || !map_.contains_cell(floor)) break;
          if (map_.state(map_.cell_to_index(n)) == CellState::kOccupied) break;  // a wall
          if (map_.state(map_.cell_to_index(floor)) != CellState::kUnknown) continue;
          const Eigen::Vector2d dir = Eigen::Vector2d(dx, dy).normalized();
          const double dot = to_target.head<2>().norm() > 0.0
                                 ? dir.dot(to_target.head<2>().normalized())
                                 : 0.0;
          if (dot > best_dot) {
            best_dot = dot;
            best_yaw = std::atan2(double(dy), double(dx));
          }
          break;
        }
      }
    return best_yaw;
  };
  // Breadth first over the rolling moves of BimodalSearch::search (for_each_rolling_move).
  std::vector<std::int32_t> queue{first};
  // A rare query (a return with no way home): a flag per map cell is simplest.
  std::vector<bool> seen(static_cast<std::size_t>(map_.cell_count()), false);
  seen[static_cast<std::size_t>(first)] = true;
  std::optional<FloorLookout> best;
  double best_d2 = 0.0;
  std::int32_t best_cell = -1;
  for (std::size_t head = 0;
       head < queue.size() && static_cast<int>(head) < options_.max_expansions; ++head) {
    const std::int32_t cell = queue[head];
    const double d2 = (ground_.sensor_position(cell) - target).squaredNorm();
    if (!best || d2 < best_d2 || (d2 == best_d2 && cell < best_cell))
      if (const auto yaw = unknown_floor_direction(cell)) {
        best = FloorLookout{ground_.sensor_position(cell), *yaw};
        best_d2 = d2;
        best_cell = cell;
      }
    search.for_each_rolling_move(map_.index_to_cell(cell), [&](std::int32_t ni, int, int) {
      if (seen[static_cast<std::size_t>(ni)]) return;
      seen[static_cast<std::size_t>(ni)] = true;
      queue.push_back(ni);
    });
  }
  return best;
}

double trajectory_energy(const BimodalTrajectory& trajectory, const vehicle::VehicleParams& params,
                         Modality start) {
  const auto* pw = dynamic_cast<const PiecewiseTrajectory*>(&trajectory);
  if (pw == nullptr)
    throw std::invalid_argument(
        "trajectory_energy: not a trajectory of this planner (PiecewiseTrajectory)");
  // By piece, exactly: a landing (the piece that commands the terrestrial modality after an
  // aerial one, or first from the air) is metered aerial, as the vehicle meters it until
  // touchdown (paper-gaps: "take-off and landing ... are metered as aerial").
  double energy = 0.0;
  Modality before = start;
  for (const TrajectoryPiece& piece : pw->pieces()) {
    const bool air = piece.modality == Modality::kAerial || before == Modality::kAerial;
    energy += (air ? params.power_aerial : params.power_terrestrial) * piece.duration;
    before = piece.modality;
  }
  return energy;
}

}  // namespace tabv::algorithms
