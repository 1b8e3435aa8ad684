#include "algorithms/paths/lattice_astar.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <queue>
#include <stdexcept>
#include <string>
#include <vector>

#include "algorithms/paths/octile.hpp"

namespace tabv::algorithms {
void LatticeSearchOptions::validate() const {
  if (!(resolution_m > 0.0))
    throw std::invalid_argument("lattice resolution_m must be > 0, got " + std::to_string(resolution_m));
  if (!(fine_resolution_m >= 0.0))
    throw std::invalid_argument("lattice fine_resolution_m must be >= 0, got " +
                                std::to_string(fine_resolution_m));
  if (!(heuristic_weight >= 1.0))
    throw std::invalid_argument("lattice heuristic_weight must be >= 1, got " +
                                std::to_string(heuristic_weight));
  if (max_expansions < 1)
    throw std::invalid_argument("lattice max_expansions must be >= 1, got " +
                                std::to_string(max_expansions));
  if (!(failure_length_m > 0.0))
    throw std::invalid_argument("lattice failure_length_m must be > 0, got " +
                                std::to_string(failure_length_m));
}

LatticeAstar::LatticeAstar(const InflatedViews& views, const LatticeSearchOptions& options)
    : views_(views), options_(options) {
  options_.validate();
}

bool LatticeAstar::between_free(const Eigen::Vector3d& p, const Eigen::Vector3d& q) const {
  // FUEL samples the step every 0.1 m (its map's resolution): the same with ours.
  const double res = views_.grid().resolution();
  const Eigen::Vector3d d = q - p;
  const double len = d.norm();
  for (double l = res; l < len; l += res)
    if (!views_.aerial_free(p + (l / len) * d)) return false;
  return true;
}

LatticePath LatticeAstar::search(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  LatticePath out;
  if (views_.aerial_line_free(a, b)) {
    out.found = out.straight = true;
    out.length_m = (a - b).norm();
    return out;
  }
  if (lattice(a, b, options_.resolution_m, out)) return out;
  if (options_.fine_resolution_m > 0.0 && lattice(a, b, options_.fine_resolution_m, out)) return out;
  out.length_m = options_.failure_length_m;
  return out;
}

bool LatticeAstar::lattice(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double res,
                           LatticePath& out) {
  // The lattice a + res k over the map's box (one node of margin): nodes beyond it are
  // outside the map, never free, so a dense box of scratch holds every node a search can reach.
  const Eigen::AlignedBox3d& box = views_.grid().box();
  const Eigen::Vector3i lo = ((box.min() - a) / res).array().floor().cast<int>() - 1;
  const Eigen::Vector3i hi = ((box.max() - a) / res).array().ceil().cast<int>() + 1;
  const Eigen::Vector3i dims = hi - lo + Eigen::Vector3i::Ones();
  const std::size_t size = static_cast<std::size_t>(dims.x()) * dims.y() * dims.z();
  if (stamp_.size() < size) {
    stamp_.assign(size, 0);
    g_.resize(size);
    free_stamp_.assign(size, 0);
    free_.resize(size);
    generation_ = 0;
  }
  if (generation_ >= 0x7ffffffe) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    std::fill(free_stamp_.begin(), free_stamp_.end(), 0);
    generation_ = 0;
  }
  ++generation_;
  const std::uint32_t opened = 2 * generation_, closed = 2 * generation_ + 1;
  auto inside = [&](const Eigen::Vector3i& k) {
    return (k.array() >= lo.array()).all() && (k.array() <= hi.array()).all();
  };
  auto index = [&](const Eigen::Vector3i& k) {
    const Eigen::Vector3i c = k - lo;
    return static_cast<std::int64_t>(c.x()) + static_cast<std::int64_t>(dims.x()) * (c.y() + static_cast<std::int64_t>(dims.y()) * c.z());
  };
  const Eigen::Vector3i goal = ((b - a) / res).array().round().cast<int>();
  auto position = [&](const Eigen::Vector3i& k) -> Eigen::Vector3d { return a + res * k.cast<double>(); };
  auto cell_of = [&](std::int64_t i) -> Eigen::Vector3i {
    const std::int64_t plane = static_cast<std::int64_t>(dims.x()) * dims.y();
    const auto z = static_cast<int>(i / plane), r = static_cast<int>(i % plane);
    return Eigen::Vector3i(r % dims.x(), r / dims.x(), z) + lo;
  };
  // (f, g, node): f ties go to the larger g (deeper first), then to the smaller index: a total
  // order, so the search is the same on every run. f and g are finite and >= +0, whose IEEE bit
  // patterns order as their values do: the heap compares integers (as VoxelAstar's does).
  struct Entry {
    std::uint64_t f_bits, g_bits;
    std::int64_t i;
    Entry(double f, double g, std::int64_t node)
        : f_bits(std::bit_cast<std::uint64_t>(f)), g_bits(std::bit_cast<std::uint64_t>(g)), i(node) {}
    [[nodiscard]] double g() const { return std::bit_cast<double>(g_bits); }
  };
  auto worse = [](const Entry& x, const Entry& y) {
    if (x.f_bits != y.f_bits) return x.f_bits > y.f_bits;
    if (x.g_bits != y.g_bits) return x.g_bits < y.g_bits;
    return x.i > y.i;
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(worse)> open(worse);
  const Eigen::Vector3i start = Eigen::Vector3i::Zero();
  if (!inside(start)) return false;
  stamp_[index(start)] = opened;
  g_[index(start)] = 0.0F;
  open.push({options_.heuristic_weight * octile_distance(b - a), 0.0, index(start)});
  int expansions = 0;
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (stamp_[e.i] == closed) continue;
    const Eigen::Vector3i k = cell_of(e.i);
    if ((k - goal).cwiseAbs().maxCoeff() <= 1) {  // FUEL's reach_end: within one step
      out.found = true;
      out.length_m = e.g() + (position(k) - b).norm();
      return true;
    }
    if (expansions >= options_.max_expansions) break;
    stamp_[e.i] = closed;
    ++expansions;
    ++out.expansions;
    const Eigen::Vector3d p = position(k);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const Eigen::Vector3i n = k + Eigen::Vector3i(dx, dy, dz);
          if (!inside(n)) continue;
          const std::int64_t ni = index(n);
          if (stamp_[ni] == closed) continue;
          const double ng = e.g() + res * std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz));
          if (stamp_[ni] == opened && ng >= g_[ni]) continue;
          const Eigen::Vector3d q = position(n);
          if (free_stamp_[ni] != generation_) {
            free_stamp_[ni] = generation_;
            free_[ni] = views_.aerial_free(q) ? 1 : 0;
          }
          if (free_[ni] == 0 || !between_free(p, q)) continue;
          stamp_[ni] = opened;
          g_[ni] = static_cast<float>(ng);
          open.push({ng + options_.heuristic_weight * octile_distance(b - q), ng, ni});
        }
  }
  return false;
}

}  // namespace tabv::algorithms
