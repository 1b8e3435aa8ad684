#include "algorithms/viewpoint/coverage_greedy.hpp"

#include <stdexcept>
#include <string>

namespace tabv::algorithms {

CoverageState CoverageState::empty_for(const CoverageTargets& targets) {
  CoverageState s;
  s.covered.assign(targets.size(), 0);
  s.total_weight = targets.total_weight;
  return s;
}

std::int32_t marginal_gain(const ViewpointCoverage& candidate,
                           std::span<const std::int32_t> weights, const CoverageState& state) {
  std::int32_t gain = 0;
  for (const std::int32_t t : candidate.visible) {
    const auto i = static_cast<std::size_t>(t);
    if (state.covered[i] == 0) gain += weights[i];
  }
  return gain;
}

std::vector<GreedyPick> greedy_cover(std::span<const ViewpointCoverage> candidates,
                                     std::span<const std::int32_t> weights, const GreedyStop& stop,
                                     CoverageState& state, std::vector<std::uint8_t>* excluded) {
  if (weights.size() != state.covered.size())
    throw std::invalid_argument("greedy_cover: " + std::to_string(weights.size()) +
                                " weights for " + std::to_string(state.covered.size()) +
                                " targets");
  if (excluded != nullptr && excluded->size() != candidates.size())
    throw std::invalid_argument("greedy_cover: " + std::to_string(excluded->size()) +
                                " exclusion flags for " + std::to_string(candidates.size()) +
                                " candidates");
  std::vector<std::uint8_t> taken_here(candidates.size(), 0);
  std::vector<GreedyPick> picks;
  const double min_gain = stop.min_gain_fraction * state.total_weight;
  while (state.fraction() < stop.coverage_target) {  // line 6
    std::int32_t best_gain = 0;
    std::size_t best = candidates.size();
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (taken_here[i] != 0 || (excluded != nullptr && (*excluded)[i] != 0)) continue;
      const std::int32_t gain = marginal_gain(candidates[i], weights, state);
      if (gain > best_gain) {  // strict: the lower index wins ties
        best_gain = gain;
        best = i;
      }
    }
    if (best == candidates.size() || best_gain < min_gain) break;  // line 8
    picks.push_back({best, best_gain});                            // line 10
    for (const std::int32_t t : candidates[best].visible) {        // line 11
      const auto i = static_cast<std::size_t>(t);
      if (state.covered[i] == 0) {
        state.covered[i] = 1;
        state.covered_weight += weights[i];
      }
    }
    taken_here[best] = 1;  // line 12
    if (excluded != nullptr) (*excluded)[best] = 1;
  }
  return picks;
}

}  // namespace tabv::algorithms
