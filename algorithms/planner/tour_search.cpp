#include "algorithms/planner/tour_search.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <utility>

namespace tabv::algorithms {
namespace {

constexpr int kStart = -1;
constexpr int kHome = -2;
constexpr int kMaxOrSegment = 3;  // Or-opt moves chains of 1-3 groups

/// The path [start, order..., home] with positions and prefix sums of both directions.
class OpenPath {
 public:
  OpenPath(const GuidanceCosts& costs, const GuidanceStart& start, std::vector<int>& order,
           const NeighbourLists* lists, const GuidanceOptions& options)
      : c_(costs), s_(start), order_(order), options_(options) {
    queued_.assign(costs.n + 1, 0);
    const int m = static_cast<int>(order.size());
    full_ = lists == nullptr || m <= lists->k + 2;
    lists_ = full_ ? nullptr : lists;
    pos_.assign(costs.n, -1);
    if (!full_) {
      // The start's own neighbour list: its k cheapest first legs.
      std::vector<int> by_cost(order);
      const std::size_t k = std::min<std::size_t>(lists->k, by_cost.size());
      std::partial_sort(by_cost.begin(), by_cost.begin() + k, by_cost.end(),
                        [&](int a, int b) { return s_.cost_to[a] < s_.cost_to[b]; });
      start_lists_.assign(by_cost.begin(), by_cost.begin() + k);
    }
    p_.reserve(m + 2);
    p_.push_back(kStart);
    p_.insert(p_.end(), order.begin(), order.end());
    p_.push_back(kHome);
    rebuild();
  }

  /// Local search with don't-look bits: only queued nodes are examined; a node whose moves
  /// improve nothing leaves the queue, an applied move queues the ends of the edges it changed.
  /// `dirty` empty: every node starts queued.
  double run(std::span<const int> dirty) {
    if (dirty.empty()) {
      push(kStart);
      for (std::size_t t = 1; t + 1 < p_.size(); ++t) push(p_[t]);
    } else {
      for (int u : dirty)
        if (u == kStart || (u >= 0 && u < c_.n && pos_[u] > 0)) push(u);
    }
    // Each node examination is linear in the neighbour-list length; the bound keeps a
    // pathological instance from cycling on numerically equal moves.
    long long budget = static_cast<long long>(options_.max_passes) * (c_.n + 1);
    while (!queue_.empty() && budget-- > 0) {
      const int u = queue_.back();
      queue_.pop_back();
      queued_[slot(u)] = 0;
      if (examine(u)) push(u);
    }
    for (int u : queue_) queued_[slot(u)] = 0;
    queue_.clear();
    std::copy(p_.begin() + 1, p_.end() - 1, order_.begin());
    for (int g : order_) pos_[g] = -1;
    return F_.back();
  }

 private:
  [[nodiscard]] int slot(int u) const { return u == kStart ? c_.n : u; }

  void push(int u) {
    if (u == kHome || queued_[slot(u)]) return;
    queued_[slot(u)] = 1;
    queue_.push_back(u);
  }

  /// Every move that changes an edge at node u: 2-opt on the edges after and before it,
  /// Or-opt of every chain of up to three groups that contains it.
  bool examine(int u) {
    const int m = static_cast<int>(p_.size()) - 2;
    const int a = u == kStart ? 0 : pos_[u];
    if (a + 2 <= m && two_opt(a)) return true;
    if (a >= 1 && a + 1 <= m && two_opt(a - 1)) return true;
    for (int s = a; s >= std::max(1, a - kMaxOrSegment + 1); --s)
      if (or_opt(s)) return true;
    return false;
  }

  /// Queues the nodes at the given positions of the current path.
  void touch(std::initializer_list<int> positions) {
    const int last = static_cast<int>(p_.size()) - 1;
    for (int t : positions)
      if (t >= 0 && t <= last) push(p_[t]);
  }

  [[nodiscard]] double cost(int u, int v) const {
    if (u == kStart) return v == kHome ? s_.cost_home : s_.cost_to[v];
    if (v == kHome) return c_.home[u];
    return c_.at(u, v);
  }

  void rebuild() {
    const int last = static_cast<int>(p_.size()) - 1;
    F_.assign(last + 1, 0.0);
    B_.assign(last + 1, 0.0);
    for (int t = 0; t < last; ++t) {
      F_[t + 1] = F_[t] + cost(p_[t], p_[t + 1]);
      // Reverse direction only between groups (start and home never move).
      B_[t + 1] = B_[t] + ((t >= 1 && t + 1 < last) ? cost(p_[t + 1], p_[t]) : 0.0);
    }
    for (int t = 1; t < last; ++t) pos_[p_[t]] = t;
  }

  [[nodiscard]] bool improves(double delta) const {
    return delta < -1e-10 * std::max(1.0, std::abs(F_.back()));
  }

  [[nodiscard]] std::span<const int> neighbours_of(int node) const {
    if (node == kStart) return start_lists_;
    return lists_->of(node);
  }

  /// 2-opt: reverse p[i+1..j], replacing edges (p_i, p_i+1), (p_j, p_j+1).
  bool two_opt(int i) {
    const int m = static_cast<int>(p_.size()) - 2;
    double best = 0.0;
    int best_j = -1;
    auto consider = [&](int j) {
      if (j < i + 2 || j > m) return;
      const double delta = cost(p_[i], p_[j]) + cost(p_[i + 1], p_[j + 1]) -
                           cost(p_[i], p_[i + 1]) - cost(p_[j], p_[j + 1]) + (B_[j] - B_[i + 1]) -
                           (F_[j] - F_[i + 1]);
      if (delta < best) {
        best = delta;
        best_j = j;
      }
    };
    if (full_) {
      for (int j = i + 2; j <= m; ++j) consider(j);
    } else {
      for (int w : neighbours_of(p_[i]))
        if (w >= 0 && pos_[w] > 0) consider(pos_[w]);  // new edge (p_i, w)
      for (int w : neighbours_of(p_[i + 1]))
        if (w >= 0 && pos_[w] > 0) consider(pos_[w] - 1);  // new edge (p_i+1, w)
      consider(m);                                         // new edge (p_i+1, home)
    }
    if (best_j < 0 || !improves(best)) return false;
    std::reverse(p_.begin() + i + 1, p_.begin() + best_j + 1);
    rebuild();
    touch({i, i + 1, best_j, best_j + 1});
    return true;
  }

  /// Or-opt: move p[a..a+L-1] between p_b and p_b+1, forwards or reversed.
  bool or_opt(int a) {
    const int m = static_cast<int>(p_.size()) - 2;
    double best = 0.0;
    int best_b = -1;
    int best_len = 0;
    bool best_rev = false;
    for (int len = 1; len <= kMaxOrSegment; ++len) {
      const int e = a + len - 1;
      if (e > m || len >= m) break;
      const double removal =
          cost(p_[a - 1], p_[e + 1]) - cost(p_[a - 1], p_[a]) - cost(p_[e], p_[e + 1]);
      const double inner_rev = (B_[e] - B_[a]) - (F_[e] - F_[a]);
      auto consider = [&](int b) {
        if (b < 0 || b > m || (b >= a - 1 && b <= e)) return;
        const double old_edge = cost(p_[b], p_[b + 1]);
        const double fwd = cost(p_[b], p_[a]) + cost(p_[e], p_[b + 1]) - old_edge;
        const double rev = cost(p_[b], p_[e]) + cost(p_[a], p_[b + 1]) - old_edge + inner_rev;
        if (removal + fwd < best) {
          best = removal + fwd;
          best_b = b;
          best_len = len;
          best_rev = false;
        }
        if (len > 1 && removal + rev < best) {
          best = removal + rev;
          best_b = b;
          best_len = len;
          best_rev = true;
        }
      };
      if (full_) {
        for (int b = 0; b <= m; ++b) consider(b);
      } else {
        for (int end : {p_[a], p_[e]}) {
          for (int w : lists_->of(end)) {
            if (w < 0 || pos_[w] <= 0) continue;
            consider(pos_[w] - 1);  // just before w
            consider(pos_[w]);      // just after w
          }
        }
        consider(0);
        consider(m);
      }
    }
    if (best_b < 0 || !improves(best)) return false;
    const int e = a + best_len - 1;
    std::vector<int> seg(p_.begin() + a, p_.begin() + e + 1);
    if (best_rev) std::reverse(seg.begin(), seg.end());
    std::vector<int> next;
    next.reserve(p_.size());
    for (int t = 0; t < static_cast<int>(p_.size()); ++t) {
      if (t >= a && t <= e) continue;
      next.push_back(p_[t]);
      if (t == best_b) next.insert(next.end(), seg.begin(), seg.end());
    }
    const int before = p_[a - 1];
    const int after = p_[e + 1];
    const int x = p_[best_b];
    const int y = p_[best_b + 1];
    p_ = std::move(next);
    rebuild();
    for (int node : {before, after, x, y, seg.front(), seg.back()}) push(node);
    return true;
  }

  const GuidanceCosts& c_;
  const GuidanceStart& s_;
  std::vector<int>& order_;
  const GuidanceOptions& options_;
  const NeighbourLists* lists_ = nullptr;
  bool full_ = true;
  std::vector<int> p_;
  std::vector<int> pos_;
  std::vector<int> start_lists_;
  std::vector<double> F_;
  std::vector<double> B_;
  std::vector<int> queue_;
  std::vector<char> queued_;  ///< indexed by slot(node)
};

}  // namespace

NeighbourLists nearest_neighbours(const GuidanceCosts& costs, std::span<const int> groups, int k) {
  NeighbourLists lists;
  lists.k = std::max(0, k);
  lists.ids.assign(static_cast<std::size_t>(costs.n) * lists.k, -1);
  std::vector<std::pair<double, int>> row;
  for (int g : groups) {
    row.clear();
    for (int h : groups)
      if (h != g) row.emplace_back(costs.at(g, h) + costs.at(h, g), h);
    const std::size_t take = std::min<std::size_t>(lists.k, row.size());
    std::partial_sort(row.begin(), row.begin() + take, row.end());
    for (std::size_t t = 0; t < take; ++t)
      lists.ids[static_cast<std::size_t>(g) * lists.k + t] = row[t].second;
  }
  return lists;
}

std::vector<int> nearest_neighbour_order(const GuidanceCosts& costs, const GuidanceStart& start,
                                         std::span<const int> groups) {
  std::vector<int> left(groups.begin(), groups.end());
  std::vector<int> order;
  order.reserve(left.size());
  int at = kStart;
  while (!left.empty()) {
    std::size_t best = 0;
    double best_cost = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < left.size(); ++t) {
      const double c = at == kStart ? start.cost_to[left[t]] : costs.at(at, left[t]);
      if (c < best_cost) {
        best_cost = c;
        best = t;
      }
    }
    at = left[best];
    order.push_back(at);
    left[best] = left.back();
    left.pop_back();
  }
  return order;
}

double improve_order(const GuidanceCosts& costs, const GuidanceStart& start,
                     std::vector<int>& order, const NeighbourLists* lists,
                     const GuidanceOptions& options, std::span<const int> dirty) {
  if (order.empty()) return start.cost_home;
  OpenPath path(costs, start, order, lists, options);
  return path.run(dirty);
}

}  // namespace tabv::algorithms
