#include "algorithms/planner/assignment_held_karp.hpp"

#include <bit>
#include <limits>
#include <stdexcept>
#include <string>

namespace tabv::algorithms {

AssignmentHeldKarp::AssignmentHeldKarp(int k, std::span<const double> between,
                                       std::span<const double> home)
    : k_(k) {
  if (k < 0 || k > kMaxGroups)
    throw std::invalid_argument("assignment Held-Karp over " + std::to_string(k) +
                                " groups: at most " + std::to_string(kMaxGroups));
  const auto kk = static_cast<std::size_t>(k);
  if (between.size() != 4 * kk * kk || home.size() != 2 * kk)
    throw std::invalid_argument("assignment Held-Karp: " + std::to_string(between.size()) +
                                " leg costs and " + std::to_string(home.size()) +
                                " home costs for " + std::to_string(k) + " groups");
  pow3_.assign(kk + 1, 1);
  for (std::size_t i = 1; i <= kk; ++i) pow3_[i] = 3 * pow3_[i - 1];
  f_.assign(pow3_[kk] * kk, std::numeric_limits<double>::infinity());
  next_.assign(f_.size(), -1);
  auto leg = [&](int i, std::uint32_t s, int j, std::uint32_t t) {
    return between[((static_cast<std::size_t>(i) * 2 + s) * kk + j) * 2 + t];
  };
  const std::uint32_t full = k == 0 ? 0u : (1u << k) - 1u;
  // As HeldKarpTable: sets in increasing numeric order (S without j is always smaller), j and
  // then the successor in increasing order, the first strict minimum kept.
  for (std::uint32_t set = 1; set <= full && k > 0; ++set) {
    for (std::uint32_t a = set;; a = (a - 1) & set) {  // every assignment within the set
      const std::size_t t = state(set, a);
      for (std::uint32_t js = set; js; js &= js - 1) {
        const int j = std::countr_zero(js);
        const std::uint32_t sj = (a >> j) & 1u;
        const std::size_t cell = t * kk + j;
        if (std::has_single_bit(set)) {
          f_[cell] = home[static_cast<std::size_t>(j) * 2 + sj];
          continue;
        }
        const std::uint32_t rest = set & ~(1u << j);
        const std::size_t tr = t - (1 + sj) * pow3_[j];
        double best = std::numeric_limits<double>::infinity();
        int arg = -1;
        for (std::uint32_t ks = rest; ks; ks &= ks - 1) {
          const int n = std::countr_zero(ks);
          const double v = leg(j, sj, n, (a >> n) & 1u) + f_[tr * kk + n];
          if (v < best) {
            best = v;
            arg = n;
          }
        }
        f_[cell] = best;
        next_[cell] = static_cast<std::int8_t>(arg);
      }
      if (a == 0) break;
    }
  }
}

std::size_t AssignmentHeldKarp::state(std::uint32_t set, std::uint32_t assignment) const {
  std::size_t t = 0;
  for (std::uint32_t bits = set; bits; bits &= bits - 1) {
    const int i = std::countr_zero(bits);
    t += (1 + ((assignment >> i) & 1u)) * pow3_[i];
  }
  return t;
}

GuidancePath AssignmentHeldKarp::best_path(std::uint32_t assignment,
                                           const GuidanceStart& start) const {
  GuidancePath path;
  path.exact = true;
  if (k_ == 0) {
    path.cost = start.cost_home;
    return path;
  }
  const auto kk = static_cast<std::size_t>(k_);
  std::size_t t = state((1u << k_) - 1u, assignment);
  double best = std::numeric_limits<double>::infinity();
  int first = -1;
  for (int j = 0; j < k_; ++j) {
    const double v = start.cost_to[j] + f_[t * kk + j];
    if (v < best) {
      best = v;
      first = j;
    }
  }
  path.cost = best;
  for (int j = first; j >= 0;) {
    path.order.push_back(j);
    const int nxt = next_[t * kk + j];
    t -= (1 + ((assignment >> j) & 1u)) * pow3_[j];  // the rest of the set
    j = nxt;
  }
  return path;
}

}  // namespace tabv::algorithms
