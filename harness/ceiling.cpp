#include "harness/ceiling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <stdexcept>
#include <thread>
#include <tuple>
#include <vector>

#include "algorithms/exploration/exploration_stack.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "harness/coverage_meter.hpp"
#include "harness/atomic_file.hpp"
#include "harness/child_process.hpp"
#include "harness/csv.hpp"
#include "harness/markdown_text.hpp"
#include "harness/sensor_engines.hpp"
#include "scenarios/input_error.hpp"
#include "scenarios/scene_loader.hpp"
#include "scenarios/world.hpp"

namespace tabv::harness {
namespace {

using vehicle::Modality;

/// One leg of a preset route and the speed it is swept at.
struct Sweep {
  const CeilingRoute* route;
  double speed;
};

/// Sweeps the sensor along the routes in order at their speeds, a scan every 1 / sense_hz s,
/// and returns the coverage of the map built from those scans.
double route_coverage(const std::vector<Sweep>& sweeps, const scenarios::GroundTruth& truth,
                      const scenarios::Scene& scene, vehicle::RangeSensorEngine& engine,
                      const vehicle::SensorModel& model, const RunOptions& o) {
  const algorithms::ExplorationStackOptions& so = o.explorer.stack;
  algorithms::OccupancyGrid map(scene.bounds(), so.map);
  CoverageMeter coverage(truth, map);
  const double mount = o.vehicle.sensor_mount_z_m();
  for (const Sweep& sw : sweeps) {
    const std::vector<Eigen::Vector3d>& pts = sw.route->points;
    const double step = sw.speed / o.episode.sense_hz;
    double yaw = 0.0;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const Eigen::Vector3d a = pts[i - 1], d = pts[i] - pts[i - 1];
      if (d.head<2>().norm() > 1e-6) yaw = std::atan2(d.y(), d.x());
      const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step)));
      for (int k = (i == 1 ? 0 : 1); k <= n; ++k) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translate(a + d * (static_cast<double>(k) / n) + Eigen::Vector3d(0, 0, mount));
        pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
        coverage.add(
            map.update(algorithms::pushed_beyond_surface(engine.scan(pose, model), so.hit_push_m)),
            map);
      }
    }
  }
  return coverage.coverage();
}

}  // namespace

Ceiling compute_ceiling(const std::string& scene_name, std::uint64_t scene_seed, double energy,
                        double time_s, const std::string& sensor, const RunOptions& o) {
  const scenarios::Scene scene = scenarios::load_scene(scene_name, scene_seed);
  const double voxel_m = o.explorer.stack.map.resolution_m;
  const SensorChoice choice =
      choose_sensor(sensor.empty() ? scene.default_sensor : sensor, "", voxel_m);
  const scenarios::GroundTruth truth =
      scenarios::compute_ground_truth(scene, {.resolution_m = voxel_m});
  const scenarios::World world(scene.mesh);
  auto engine = make_sensor_engine(choice, world, scene.mesh);
  const vehicle::VehicleParams& p = o.vehicle;
  Ceiling c;
  for (const Modality m : {Modality::kAerial, Modality::kTerrestrial}) {
    const bool air = m == Modality::kAerial;
    const double v = air ? p.max_speed_aerial_mps : p.max_speed_terrestrial_mps;
    const double power = air ? p.power_aerial : p.power_terrestrial;
    const double transitions = air ? p.transition_time_s() : 0.0;
    // The budget as a length: the tighter of T and E / P, less the take-off and landing.
    const double max_length = v * (std::min(time_s, energy / power) - transitions);
    CeilingResult& r = air ? c.aerial : c.terrestrial;
    r.modality = m;
    if (max_length <= 0) continue;
    // The best of a family of tours: waypoint lattices from dense (every room thoroughly) to
    // sparse (more ground per metre where the budget is short).
    for (const double spacing : {2.5, 3.5, 4.5, 6.0}) {
      CeilingRouteOptions ro;
      ro.waypoint_spacing_m = spacing;
      const CeilingRoute route = budget_ceiling_route(scene, truth, m, p, max_length, ro);
      if (route.points.size() < 2) continue;
      const double cov = route_coverage({{&route, v}}, truth, scene, *engine, choice.model, o);
      if (cov <= r.coverage) continue;
      r.coverage = cov;
      r.length_m = route.length_m();
      r.time_s = r.length_m / v + transitions;
      r.energy = power * r.time_s;
      r.waypoint_spacing_m = spacing;
    }
  }
  // Bimodal: roll home's floor with a share of the budget (back home), then fly the rest, each
  // part on the lattice that did best for its modality alone (4.5 m where that found nothing).
  const double ground_spacing =
      c.terrestrial.waypoint_spacing_m > 0 ? c.terrestrial.waypoint_spacing_m : 4.5;
  const double air_spacing = c.aerial.waypoint_spacing_m > 0 ? c.aerial.waypoint_spacing_m : 4.5;
  const double vt = p.max_speed_terrestrial_mps, va = p.max_speed_aerial_mps;
  c.bimodal.modality = Modality::kAerial;
  for (const double share : {0.3, 0.5, 0.7}) {
    const CeilingRoute ground =
        budget_ceiling_route(scene, truth, Modality::kTerrestrial, p,
                             vt * share * std::min(time_s, energy / p.power_terrestrial),
                             CeilingRouteOptions{.waypoint_spacing_m = ground_spacing});
    if (ground.points.size() < 2) continue;
    const double t_ground = ground.length_m() / vt, e_ground = p.power_terrestrial * t_ground;
    const double air_length =
        va *
        (std::min(time_s - t_ground, (energy - e_ground) / p.power_aerial) - p.transition_time_s());
    if (air_length <= 0) continue;
    const CeilingRoute air =
        budget_ceiling_route(scene, truth, Modality::kAerial, p, air_length,
                             CeilingRouteOptions{.waypoint_spacing_m = air_spacing});
    if (air.points.size() < 2) continue;
    const double cov =
        route_coverage({{&ground, vt}, {&air, va}}, truth, scene, *engine, choice.model, o);
    if (cov <= c.bimodal.coverage) continue;
    CeilingResult& r = c.bimodal;
    r.coverage = cov;
    r.length_m = ground.length_m() + air.length_m();
    const double t_air = air.length_m() / va + p.transition_time_s();
    r.time_s = t_ground + t_air;
    r.energy = e_ground + p.power_aerial * t_air;
    r.waypoint_spacing_m = share;  // for the bimodal route: the rolled share of the budget
  }
  return c;
}

std::string ceiling_csv_header() {
  return "scene,scene_seed,energy_budget,time_budget,route,coverage,length_m,time_s,energy\n";
}

std::string ceiling_csv_rows(const std::string& scene, std::uint64_t scene_seed, double energy,
                             double time_s, const Ceiling& c) {
  std::string out;
  const auto line = [&](const char* name, const CeilingResult& r) {
    out += csv_line({scene, std::to_string(scene_seed), csv_number(energy), csv_number(time_s),
                     name, csv_number(r.coverage), csv_number(r.length_m), csv_number(r.time_s),
                     csv_number(r.energy)}) +
           "\n";
  };
  line("aerial", c.aerial);
  line("terrestrial", c.terrestrial);
  line("bimodal", c.bimodal);
  line("ceiling", c.best());
  return out;
}

int run_ceiling_command(const CeilingCommandOptions& o) {
  if (!(o.energy > 0) || !std::isfinite(o.energy))
    throw scenarios::InputError("command line", "--energy", "must be a finite number > 0");
  if (!(o.time > 0) || !std::isfinite(o.time))
    throw scenarios::InputError("command line", "--time", "must be a finite number > 0");
  const Ceiling c = compute_ceiling(o.scene, o.scene_seed, o.energy, o.time, o.sensor);
  std::printf("%s%s", ceiling_csv_header().c_str(),
              ceiling_csv_rows(o.scene, o.scene_seed, o.energy, o.time, c).c_str());
  return 0;
}

namespace {

struct CeilingCell {
  std::string scene;
  std::uint64_t scene_seed;
  double energy, time_s;
  [[nodiscard]] std::string rows() const {
    return ceiling_csv_rows(scene, scene_seed, energy, time_s,
                            compute_ceiling(scene, scene_seed, energy, time_s));
  }
};

/// The cells' rows computed `jobs` at a time in forked children, each writing its rows to a
/// file of `parts`; in cell order.
std::vector<std::string> rows_in_children(const std::vector<CeilingCell>& cells, int jobs,
                                          const std::filesystem::path& parts) {
  namespace fs = std::filesystem;
  fs::create_directories(parts);
  std::vector<std::string> rows(cells.size());
  struct Running {
    std::size_t cell;
    std::unique_ptr<ChildProcess> child;
  };
  std::vector<Running> running;
  auto finish = [&](Running& r, const ChildOutcome& outcome) {
    const fs::path log = parts / (std::to_string(r.cell) + ".log");
    const CeilingCell& c = cells[r.cell];
    if (!outcome.ok())
      throw std::runtime_error("ceiling of " + c.scene + " E" + std::to_string(c.energy) + " T" +
                               std::to_string(c.time_s) + ": " + outcome.describe() + ": " +
                               tail_of_file(log));
    rows[r.cell] = read_text(parts / (std::to_string(r.cell) + ".csv"));
  };
  std::size_t next = 0;
  auto run_all = [&] {
    while (next < cells.size() || !running.empty()) {
      while (next < cells.size() && static_cast<int>(running.size()) < jobs) {
        const std::size_t k = next++;
        const fs::path out = parts / (std::to_string(k) + ".csv");
        auto body = [&cells, k, out]() {
          try {
            write_file_atomically(out, cells[k].rows());
          } catch (const std::exception& e) {  // into the child's log, for the parent's message
            std::fprintf(stderr, "%s\n", e.what());
            return 2;
          }
          return 0;
        };
        running.push_back({k, std::make_unique<ChildProcess>(
                                  body, parts / (std::to_string(k) + ".log"),
                                  ChildLimits{.wall_s = 3600, .memory_mb = 0})});
      }
      bool ended = false;
      for (std::size_t i = 0; i < running.size(); ++i) {
        if (const auto outcome = running[i].child->poll()) {
          finish(running[i], *outcome);
          running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
          ended = true;
          break;
        }
      }
      if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  };
  try {
    run_all();
  } catch (...) {
    running.clear();  // each child killed and reaped (ChildProcess)
    fs::remove_all(parts);
    throw;
  }
  fs::remove_all(parts);
  return rows;
}

}  // namespace

void write_ceilings(const std::filesystem::path& report_dir, int jobs) {
  const CsvTable t = parse_csv(read_text(report_dir / "cells.csv"));
  const int scene = t.column("scene"), seed = t.column("scene_seed"), e = t.column("energy"),
            tm = t.column("time");
  if (scene < 0 || e < 0 || tm < 0) return;
  std::set<std::tuple<std::string, std::string, std::string, std::string>> done;
  std::vector<CeilingCell> cells;
  for (const auto& row : t.rows) {
    const std::string s = row[scene], k = seed >= 0 && !row[seed].empty() ? row[seed] : "1";
    if (!done.insert({s, k, row[e], row[tm]}).second) continue;
    cells.push_back({s, std::stoull(k), std::stod(row[e]), std::stod(row[tm])});
  }
  std::string out = ceiling_csv_header();
  if (jobs > 1 && cells.size() > 1) {
    for (const std::string& rows : rows_in_children(cells, jobs, report_dir / ".ceiling-parts"))
      out += rows;
  } else {
    for (const CeilingCell& c : cells) out += c.rows();
  }
  write_file_atomically(report_dir / "ceiling.csv", out);
}

}  // namespace tabv::harness
