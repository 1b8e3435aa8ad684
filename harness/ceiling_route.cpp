#include "harness/ceiling_route.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <queue>
#include <utility>

namespace tabv::harness {
namespace {

using vehicle::Modality;
constexpr float kInf = std::numeric_limits<float>::infinity();

/// Free cells of a planning grid (the truth downsampled in the air, home's floor on the
/// ground) with their neighbour moves.
struct Grid {
  Eigen::Vector3i dims{0, 0, 0};
  double cell = 0.1;
  Eigen::Vector3d origin{0, 0, 0};  ///< min corner
  double z_body = 0.0;              ///< a 2-D grid's body-centre height
  std::vector<std::uint8_t> free;
  std::vector<std::pair<Eigen::Vector3i, float>> moves;  ///< offset, length in cells

  [[nodiscard]] bool in(const Eigen::Vector3i& c) const {
    return (c.array() >= 0).all() && (c.array() < dims.array()).all();
  }
  [[nodiscard]] int index(const Eigen::Vector3i& c) const {
    return c.x() + dims.x() * (c.y() + dims.y() * c.z());
  }
  [[nodiscard]] Eigen::Vector3i cell_of(int i) const {
    return {i % dims.x(), (i / dims.x()) % dims.y(), i / (dims.x() * dims.y())};
  }
  [[nodiscard]] Eigen::Vector3d center(int i) const {
    Eigen::Vector3d p = origin + (cell_of(i).cast<double>().array() + 0.5).matrix() * cell;
    if (dims.z() == 1) p.z() = z_body;
    return p;
  }
  [[nodiscard]] int locate(const Eigen::Vector3d& p) const {
    Eigen::Vector3i c = ((p - origin) / cell).array().floor().cast<int>();
    if (dims.z() == 1) c.z() = 0;
    return in(c) ? index(c) : -1;
  }
};

void set_moves(Grid& g) {
  const int dz = g.dims.z() > 1 ? 1 : 0;
  for (int z = -dz; z <= dz; ++z)
    for (int y = -1; y <= 1; ++y)
      for (int x = -1; x <= 1; ++x)
        if (x || y || z)
          g.moves.emplace_back(Eigen::Vector3i(x, y, z),
                               static_cast<float>(std::sqrt(double(x * x + y * y + z * z))));
}

/// Keeps the cells at least `min_cells` (Chebyshev) from every non-free cell (outside the grid
/// counts as solid): a multi-source breadth-first distance transform.
void erode(Grid& g, int min_cells) {
  std::vector<int> dist(g.free.size(), -1);
  std::deque<int> queue;
  for (int i = 0; i < static_cast<int>(g.free.size()); ++i) {
    const Eigen::Vector3i c = g.cell_of(i);
    bool border = !g.free[i];
    for (const auto& [d, w] : g.moves) border = border || !g.in(c + d);
    if (border) {
      dist[i] = g.free[i] ? 1 : 0;
      queue.push_back(i);
    }
  }
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const Eigen::Vector3i c = g.cell_of(i);
    for (const auto& [d, w] : g.moves) {
      const Eigen::Vector3i n = c + d;
      if (!g.in(n)) continue;
      const int j = g.index(n);
      if (dist[j] >= 0) continue;
      dist[j] = dist[i] + 1;
      queue.push_back(j);
    }
  }
  for (std::size_t i = 0; i < g.free.size(); ++i) g.free[i] = g.free[i] && dist[i] >= min_cells;
}

/// The aerial grid: the truth at twice its voxel size, a cell free if all 8 voxels are.
Grid aerial_grid(const scenarios::GroundTruth& t, const CeilingRouteOptions& o) {
  Grid g;
  g.cell = 2 * t.resolution_m;
  g.origin = t.origin;
  g.dims = t.dims / 2;
  g.free.assign(static_cast<std::size_t>(g.dims.prod()), 0);
  for (int z = 0; z < g.dims.z(); ++z)
    for (int y = 0; y < g.dims.y(); ++y)
      for (int x = 0; x < g.dims.x(); ++x) {
        bool all = true;
        for (int k = 0; k < 8 && all; ++k) {
          const Eigen::Vector3i v(2 * x + (k & 1), 2 * y + ((k >> 1) & 1), 2 * z + ((k >> 2) & 1));
          all = t.explorable[v.x() + t.dims.x() * (v.y() + t.dims.y() * v.z())] != 0;
        }
        g.free[g.index({x, y, z})] = all;
      }
  set_moves(g);
  erode(g, static_cast<int>(std::ceil(o.aerial_clearance_m / g.cell + 0.5)));
  return g;
}

/// The ground grid: home's floor, a column free where the floor is solid under an explorable
/// voxel with 0.3 m of explorable space above it.
Grid ground_grid(const scenarios::Scene& scene, const scenarios::GroundTruth& t,
                 const vehicle::VehicleParams& params, const CeilingRouteOptions& o) {
  Grid g;
  g.cell = t.resolution_m;
  g.origin = t.origin;
  g.dims = {t.dims.x(), t.dims.y(), 1};
  const int kz = static_cast<int>(
      std::floor((scene.home.z() + 0.5 * t.resolution_m - t.origin.z()) / t.resolution_m));
  g.origin.z() = t.origin.z() + kz * t.resolution_m;
  g.z_body = scene.home.z() + params.rest_height_m();
  const int body_cells = std::max(1, static_cast<int>(std::ceil(0.3 / t.resolution_m)));
  const auto explorable = [&](int x, int y, int z) {
    return z >= 0 && z < t.dims.z() && t.explorable[x + t.dims.x() * (y + t.dims.y() * z)] != 0;
  };
  g.free.assign(static_cast<std::size_t>(g.dims.prod()), 0);
  for (int y = 0; y < g.dims.y(); ++y)
    for (int x = 0; x < g.dims.x(); ++x) {
      bool ok = kz >= 1 && !explorable(x, y, kz - 1);
      for (int k = 0; k < body_cells && ok; ++k) ok = explorable(x, y, kz + k);
      g.free[g.index({x, y, 0})] = ok;
    }
  set_moves(g);
  erode(g, static_cast<int>(std::ceil(o.ground_clearance_m / g.cell + 0.5)));
  return g;
}

struct Field {
  std::vector<float> dist;
  std::vector<int> parent;
};

/// Shortest paths on the free cells from `source` (Dijkstra, 26- or 8-connected).
Field dijkstra(const Grid& g, int source) {
  Field f{std::vector<float>(g.free.size(), kInf), std::vector<int>(g.free.size(), -1)};
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  f.dist[source] = 0;
  open.emplace(0.0f, source);
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > f.dist[i]) continue;
    const Eigen::Vector3i c = g.cell_of(i);
    for (const auto& [off, w] : g.moves) {
      const Eigen::Vector3i n = c + off;
      if (!g.in(n)) continue;
      const int j = g.index(n);
      if (!g.free[j] || d + w >= f.dist[j]) continue;
      f.dist[j] = d + w;
      f.parent[j] = i;
      open.emplace(d + w, j);
    }
  }
  return f;
}

/// Whether the straight segment between two cell centres stays on free cells.
bool line_free(const Grid& g, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.25 * g.cell))));
  for (int k = 0; k <= n; ++k) {
    const int i = g.locate(a + (b - a) * (static_cast<double>(k) / n));
    if (i < 0 || !g.free[i]) return false;
  }
  return true;
}

/// The cell path from `to` back to the field's source (parents), string-pulled, as points
/// from the source to `to`.
std::vector<Eigen::Vector3d> path_to(const Grid& g, const Field& f, int to) {
  std::vector<int> cells;
  for (int i = to; i >= 0; i = f.parent[i]) cells.push_back(i);
  std::reverse(cells.begin(), cells.end());
  std::vector<Eigen::Vector3d> out{g.center(cells.front())};
  std::size_t i = 0;
  while (i + 1 < cells.size()) {
    std::size_t j = i + 1;
    while (j + 1 < cells.size() && line_free(g, g.center(cells[i]), g.center(cells[j + 1]))) ++j;
    out.push_back(g.center(cells[j]));
    i = j;
  }
  return out;
}

double polyline_length(const std::vector<Eigen::Vector3d>& p) {
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) s += (p[i] - p[i - 1]).norm();
  return s;
}

/// Lattice waypoints: per lattice point the free, reachable cell nearest to it within half a
/// spacing.
std::vector<int> waypoints(const Grid& g, const scenarios::Scene& scene, const Field& home,
                           Modality m, const CeilingRouteOptions& o) {
  std::vector<int> out;
  const Eigen::Vector3d lo = g.origin, hi = g.origin + g.dims.cast<double>() * g.cell;
  const double s = o.waypoint_spacing_m;
  const auto first = [&](double start, double from, double step) {
    return start + std::ceil((from - start) / step) * step;
  };
  std::vector<double> levels;
  if (m == Modality::kAerial)  // every level_spacing_m from 1 m above home, down and up:
    // a building may also lie below home (parking_garage: home at the entrance above the garage)
    for (double z = first(scene.home.z() + 1.0, lo.z(), o.level_spacing_m); z < hi.z();
         z += o.level_spacing_m)
      levels.push_back(z);
  else
    levels.push_back(g.z_body);
  const int r_xy = static_cast<int>(std::ceil(0.5 * s / g.cell));
  const int r_z =
      g.dims.z() > 1 ? static_cast<int>(std::ceil(0.5 * o.level_spacing_m / g.cell)) : 0;
  for (const double z : levels)
    for (double y = first(scene.home.y(), lo.y(), s); y < hi.y(); y += s)
      for (double x = first(scene.home.x(), lo.x(), s); x < hi.x(); x += s) {
        const Eigen::Vector3d p(x, y, z);
        const int c = g.locate(p);
        if (c < 0) continue;
        const Eigen::Vector3i cc = g.cell_of(c);
        int best = -1;
        double best_d = 1e18;
        for (int dz = -r_z; dz <= r_z; ++dz)
          for (int dy = -r_xy; dy <= r_xy; ++dy)
            for (int dx = -r_xy; dx <= r_xy; ++dx) {
              const Eigen::Vector3i n = cc + Eigen::Vector3i(dx, dy, dz);
              if (!g.in(n)) continue;
              const int i = g.index(n);
              if (!g.free[i] || home.dist[i] == kInf) continue;
              const double d = (g.center(i) - p).squaredNorm();
              if (d < best_d) best_d = d, best = i;
            }
        if (best >= 0 && std::find(out.begin(), out.end(), best) == out.end()) out.push_back(best);
      }
  return out;
}

/// A tour over nodes 0..n-1 starting at 0 (home): nearest neighbour, then 2-opt on the cycle
/// back to 0.
std::vector<int> tour(const std::vector<std::vector<float>>& d) {
  const int n = static_cast<int>(d.size());
  std::vector<int> t{0};
  std::vector<bool> used(n, false);
  used[0] = true;
  for (int k = 1; k < n; ++k) {
    int best = -1;
    for (int j = 0; j < n; ++j)
      if (!used[j] && d[t.back()][j] < kInf && (best < 0 || d[t.back()][j] < d[t.back()][best]))
        best = j;
    if (best < 0) break;
    used[best] = true;
    t.push_back(best);
  }
  t.push_back(0);
  for (bool better = true; better;) {
    better = false;
    for (std::size_t i = 1; i + 2 < t.size(); ++i)
      for (std::size_t j = i + 1; j + 1 < t.size(); ++j) {
        const float delta =
            d[t[i - 1]][t[j]] + d[t[i]][t[j + 1]] - d[t[i - 1]][t[i]] - d[t[j]][t[j + 1]];
        if (delta < -1e-4f) {
          std::reverse(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(j) + 1);
          better = true;
        }
      }
  }
  return t;
}

CeilingRoute plan(const scenarios::Scene& scene, const scenarios::GroundTruth& truth, Modality m,
                  const vehicle::VehicleParams& params, double max_length_m,
                  const CeilingRouteOptions& o) {
  CeilingRoute route;
  route.modality = m;
  const Grid g =
      m == Modality::kAerial ? aerial_grid(truth, o) : ground_grid(scene, truth, params, o);
  // Home: the free cell nearest to the body centre above home (taking off, the aerial route
  // climbs straight up from the pad first).
  const Eigen::Vector3d rest = scene.home + Eigen::Vector3d(0, 0, params.rest_height_m());
  int home = -1;
  double best = 1e18;
  for (int i = 0; i < static_cast<int>(g.free.size()); ++i)
    if (g.free[i] && (g.center(i) - rest).squaredNorm() < best)
      best = (g.center(i) - rest).squaredNorm(), home = i;
  if (home < 0) return route;
  const Field from_home = dijkstra(g, home);
  std::vector<int> nodes{home};
  for (const int w : waypoints(g, scene, from_home, m, o))
    if (w != home) nodes.push_back(w);
  std::vector<Field> fields;
  fields.reserve(nodes.size());
  std::vector<std::vector<float>> d(nodes.size(), std::vector<float>(nodes.size(), kInf));
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    fields.push_back(a == 0 ? from_home : dijkstra(g, nodes[a]));
    for (std::size_t b = 0; b < nodes.size(); ++b) d[a][b] = fields[a].dist[nodes[b]];
  }
  const std::vector<int> order = tour(d);
  // Walk the tour; stop at the last waypoint from which the way home still fits.
  std::vector<Eigen::Vector3d> pts{rest, g.center(home)};
  double length = (g.center(home) - rest).norm();
  const double climb = length;                 // the way down onto the pad at the end
  if (2 * climb > max_length_m) return route;  // not even up and down again
  for (std::size_t k = 1; k + 1 < order.size(); ++k) {
    const std::vector<Eigen::Vector3d> leg = path_to(g, fields[order[k - 1]], nodes[order[k]]);
    const std::vector<Eigen::Vector3d> back = path_to(g, from_home, nodes[order[k]]);
    const double leg_m = polyline_length(leg), back_m = polyline_length(back);
    if (length + leg_m + back_m + climb > max_length_m) break;
    pts.insert(pts.end(), leg.begin() + 1, leg.end());
    length += leg_m;
  }
  std::vector<Eigen::Vector3d> back = path_to(g, from_home, g.locate(pts.back()));
  std::reverse(back.begin(), back.end());
  pts.insert(pts.end(), back.begin() + 1, back.end());
  pts.push_back(rest);
  route.points = std::move(pts);
  return route;
}

}  // namespace

double CeilingRoute::length_m() const { return polyline_length(points); }

CeilingRoute full_ceiling_route(const scenarios::Scene& scene, const scenarios::GroundTruth& truth,
                                Modality modality, const vehicle::VehicleParams& params,
                                const CeilingRouteOptions& options) {
  return plan(scene, truth, modality, params, std::numeric_limits<double>::infinity(), options);
}

CeilingRoute budget_ceiling_route(const scenarios::Scene& scene,
                                  const scenarios::GroundTruth& truth, Modality modality,
                                  const vehicle::VehicleParams& params, double max_length_m,
                                  const CeilingRouteOptions& options) {
  return plan(scene, truth, modality, params, max_length_m, options);
}

}  // namespace tabv::harness
