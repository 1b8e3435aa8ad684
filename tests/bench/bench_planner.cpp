// Decision time against the number of frontier clusters (Supp. Figs. 11 and 14), one core:
// bm-mcts at 10, 100 and 1000 iterations, nbv, tsp (up to its cap) and fuel, on synthetic
// instances (clusters scattered over a 40 x 40 m two-level area, straight-line path
// estimates). Targets (issue 4): bm-mcts 10 iterations at 100 clusters < 5 ms, 1000
// iterations < 200 ms, growth at most linear in clusters at a fixed iteration budget.
//
// The *Map families decide on large_two_story's recorded map (bench/house_map.hpp) through the
// map's own path service, in steady state (decide_on_house: 3 new clusters per decision, the
// rest cached as each system caches): bm-mcts with its topo-graph estimates, fuel with FUEL's
// search between every pair of cluster viewpoints (FuelOptions::pairwise_search): Supp.
// Fig. 11's comparison, cost matrix included.
//
//   build-h5/bench_planner --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>
#include <vector>

#include "algorithms/cost/euclidean_path_estimator.hpp"
#include "algorithms/planner/planner_registry.hpp"
#include "bench/house_map.hpp"

namespace tabv::algorithms {
namespace {

/// n clusters, each with 2-3 aerial viewpoints (AS) and 1-2 terrestrial viewpoints topped up
/// by one aerial (HS); a quarter of the area is an elevated platform the wheels cannot reach,
/// whose clusters have no terrestrial viewpoint.
std::vector<ViewpointGroup> synthetic_groups(int n, std::uint64_t seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> xy(-20.0, 20.0);
  std::uniform_real_distribution<double> off(-1.5, 1.5);
  std::uniform_real_distribution<double> yaw(-3.14, 3.14);
  std::uniform_int_distribution<int> ig(15, 300);
  std::uniform_int_distribution<int> count(1, 2);
  auto vp = [&](double x, double y, double z, vehicle::Modality m) {
    Viewpoint v;
    v.position = {x, y, z};
    v.yaw_rad = yaw(gen);
    v.modality = m;
    v.ig = ig(gen);
    v.gain = v.ig;
    return v;
  };
  std::vector<ViewpointGroup> groups;
  for (int g = 0; g < n; ++g) {
    ViewpointGroup group;
    group.cluster_id = g;
    const double cx = xy(gen), cy = xy(gen);
    const bool elevated = cx > 10.0 && cy > 0.0;
    const int as = 1 + count(gen);
    for (int k = 0; k < as; ++k)
      group.as.push_back(vp(cx + off(gen), cy + off(gen), 1.5, vehicle::Modality::kAerial));
    if (!elevated) {
      const int hs = count(gen);
      for (int k = 0; k < hs; ++k)
        group.hs.push_back(vp(cx + off(gen), cy + off(gen), 0.25, vehicle::Modality::kTerrestrial));
    }
    group.hs.push_back(vp(cx + off(gen), cy + off(gen), 1.5, vehicle::Modality::kAerial));
    update_means(group);
    groups.push_back(std::move(group));
  }
  return groups;
}

EuclideanPathEstimator synthetic_paths() {
  EuclideanPathOptions o;
  o.terrestrial_blocked.emplace_back(Eigen::Vector2d(10, 0), Eigen::Vector2d(20, 20));
  return EuclideanPathEstimator(o);
}

void decide(benchmark::State& st, const char* name, int iterations) {
  const int clusters = static_cast<int>(st.range(0));
  const std::vector<ViewpointGroup> groups = synthetic_groups(clusters, 1);
  const EuclideanPathEstimator paths = synthetic_paths();
  PlannerOptions o;
  o.bm_mcts.iterations = iterations;
  o.tsp.max_clusters = 12;
  auto planner = make_planner(name, o);
  ExplorationState s;
  s.groups = groups;
  s.robot = {{0.5, 0.5, 0.25}, 0.0};
  s.paths = &paths;
  s.total = {5000, 3000};
  long long nodes = 0;
  for (auto _ : st) {
    const Decision d = planner->decide(s, s.total);
    benchmark::DoNotOptimize(d.branch.data());
    nodes = d.diagnostics.nodes;
  }
  st.counters["nodes"] = static_cast<double>(nodes);
  st.counters["clusters"] = clusters;
}

/// Clusters on the house map: each at a recorded pose (in a seeded order), 2-3 AS viewpoints
/// and one HS aerial viewpoint within 1 m of it, each free in the aerial view (the pose itself
/// when no offset is).
class HouseClusters {
 public:
  explicit HouseClusters(std::uint64_t seed) : gen_(seed) {
    order_.resize(bench::recording().scans.size());
    for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
    std::shuffle(order_.begin(), order_.end(), gen_);
  }

  ViewpointGroup make() {
    const Eigen::Vector3d at =
        bench::recording().scans[order_[next_ % order_.size()]].sensor_pose.translation();
    ViewpointGroup group;
    group.cluster_id = next_++;
    const int as = 2 + static_cast<int>(gen_() % 2);
    for (int k = 0; k < as; ++k) group.as.push_back(viewpoint(at));
    group.hs.push_back(viewpoint(at));
    update_means(group);
    return group;
  }

 private:
  Viewpoint viewpoint(const Eigen::Vector3d& at) {
    std::uniform_real_distribution<double> off(-1.0, 1.0), yaw(-3.14, 3.14);
    std::uniform_int_distribution<int> ig(15, 300);
    Viewpoint v;
    v.position = at;
    for (int tries = 0; tries < 20; ++tries) {
      const Eigen::Vector3d p = at + Eigen::Vector3d(off(gen_), off(gen_), 0.3 * off(gen_));
      if (bench::model().views->aerial_free(p)) {
        v.position = p;
        break;
      }
    }
    v.yaw_rad = yaw(gen_);
    v.modality = vehicle::Modality::kAerial;
    v.ig = ig(gen_);
    v.gain = v.ig;
    return v;
  }

  std::mt19937_64 gen_;
  std::vector<std::size_t> order_;
  int next_ = 0;
};

/// Clusters replaced per decision in the house families: a decision during exploration sees a
/// few new clusters (the ones the last scans changed); the others keep their cached paths.
constexpr int kNewClustersPerDecision = 3;

/// One decision per iteration on the house map in steady state: the planner and the path
/// service persist (their caches are each system's own: FUEL's cost lists per cluster pair,
/// bm-mcts's group paths updated per new cluster, Supp. 5), and before each decision
/// kNewClustersPerDecision clusters are replaced by new ones, invalidated as the exploration
/// stack does.
void decide_on_house(benchmark::State& st, const char* name, int iterations) {
  const int clusters = static_cast<int>(st.range(0));
  const bench::Model& m = bench::model();
  HouseClusters make(1);
  std::vector<ViewpointGroup> groups;
  for (int g = 0; g < clusters; ++g) groups.push_back(make.make());
  ExplorationState s;
  s.groups = groups;
  MapPathEstimator paths(*m.views, *m.graph, PathEstimateOptions{.home = bench::recording().home});
  PlannerOptions o;
  o.bm_mcts.iterations = iterations;
  auto planner = make_planner(name, o);
  s.robot = {bench::recording().home + Eigen::Vector3d(0, 0, 1.0), 0.0};
  s.home = bench::recording().home;
  s.paths = &paths;
  s.total = {5000, 3000};
  (void)planner->decide(s, s.total);  // the first decision computes every path: not timed
  long long nodes = 0;
  int replaced = 0;
  for (auto _ : st) {
    st.PauseTiming();
    for (int k = 0; k < kNewClustersPerDecision; ++k, ++replaced) {
      ViewpointGroup& old = groups[replaced % clusters];
      paths.invalidate_cluster(old.cluster_id);
      old = make.make();
    }
    st.ResumeTiming();
    const Decision d = planner->decide(s, s.total);
    benchmark::DoNotOptimize(d.branch.data());
    nodes = d.diagnostics.nodes;
  }
  st.counters["nodes"] = static_cast<double>(nodes);
  st.counters["clusters"] = clusters;
  st.SetLabel(m.label);
}

void ClusterCounts(benchmark::internal::Benchmark* b) {
  for (int n : {10, 20, 50, 100, 200}) b->Arg(n);
  b->Unit(benchmark::kMillisecond);
}

void BM_BmMcts10(benchmark::State& st) { decide(st, "bm-mcts", 10); }
void BM_BmMcts100(benchmark::State& st) { decide(st, "bm-mcts", 100); }
void BM_BmMcts1000(benchmark::State& st) { decide(st, "bm-mcts", 1000); }
void BM_Nbv(benchmark::State& st) { decide(st, "nbv", 0); }
void BM_Fuel(benchmark::State& st) { decide(st, "fuel", 0); }
void BM_Tsp(benchmark::State& st) { decide(st, "tsp", 0); }

void BM_BmMcts10Map(benchmark::State& st) { decide_on_house(st, "bm-mcts", 10); }
void BM_FuelMap(benchmark::State& st) { decide_on_house(st, "fuel", 0); }

BENCHMARK(BM_BmMcts10)->Apply(ClusterCounts);
BENCHMARK(BM_BmMcts10Map)->Apply(ClusterCounts);
BENCHMARK(BM_FuelMap)->Apply(ClusterCounts);
BENCHMARK(BM_BmMcts100)->Apply(ClusterCounts);
BENCHMARK(BM_BmMcts1000)->Apply(ClusterCounts);
BENCHMARK(BM_Nbv)->Apply(ClusterCounts);
BENCHMARK(BM_Fuel)->Apply(ClusterCounts);
// 2^n assignments, each with its own Held-Karp tour: up to the cap raised to 12.
BENCHMARK(BM_Tsp)->DenseRange(4, 12, 2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace tabv::algorithms

BENCHMARK_MAIN();
