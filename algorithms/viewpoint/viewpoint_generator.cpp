#include "algorithms/viewpoint/viewpoint_generator.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "algorithms/viewpoint/coverage_greedy.hpp"
#include "algorithms/viewpoint/lazy_greedy.hpp"
#include "algorithms/viewpoint/raw_viewpoints.hpp"

namespace tabv::algorithms {
namespace {

/// The direction from `p` to the cluster mean: where the yaw search starts.
double reference_yaw(const FrontierCluster& cluster, const Eigen::Vector3d& p) {
  const Eigen::Vector3d to_mean = cluster.mean - p;
  return std::atan2(to_mean.y(), to_mean.x());
}

/// Scores positions and keeps those that see enough of the cluster.
void score(const VisibilityEvaluator& visibility, const std::vector<Eigen::Vector3d>& positions,
           vehicle::Modality modality, const FrontierCluster& cluster,
           const CoverageTargets& targets, int min_visible, std::vector<ViewpointCoverage>& out) {
  for (const Eigen::Vector3d& p : positions) {
    ViewpointCoverage c = visibility.evaluate(p, modality, targets, reference_yaw(cluster, p));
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

/// A lazily scored pool of positions.
LazyPool lazy_pool(const VisibilityEvaluator& visibility, const CoverageTargets& targets,
                   vehicle::Modality modality, std::vector<Eigen::Vector3d> positions,
                   const FrontierCluster& cluster, int min_visible) {
  std::vector<double> yaws;
  yaws.reserve(positions.size());
  for (const Eigen::Vector3d& p : positions) yaws.push_back(reference_yaw(cluster, p));
  return LazyPool(visibility, targets, modality, std::move(positions), std::move(yaws),
                  min_visible);
}

/// Appends the lazily picked candidates, with their gains, to a strategy's viewpoints.
void append(LazyPool& pool, const std::vector<GreedyPick>& picks, std::vector<Viewpoint>& out) {
  for (const GreedyPick& pick : picks) {
    Viewpoint v = pool.evaluated(pick.candidate)->viewpoint;
    v.gain = pick.gain;
    out.push_back(v);
  }
}

}  // namespace

ViewpointGenerator::ViewpointGenerator(const OccupancyGrid& grid, const ViewpointWorld& world,
                                       const vehicle::SensorModel& sensor,
                                       const ViewpointOptions& options)
    : grid_(grid), world_(world), options_(options), visibility_(grid, sensor, options) {}

double ViewpointGenerator::terrestrial_view_dz_m() const {
  const vehicle::SensorModel& s = visibility_.sensor(vehicle::Modality::kTerrestrial);
  return s.max_range_m * std::tan(0.5 * s.v_fov_deg * std::numbers::pi / 180.0);
}

RawViewpoints ViewpointGenerator::raw_viewpoints(const FrontierCluster& cluster) const {
  RawViewpoints raw;
  raw.targets = make_targets(grid_, cluster, options_);
  score(visibility_,
        sample_terrestrial_positions(grid_, world_, cluster, options_, terrestrial_view_dz_m()),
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

ViewpointGroup ViewpointGenerator::generate(const FrontierCluster& cluster,
                                            GenerationStats* stats) const {
  // select(raw_viewpoints(cluster)) with the rays of each candidate cast only when the lazy
  // greedy needs them (lazy_greedy.hpp): the same group, tested against the eager path.
  const CoverageTargets targets = make_targets(grid_, cluster, options_);
  LazyPool ground = lazy_pool(
      visibility_, targets, vehicle::Modality::kTerrestrial,
      sample_terrestrial_positions(grid_, world_, cluster, options_, terrestrial_view_dz_m()),
      cluster, options_.min_visible_cells);
  LazyPool air = lazy_pool(visibility_, targets, vehicle::Modality::kAerial,
                           sample_aerial_positions(grid_, world_, cluster, options_), cluster,
                           options_.min_visible_cells);
  const GreedyStop stop{options_.coverage_target, options_.min_gain_fraction};
  ViewpointGroup group;
  group.cluster_id = cluster.id;

  std::vector<std::uint8_t> air_taken(air.size(), 0);  // AS, lines 4-12
  CoverageState as_state = CoverageState::empty_for(targets);
  append(air, lazy_greedy_cover(air, stop, as_state, &air_taken), group.as);

  CoverageState hs_state = CoverageState::empty_for(targets);  // HS, lines 13-28
  append(ground, lazy_greedy_cover(ground, stop, hs_state), group.hs);
  if (!options_.hs_excludes_as_viewpoints) air_taken.assign(air.size(), 0);
  append(air, lazy_greedy_cover(air, stop, hs_state, &air_taken), group.hs);

  update_means(group);
  if (stats != nullptr) {
    stats->candidates = ground.size() + air.size();
    stats->evaluated = ground.evaluations() + air.evaluations();
  }
  return group;
}

}  // namespace tabv::algorithms
