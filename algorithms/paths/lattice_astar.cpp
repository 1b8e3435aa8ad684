#include "algorithms/paths/lattice_astar.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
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

LatticeAstar::Lattice& LatticeAstar::lattice_for(const Eigen::Vector3d& a, double res) {
  const std::uint64_t updates = views_.grid().update_count();
  // One lattice per step: search() uses resolution_m, then fine_resolution_m.
  Lattice& l = lattices_[res == options_.resolution_m ? 0 : 1];
  if (l.valid && l.anchor == a && l.map_updates == updates) return l;
  // The lattice a + res k over the map's box (one node of margin): nodes beyond it are
  // outside the map, never free, so a dense box of scratch holds every node a search can reach.
  const Eigen::AlignedBox3d& box = views_.grid().box();
  l.lo = ((box.min() - a) / res).array().floor().cast<int>() - 1;
  l.hi = ((box.max() - a) / res).array().ceil().cast<int>() + 1;
  l.dims = l.hi - l.lo + Eigen::Vector3i::Ones();
  const std::size_t size = static_cast<std::size_t>(l.dims.x()) * l.dims.y() * l.dims.z();
  if (l.nodes.size() < size) {
    l.nodes.assign(size, Lattice::Node{});
    l.generation = 0;
    l.epoch = 0;
  }
  if (l.epoch >= 0xfffffffe) {
    for (Lattice::Node& n : l.nodes) n.node_epoch = n.edge_epoch = 0;
    l.epoch = 0;
  }
  ++l.epoch;
  l.valid = true;
  l.anchor = a;
  l.map_updates = updates;
  return l;
}

bool LatticeAstar::lattice(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double res,
                           LatticePath& out) {
  Lattice& l = lattice_for(a, res);
  if (l.generation >= 0x7ffffffe) {
    for (Lattice::Node& n : l.nodes) n.stamp = 0;
    l.generation = 0;
  }
  ++l.generation;
  const std::uint32_t opened = 2 * l.generation, closed = 2 * l.generation + 1;
  const std::uint32_t epoch = l.epoch;
  const Eigen::Vector3i lo = l.lo, hi = l.hi, dims = l.dims;
  auto inside = [&](const Eigen::Vector3i& k) {
    return (k.array() >= lo.array()).all() && (k.array() <= hi.array()).all();
  };
  const std::int64_t sx = 1, sy = dims.x(), sz = static_cast<std::int64_t>(dims.x()) * dims.y();
  auto index = [&](const Eigen::Vector3i& k) {
    const Eigen::Vector3i c = k - lo;
    return c.x() * sx + c.y() * sy + c.z() * sz;
  };
  const Eigen::Vector3i goal = ((b - a) / res).array().round().cast<int>();
  auto position = [&](const Eigen::Vector3i& k) -> Eigen::Vector3d { return a + res * k.cast<double>(); };
  auto cell_of = [&](std::int64_t i) -> Eigen::Vector3i {
    const auto z = static_cast<int>(i / sz), r = static_cast<int>(i % sz);
    return Eigen::Vector3i(r % dims.x(), r / dims.x(), z) + lo;
  };
  // The 26 steps in the order (dx, dy, dz) = (-1..1)^3 without (0, 0, 0); bit d of a node's
  // step masks is (dx + 1) 9 + (dy + 1) 3 + (dz + 1).
  struct Step {
    Eigen::Vector3i delta;
    std::int64_t offset;
    double length;
    std::uint32_t bit;
  };
  Step steps[26];
  {
    int s = 0, d = -1;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          ++d;
          if (dx == 0 && dy == 0 && dz == 0) continue;
          steps[s++] = {Eigen::Vector3i(dx, dy, dz), dx * sx + dy * sy + dz * sz,
                        res * std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz)),
                        std::uint32_t{1} << d};
        }
  }
  // (f, g, node): f ties go to the larger g (deeper first), then to the smaller index: a total
  // order, so the search is the same on every run. f and g are finite and >= +0, whose IEEE bit
  // patterns order as their values do: the heap compares integers (as VoxelAstar's does).
  auto entry = [](double f, double g, std::int64_t node) {
    return OpenEntry{std::bit_cast<std::uint64_t>(f), std::bit_cast<std::uint64_t>(g), node};
  };
  auto worse = [](const OpenEntry& x, const OpenEntry& y) {
    if (x.f_bits != y.f_bits) return x.f_bits > y.f_bits;
    if (x.g_bits != y.g_bits) return x.g_bits < y.g_bits;
    return x.i > y.i;
  };
  std::vector<OpenEntry>& open = open_;
  open.clear();
  auto push = [&](const OpenEntry& x) {
    open.push_back(x);
    std::push_heap(open.begin(), open.end(), worse);
  };
  const Eigen::Vector3i start = Eigen::Vector3i::Zero();
  if (!inside(start)) return false;
  Lattice::Node* const nodes = l.nodes.data();
  nodes[index(start)].stamp = opened;
  nodes[index(start)].g = 0.0F;
  push(entry(options_.heuristic_weight * octile_distance(b - a), 0.0, index(start)));
  int expansions = 0;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), worse);
    const OpenEntry e = open.back();
    open.pop_back();
    const double e_g = std::bit_cast<double>(e.g_bits);
    Lattice::Node& at = nodes[e.i];
    if (at.stamp == closed) continue;
    const Eigen::Vector3i k = cell_of(e.i);
    if ((k - goal).cwiseAbs().maxCoeff() <= 1) {  // FUEL's reach_end: within one step
      out.found = true;
      out.length_m = e_g + (position(k) - b).norm();
      return true;
    }
    if (expansions >= options_.max_expansions) break;
    at.stamp = closed;
    ++expansions;
    ++out.expansions;
    const Eigen::Vector3d p = position(k);
    if (at.edge_epoch != epoch) {
      at.edge_epoch = epoch;
      at.edge_tested = 0;
      at.edge_free = 0;
    }
    // Off the lattice's outer layer every step stays inside it (the layer lies beyond the map,
    // so only the start can be expanded there).
    const bool interior = (k.array() > lo.array()).all() && (k.array() < hi.array()).all();
    for (const Step& st : steps) {
      if (!interior && !inside(k + st.delta)) continue;
      const std::int64_t ni = e.i + st.offset;
      Lattice::Node& nb = nodes[ni];
      if (nb.stamp == closed) continue;
      const double ng = e_g + st.length;
      if (nb.stamp == opened && ng >= nb.g) continue;
      const Eigen::Vector3d q = position(k + st.delta);
      if (nb.node_epoch != epoch) {
        nb.node_epoch = epoch;
        nb.node_free = views_.aerial_free(q) ? 1 : 0;
      }
      if (nb.node_free == 0) continue;
      if ((at.edge_tested & st.bit) == 0) {
        at.edge_tested |= st.bit;
        if (between_free(p, q)) at.edge_free |= st.bit;
      }
      if ((at.edge_free & st.bit) == 0) continue;
      nb.stamp = opened;
      nb.g = static_cast<float>(ng);
      push(entry(ng + options_.heuristic_weight * octile_distance(b - q), ng, ni));
    }
  }
  return false;
}

}  // namespace tabv::algorithms
