#include "algorithms/viewpoint/viewpoint_generator.hpp"

#include <cmath>
#include <utility>

#include "algorithms/viewpoint/coverage_greedy.hpp"
#include "algorithms/viewpoint/raw_viewpoints.hpp"

namespace tabv::algorithms {
namespace {

/// Scores positions and keeps those that see enough of the cluster.
void score(const VisibilityEvaluator& visibility, const std::vector<Eigen::Vector3d>& positions,
           vehicle::Modality modality, const FrontierCluster& cluster,
           const CoverageTargets& targets, int min_visible,
           std::vector<ViewpointCoverage>& out) {
  for (const Eigen::Vector3d& p : positions) {
    const Eigen::Vector3d to_mean = cluster.mean - p;
    const double reference_yaw = std::atan2(to_mean.y(), to_mean.x());
    ViewpointCoverage c = visibility.evaluate(p, modality, targets, reference_yaw);
    if (c.viewpoint.ig >= min_visible && c.viewpoint.ig > 0) out.push_back(std::move(c));
  }
}

/// Appends the picked candidates, with their gains, to a strategy's viewpoints.
void append(const std::vector<ViewpointCoverage>& pool, const std::vector<GreedyPick>& picks,
            std::vector<Viewpoint>& out) {
  for (const GreedyPick& pick : picks) {
    Viewpoint v = pool[pick.candidate].viewpoint;
    v.gain = pick.gain;
    out.push_back(v);
  }
}

}  // namespace

ViewpointGenerator::ViewpointGenerator(const OccupancyGrid& grid, const ViewpointWorld& world,
                                       const vehicle::SensorModel& sensor,
                                       const ViewpointOptions& options)
    : grid_(grid), world_(world), options_(options), visibility_(grid, sensor, options) {}

RawViewpoints ViewpointGenerator::raw_viewpoints(const FrontierCluster& cluster) const {
  RawViewpoints raw;
  raw.targets = make_targets(grid_, cluster, options_);
  score(visibility_, sample_terrestrial_positions(grid_, world_, cluster, options_),
        vehicle::Modality::kTerrestrial, cluster, raw.targets, options_.min_visible_cells,
        raw.ground);
  score(visibility_, sample_aerial_positions(grid_, world_, cluster, options_),
        vehicle::Modality::kAerial, cluster, raw.targets, options_.min_visible_cells, raw.air);
  return raw;
}

ViewpointGroup ViewpointGenerator::select(int cluster_id, const RawViewpoints& raw) const {
  const GreedyStop stop{options_.coverage_target, options_.min_gain_fraction};
  const std::span<const std::int32_t> weights = raw.targets.weights;
  ViewpointGroup group;
  group.cluster_id = cluster_id;

  // AS (lines 4-12). Taken aerial viewpoints are flagged in `air_taken` (line 12).
  std::vector<std::uint8_t> air_taken(raw.air.size(), 0);
  CoverageState as_state = CoverageState::empty_for(raw.targets);
  append(raw.air, greedy_cover(raw.air, weights, stop, as_state, &air_taken), group.as);

  // HS (lines 13-28): terrestrial first, then aerial from the coverage reached so far.
  CoverageState hs_state = CoverageState::empty_for(raw.targets);
  append(raw.ground, greedy_cover(raw.ground, weights, stop, hs_state), group.hs);
  if (!options_.hs_excludes_as_viewpoints) air_taken.assign(raw.air.size(), 0);
  append(raw.air, greedy_cover(raw.air, weights, stop, hs_state, &air_taken), group.hs);

  update_means(group);
  return group;
}

}  // namespace tabv::algorithms
