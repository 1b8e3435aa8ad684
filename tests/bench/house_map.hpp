#pragma once
// The mid-exploration map of large_two_story shared by the path and planner benchmarks: depth
// frames recorded with the Bullet ray engine along a snake path through both storeys (an
// analytic stand-in if the scene or Bullet fails; the label says which), replayed into the
// robot's model; the topo-graph gets every pose (a node every metre), rolled on the ground
// floor and flown upstairs.

#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "algorithms/graph/topo_graph.hpp"
#include "algorithms/ground/ground_segments.hpp"
#include "algorithms/inflation/inflated_views.hpp"
#include "algorithms/map/occupancy_grid.hpp"
#include "algorithms/paths/map_path_estimator.hpp"
#include "algorithms/synthetic_scans.hpp"
#include "scenarios/scene_loader.hpp"
#include "scenarios/world.hpp"
#include "vehicle/bullet_ray_engine.hpp"

namespace tabv::bench {

namespace alg = tabv::algorithms;
using tabv::vehicle::Modality;
using tabv::vehicle::Scan;

struct Recording {
  std::string label;
  Eigen::AlignedBox3d box;
  std::vector<Scan> scans;
  std::vector<Modality> modality;  ///< per scan: how the robot moved there
  Eigen::Vector3d home = Eigen::Vector3d::Zero();
};

/// Sensor poses on a snake path, 0.6 m above each storey's floor, looking 0.35 rad down.
template <class Clearance>
inline void snake(Recording& rec, Clearance clearance, auto&& scan) {
  int k = 0;
  for (const double z : {0.6, 2.7}) {
    int row = 0;
    for (double y = rec.box.min().y() + 1.0; y < rec.box.max().y() - 0.5; y += 1.5, ++row)
      for (int i = 0; i <= 16; ++i) {
        const double t = (row % 2 == 0) ? i / 16.0 : 1.0 - i / 16.0;
        const Eigen::Vector3d p(rec.box.min().x() + 1.0 + t * (rec.box.sizes().x() - 2.0), y,
                                rec.box.min().z() + z);
        if (!clearance(p)) continue;
        rec.scans.push_back(scan(tabv::test::sensor_pose(p, 0.7 * k, 0.35)));
        rec.modality.push_back(z < 1.0 ? Modality::kTerrestrial : Modality::kAerial);
        ++k;
      }
  }
}

inline Recording record() {
  Recording rec;
  const auto depth = tabv::vehicle::sensor_by_name("depth");
  try {
    const auto scene = tabv::scenarios::load_scene("large_two_story", 0);
    const tabv::scenarios::World world(scene.mesh);
    tabv::vehicle::BulletRayEngine engine(world);
    rec.box = world.bounds();
    rec.home = scene.home + Eigen::Vector3d(0, 0, 0.25);
    auto clearance = [&](const Eigen::Vector3d& p) {
      for (int a = 0; a < 6; ++a) {
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[a / 2] = (a % 2) ? -1.0 : 1.0;
        const auto hit = world.cast(p, p + 40.0 * d);
        if (!hit || *hit < 0.4) return false;
      }
      return true;
    };
    snake(rec, clearance, [&](const Eigen::Isometry3d& pose) { return engine.scan(pose, depth); });
    rec.label = "large_two_story (Bullet)";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench: large_two_story unavailable (%s); analytic stand-in\n",
                 e.what());
    rec.scans.clear();
    rec.modality.clear();
    tabv::test::BoxWorld w;
    w.room = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(18, 24, 4));
    w.solids.emplace_back(Eigen::Vector3d(0, 0, 1.9), Eigen::Vector3d(6, 24, 2.1));
    w.solids.emplace_back(Eigen::Vector3d(5.9, 0, 0), Eigen::Vector3d(6.1, 11, 1.9));
    rec.box = w.room;
    rec.home = {9.0, 2.5, 0.25};
    auto clearance = [&](const Eigen::Vector3d& p) {
      for (const auto& s : w.solids)
        if (s.exteriorDistance(p) < 0.4) return false;
      return true;
    };
    snake(rec, clearance, [&](const Eigen::Isometry3d& pose) { return w.scan(pose, depth); });
    rec.label = "analytic stand-in house";
  }
  rec.label += ", " + std::to_string(rec.scans.size()) + " depth frames";
  return rec;
}

inline const Recording& recording() {
  static const Recording r = record();
  return r;
}

/// The robot's model after the whole recording.
struct Model {
  std::unique_ptr<alg::OccupancyGrid> grid;
  std::unique_ptr<alg::GroundSegments> ground;
  std::unique_ptr<alg::InflatedViews> views;
  std::unique_ptr<alg::TopoGraph> graph;
  std::unique_ptr<alg::MapPathEstimator> estimator;
  std::string label;

  explicit Model(const Recording& rec) {
    grid = std::make_unique<alg::OccupancyGrid>(rec.box);
    ground = std::make_unique<alg::GroundSegments>(*grid);
    views = std::make_unique<alg::InflatedViews>(*grid, *ground);
    graph = std::make_unique<alg::TopoGraph>(*grid);
    for (std::size_t i = 0; i < rec.scans.size(); ++i) {
      const auto mu = grid->update(rec.scans[i]);
      views->update(mu, ground->update(mu));
      graph->add_pose(rec.scans[i].sensor_pose.translation(), rec.modality[i]);
    }
    estimator = std::make_unique<alg::MapPathEstimator>(*views, *graph,
                                                        alg::PathEstimateOptions{.home = rec.home});
    label = rec.label + ", " + std::to_string(graph->size()) + " topo nodes, " +
            std::to_string(graph->edge_count()) + " edges, " +
            std::to_string(ground->valid_segment_ids().size()) + " ground segments";
  }
};

inline const Model& model() {
  static const Model m(recording());
  return m;
}

}  // namespace tabv::bench
