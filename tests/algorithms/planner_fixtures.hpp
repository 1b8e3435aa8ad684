#pragma once
// Synthetic viewpoint groups and a world in which the cost model of eq. (3)-(4) is the truth,
// for the decision-layer tests (issue 4).

#include <Eigen/Core>
#include <vector>

#include "algorithms/cost/cost_model.hpp"
#include "algorithms/cost/path_estimator.hpp"
#include "algorithms/planner/decision_context.hpp"
#include "algorithms/planner/planner.hpp"
#include "algorithms/viewpoint/viewpoint.hpp"

namespace tabv::algorithms::test {

inline Viewpoint viewpoint(double x, double y, double z, vehicle::Modality m, int ig,
                           double yaw = 0.0) {
  Viewpoint v;
  v.position = Eigen::Vector3d(x, y, z);
  v.yaw_rad = yaw;
  v.modality = m;
  v.ig = ig;
  v.gain = ig;
  return v;
}

inline Viewpoint aerial(double x, double y, double z, int ig) {
  return viewpoint(x, y, z, vehicle::Modality::kAerial, ig);
}
inline Viewpoint ground(double x, double y, int ig) {
  return viewpoint(x, y, 0.25, vehicle::Modality::kTerrestrial, ig);
}

inline ViewpointGroup group(int id, std::vector<Viewpoint> as, std::vector<Viewpoint> hs) {
  ViewpointGroup g;
  g.cluster_id = id;
  g.as = std::move(as);
  g.hs = std::move(hs);
  update_means(g);
  return g;
}

inline ExplorationState state_of(const std::vector<ViewpointGroup>& groups,
                                 const PathEstimator& paths, const ViewPose& robot,
                                 const Budget& total) {
  ExplorationState s;
  s.groups = groups;
  s.robot = robot;
  s.paths = &paths;
  s.total = total;
  return s;
}

/// The outcome of executing a planner in the cost-model world.
struct WorldRun {
  bool covered_all = false;
  bool returned_home = false;
  bool exhausted = false;  ///< energy ran out (on a move or on the way home)
  Budget left;
  int decisions = 0;
  DecisionReason exit = DecisionReason::kExplore;
  std::vector<vehicle::Modality> travel;  ///< the modality of each executed move
  std::vector<int> visited_clusters;
};

/// Runs `planner` from `start` with budget `total` until it returns home or energy runs out.
/// Each goto moves to the goal at the cost model's cost (path lengths from `paths`, in the
/// decision's travel modality) and covers the goal's cluster; the return costs the
/// conservative way home of `paths` (eq. 3-4 over its recorded stretches).
inline WorldRun execute(Planner& planner, std::vector<ViewpointGroup> groups,
                        const PathEstimator& paths, ViewPose start, const Budget& total,
                        int max_decisions = 200) {
  const CostModel model;
  WorldRun run;
  run.left = total;
  ViewPose robot = start;
  for (; run.decisions < max_decisions; ++run.decisions) {
    const Decision d = planner.decide(state_of(groups, paths, robot, total), run.left);
    if (!d.is_goto()) {
      run.exit = d.reason;
      const Cost back = return_cost(paths.return_home(robot.position), model);
      run.left.energy -= back.energy;
      run.left.time_s -= back.time_s;
      run.exhausted = run.left.energy < 0.0;
      run.returned_home = !run.exhausted;
      break;
    }
    const PlannedStep& goal = d.goal();
    const CostModality m = to_cost_modality(goal.travel_modality);
    const Cost move = model.move(paths.length(robot.position, goal.viewpoint.position, m),
                                 yaw_difference(robot.yaw_rad, goal.viewpoint.yaw_rad), m);
    run.left.energy -= move.energy;
    run.left.time_s -= move.time_s;
    run.travel.push_back(goal.travel_modality);
    if (run.left.energy < 0.0) {
      run.exhausted = true;
      break;
    }
    robot = goal.viewpoint.pose();
    run.visited_clusters.push_back(goal.cluster_id);
    groups.erase(groups.begin() + goal.group_index);  // visiting covers the cluster
  }
  run.covered_all = groups.empty();
  return run;
}

}  // namespace tabv::algorithms::test
