#include "algorithms/viewpoint/lazy_greedy.hpp"

#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace tabv::algorithms {

LazyPool::LazyPool(const VisibilityEvaluator& visibility, const CoverageTargets& targets,
                   vehicle::Modality modality, std::vector<Eigen::Vector3d> positions,
                   std::vector<double> reference_yaws, int min_visible)
    : visibility_(visibility),
      targets_(targets),
      modality_(modality),
      positions_(std::move(positions)),
      reference_yaws_(std::move(reference_yaws)),
      min_visible_(min_visible) {
  if (reference_yaws_.size() != positions_.size())
    throw std::invalid_argument("LazyPool: " + std::to_string(reference_yaws_.size()) +
                                " reference yaws for " + std::to_string(positions_.size()) +
                                " positions");
  fov_windows_.resize(positions_.size());
  for (std::size_t i = 0; i < positions_.size(); ++i)
    visibility_.fov_windows(positions_[i], modality_, targets_, fov_windows_[i]);
  scored_.resize(positions_.size());
  done_.assign(positions_.size(), 0);
  coarse_bound_.assign(positions_.size(), 0);
  for (std::size_t i = 0; i < positions_.size(); ++i)
    for (const YawWindow& w : fov_windows_[i])
      coarse_bound_[i] += targets_.weights[static_cast<std::size_t>(w.target)];
}

std::int32_t LazyPool::gain_bound(std::size_t i, const CoverageState& state) {
  if (done_[i] != 0) {
    return scored_[i] ? marginal_gain(*scored_[i], targets_.weights, state) : 0;
  }
  scratch_.clear();
  for (const YawWindow& w : fov_windows_[i])
    if (state.covered[static_cast<std::size_t>(w.target)] == 0) scratch_.push_back(w);
  return visibility_.choose_yaw(scratch_, modality_, targets_.weights, reference_yaws_[i]).ig;
}

const ViewpointCoverage* LazyPool::evaluated(std::size_t i) {
  if (done_[i] == 0) {
    done_[i] = 1;
    ++evaluations_;
    std::vector<YawWindow> windows = fov_windows_[i];
    visibility_.keep_in_sight(positions_[i], targets_, windows);
    ViewpointCoverage c =
        visibility_.coverage_from(positions_[i], modality_, windows, targets_, reference_yaws_[i]);
    if (c.viewpoint.ig >= min_visible_ && c.viewpoint.ig > 0) scored_[i] = std::move(c);
  }
  return scored_[i] ? &*scored_[i] : nullptr;
}

std::vector<GreedyPick> lazy_greedy_cover(LazyPool& pool, const GreedyStop& stop,
                                          CoverageState& state,
                                          std::vector<std::uint8_t>* excluded) {
  if (excluded != nullptr && excluded->size() != pool.size())
    throw std::invalid_argument("lazy_greedy_cover: " + std::to_string(excluded->size()) +
                                " exclusion flags for " + std::to_string(pool.size()) +
                                " candidates");
  // Entry: a bound on a candidate's gain, valid since pick `version`, of a tier: 0 the coarse
  // bound (no yaw, nothing covered), 1 gain_bound (best yaw over the uncovered targets, no
  // rays), 2 the exact gain. Max-queue by bound, then lower index.
  struct Entry {
    std::int32_t bound;
    std::size_t index;
    int version;
    int tier;
  };
  auto lower = [](const Entry& a, const Entry& b) {
    return a.bound != b.bound ? a.bound < b.bound : a.index > b.index;
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(lower)> queue(lower);
  // Start from bounds valid for any coverage (gains only shrink as coverage grows): current
  // only if nothing is covered yet (version 0), else refreshed on reaching the top (-1).
  const int start_version = state.covered_weight == 0 ? 0 : -1;
  for (std::size_t i = 0; i < pool.size(); ++i) {
    if (excluded != nullptr && (*excluded)[i] != 0) continue;
    if (pool.is_evaluated(i)) {
      const ViewpointCoverage* c = pool.evaluated(i);
      if (c != nullptr) queue.push({c->viewpoint.ig, i, start_version, 2});
    } else {
      queue.push({pool.coarse_bound(i), i, start_version, 0});
    }
  }

  std::vector<GreedyPick> picks;
  const double min_gain = stop.min_gain_fraction * state.total_weight;
  int version = 0;
  while (state.fraction() < stop.coverage_target && !queue.empty()) {  // Alg. 1 line 6
    const Entry top = queue.top();
    // Every other gain is at most its bound <= top.bound: nothing can pass the threshold.
    if (top.bound <= 0 || top.bound < min_gain) break;  // line 8
    queue.pop();
    if (top.tier < 2 && (top.version != version || top.tier == 0)) {  // tighten, no rays
      queue.push({pool.gain_bound(top.index, state), top.index, version, 1});
      continue;
    }
    if (top.tier == 1 || top.version != version) {  // exact gain: rays cast here, once
      const ViewpointCoverage* c = pool.evaluated(top.index);
      if (c == nullptr) continue;  // sees too little: dropped
      queue.push({marginal_gain(*c, pool.targets().weights, state), top.index, version, 2});
      continue;
    }
    // An exact, current gain on top: the largest, lowest index among equals (line 7).
    const ViewpointCoverage& c = *pool.evaluated(top.index);
    picks.push_back({top.index, top.bound});  // line 10
    for (const std::int32_t t : c.visible) {  // line 11
      const auto i = static_cast<std::size_t>(t);
      if (state.covered[i] == 0) {
        state.covered[i] = 1;
        state.covered_weight += pool.targets().weights[i];
      }
    }
    if (excluded != nullptr) (*excluded)[top.index] = 1;  // line 12
    ++version;
  }
  return picks;
}

}  // namespace tabv::algorithms
