#include "algorithms/planner/held_karp.hpp"

#include <bit>
#include <limits>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {

void GuidanceCosts::validate() const {
  if (n < 0 || between.size() != static_cast<std::size_t>(n) * n ||
      home.size() != static_cast<std::size_t>(n)) {
    throw std::invalid_argument("guidance costs: n = " + std::to_string(n) + " but " +
                                std::to_string(between.size()) + " matrix entries and " +
                                std::to_string(home.size()) + " home costs");
  }
}

double path_cost(const GuidanceCosts& costs, const GuidanceStart& start,
                 std::span<const int> order) {
  if (order.empty()) return start.cost_home;
  double total = start.cost_to[order.front()];
  for (std::size_t k = 1; k < order.size(); ++k) total += costs.at(order[k - 1], order[k]);
  return total + costs.home[order.back()];
}

HeldKarpTable::HeldKarpTable(const GuidanceCosts& costs, std::span<const int> groups)
    : k_(static_cast<int>(groups.size())), groups_(groups.begin(), groups.end()) {
  costs.validate();
  if (k_ > kMaxGroups) {
    throw std::invalid_argument("Held-Karp table over " + std::to_string(k_) + " groups: at most " +
                                std::to_string(kMaxGroups));
  }
  local_of_.assign(costs.n, -1);
  for (int l = 0; l < k_; ++l) {
    if (groups_[l] < 0 || groups_[l] >= costs.n) {
      throw std::invalid_argument("Held-Karp table: group id " + std::to_string(groups_[l]) +
                                  " out of range");
    }
    local_of_[groups_[l]] = l;
  }
  const std::uint32_t full = (k_ == 0) ? 0u : ((1u << k_) - 1u);
  f_.assign(static_cast<std::size_t>(full + 1) * k_, std::numeric_limits<double>::infinity());
  next_.assign(f_.size(), -1);
  // Local copies keep the inner loop on contiguous memory.
  std::vector<double> c(static_cast<std::size_t>(k_) * k_);
  for (int a = 0; a < k_; ++a)
    for (int b = 0; b < k_; ++b) c[a * k_ + b] = costs.at(groups_[a], groups_[b]);
  for (int j = 0; j < k_; ++j) f_[cell(1u << j, j)] = costs.home[groups_[j]];
  // Masks in increasing numeric order: mask without j is always smaller than mask.
  for (std::uint32_t mask = 1; mask <= full && k_ > 0; ++mask) {
    if (std::has_single_bit(mask)) continue;
    for (std::uint32_t js = mask; js; js &= js - 1) {
      const int j = std::countr_zero(js);
      const std::uint32_t rest = mask & ~(1u << j);
      double best = std::numeric_limits<double>::infinity();
      int arg = -1;
      for (std::uint32_t ks = rest; ks; ks &= ks - 1) {
        const int k = std::countr_zero(ks);
        const double v = c[j * k_ + k] + f_[cell(rest, k)];
        if (v < best) {
          best = v;
          arg = k;
        }
      }
      f_[cell(mask, j)] = best;
      next_[cell(mask, j)] = static_cast<std::int8_t>(arg);
    }
  }
}

GuidancePath HeldKarpTable::best_path(const GuidanceStart& start,
                                      std::span<const int> subset) const {
  GuidancePath path;
  path.exact = true;
  std::uint32_t mask = 0;
  for (int g : subset) {
    const int l = (g >= 0 && g < static_cast<int>(local_of_.size())) ? local_of_[g] : -1;
    if (l < 0) {
      throw std::invalid_argument("Held-Karp query: group " + std::to_string(g) +
                                  " is not in the table");
    }
    mask |= 1u << l;
  }
  if (mask == 0) {
    path.cost = start.cost_home;
    return path;
  }
  double best = std::numeric_limits<double>::infinity();
  int first = -1;
  for (std::uint32_t js = mask; js; js &= js - 1) {
    const int j = std::countr_zero(js);
    const double v = start.cost_to[groups_[j]] + f_[cell(mask, j)];
    if (v < best) {
      best = v;
      first = j;
    }
  }
  path.cost = best;
  for (int j = first; j >= 0;) {
    path.order.push_back(groups_[j]);
    const int nxt = next_[cell(mask, j)];
    mask &= ~(1u << j);
    j = nxt;
  }
  return path;
}

}  // namespace tabv::algorithms
