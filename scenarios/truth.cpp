// Ground truth: voxelize the mesh triangle by triangle (only the voxels of each triangle's
// bounding box are tested), then a 6-connected breadth-first fill from home.
//
// A voxel is occupied when a triangle meets its open interior (strict separating-axis test, in
// the manner of Akenine-Moeller's triangle/box test). A triangle that lies exactly on a voxel
// face (walls and floors on multiples of the resolution) marks only the voxel behind it, on the
// solid side opposite its normal, so a free room keeps its full volume; either side would seal
// the surface, so a wrongly wound imported mesh only loses one layer, never leaks.

#include "scenarios/truth.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "scenarios/input_error.hpp"

namespace tabv::scenarios {
namespace {

constexpr double kEps_m = 1e-7;  // overlaps thinner than this count as touching
constexpr std::size_t kMaxVoxels = 400'000'000;

using Vec3 = Eigen::Vector3d;

class Voxelizer {
 public:
  Voxelizer(const Vec3& origin, const Eigen::Vector3i& dims, double r)
      : origin_(origin), dims_(dims), r_(r), occupied_(static_cast<std::size_t>(dims.prod()), 0) {}

  std::vector<std::uint8_t>& occupied() { return occupied_; }

  void add(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n = (b - a).cross(c - a);
    const double len = n.norm();
    if (len <= 2e-12) return;  // no area: cannot separate anything
    int axis = -1;
    n.cwiseAbs().maxCoeff(&axis);
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    if (std::abs(n[u]) <= 1e-12 * len && std::abs(n[v]) <= 1e-12 * len) {
      add_axis_aligned(a, b, c, axis, n[axis] > 0 ? 1 : -1);
    } else {
      add_general(a, b, c);
    }
  }

 private:
  [[nodiscard]] std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(dims_.x()) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(dims_.y()) * k);
  }

  void mark(const std::array<int, 3>& ijk) { occupied_[index(ijk[0], ijk[1], ijk[2])] = 1; }

  /// Voxel index range [lo, hi] along `axis` that may meet the open interval (min, max).
  [[nodiscard]] std::pair<int, int> range(double min, double max, int axis) const {
    const int lo = static_cast<int>(std::floor((min - origin_[axis] + kEps_m) / r_));
    const int hi = static_cast<int>(std::floor((max - origin_[axis] - kEps_m) / r_));
    return {std::max(lo, 0), std::min(hi, dims_[axis] - 1)};
  }

  /// A triangle in a plane `axis` = const: one voxel layer, 2D test on the other two axes.
  void add_axis_aligned(const Vec3& a, const Vec3& b, const Vec3& c, int axis, int normal_sign) {
    const double g = (a[axis] - origin_[axis]) / r_;
    const double k = std::round(g);
    int layer = static_cast<int>(std::floor(g));
    if (std::abs(g - k) * r_ < kEps_m) layer = static_cast<int>(k) - (normal_sign > 0 ? 1 : 0);
    if (layer < 0 || layer >= dims_[axis]) return;
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    const auto [ulo, uhi] = range(std::min({a[u], b[u], c[u]}), std::max({a[u], b[u], c[u]}), u);
    const auto [vlo, vhi] = range(std::min({a[v], b[v], c[v]}), std::max({a[v], b[v], c[v]}), v);
    const double h = r_ / 2;
    for (int j = vlo; j <= vhi; ++j) {
      for (int i = ulo; i <= uhi; ++i) {
        const Eigen::Vector2d centre(origin_[u] + (i + 0.5) * r_, origin_[v] + (j + 0.5) * r_);
        const std::array<Eigen::Vector2d, 3> p{Eigen::Vector2d(a[u], a[v]) - centre,
                                               Eigen::Vector2d(b[u], b[v]) - centre,
                                               Eigen::Vector2d(c[u], c[v]) - centre};
        if (!overlaps_2d(p, h)) continue;
        std::array<int, 3> ijk{};
        ijk[axis] = layer;
        ijk[u] = i;
        ijk[v] = j;
        mark(ijk);
      }
    }
  }

  static bool overlaps_2d(const std::array<Eigen::Vector2d, 3>& p, double h) {
    for (int d = 0; d < 2; ++d) {
      const double lo = std::min({p[0][d], p[1][d], p[2][d]});
      const double hi = std::max({p[0][d], p[1][d], p[2][d]});
      if (lo >= h - kEps_m || hi <= -h + kEps_m) return false;
    }
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector2d edge = p[(e + 1) % 3] - p[e];
      const Eigen::Vector2d axis(-edge.y(), edge.x());
      const double len = axis.norm();
      const double rad = h * (std::abs(axis.x()) + std::abs(axis.y()));
      const double q0 = axis.dot(p[0]);
      const double q1 = axis.dot(p[1]);
      const double q2 = axis.dot(p[2]);
      const double lo = std::min({q0, q1, q2});
      const double hi = std::max({q0, q1, q2});
      if (lo >= rad - kEps_m * len || hi <= -rad + kEps_m * len) return false;
    }
    return true;
  }

  void add_general(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 lo = a.cwiseMin(b).cwiseMin(c);
    const Vec3 hi = a.cwiseMax(b).cwiseMax(c);
    const auto [ilo, ihi] = range(lo.x(), hi.x(), 0);
    const auto [jlo, jhi] = range(lo.y(), hi.y(), 1);
    const auto [klo, khi] = range(lo.z(), hi.z(), 2);
    for (int k = klo; k <= khi; ++k)
      for (int j = jlo; j <= jhi; ++j)
        for (int i = ilo; i <= ihi; ++i) {
          const Vec3 centre = origin_ + (Vec3(i, j, k).array() + 0.5).matrix() * r_;
          if (overlaps_3d({a - centre, b - centre, c - centre}, r_ / 2)) mark({i, j, k});
        }
  }

  /// Strict triangle / cube (centred at the origin, half-size h) separating-axis test.
  static bool overlaps_3d(const std::array<Vec3, 3>& p, double h) {
    auto separated = [&](const Vec3& axis) {
      const double len = axis.norm();
      if (len < 1e-15) return false;
      const double rad = h * axis.cwiseAbs().sum();
      const double q0 = axis.dot(p[0]);
      const double q1 = axis.dot(p[1]);
      const double q2 = axis.dot(p[2]);
      return std::min({q0, q1, q2}) >= rad - kEps_m * len ||
             std::max({q0, q1, q2}) <= -rad + kEps_m * len;
    };
    for (int d = 0; d < 3; ++d)
      if (separated(Vec3::Unit(d))) return false;
    const std::array<Vec3, 3> edges{p[1] - p[0], p[2] - p[1], p[0] - p[2]};
    if (separated(edges[0].cross(edges[1]))) return false;
    for (const Vec3& e : edges)
      for (int d = 0; d < 3; ++d)
        if (separated(Vec3::Unit(d).cross(e))) return false;
    return true;
  }

  Vec3 origin_;
  Eigen::Vector3i dims_;
  double r_;
  std::vector<std::uint8_t> occupied_;
};

/// Whether p is inside a solid: the nearest surface along most of a few skewed rays is met from
/// behind (triangles face into free space). Catches a home deep inside a thick solid, where the
/// surface voxelization leaves voxels unmarked.
bool inside_solid(const TriangleMesh& mesh, const Vec3& p) {
  static const std::array<Vec3, 6> kDirs{Vec3(1, 0.013, 0.021),  Vec3(-1, 0.017, -0.011),
                                         Vec3(0.019, 1, 0.007),  Vec3(-0.023, -1, 0.013),
                                         Vec3(0.011, -0.017, 1), Vec3(-0.007, 0.019, -1)};
  int back = 0;
  for (const Vec3& dir : kDirs) {
    double best = std::numeric_limits<double>::infinity();
    bool best_back = false;
    for (const auto& t : mesh.triangles) {
      const Vec3& a = mesh.vertices[t[0]];
      const Vec3 e1 = mesh.vertices[t[1]] - a;
      const Vec3 e2 = mesh.vertices[t[2]] - a;
      const Vec3 q = dir.cross(e2);
      const double det = e1.dot(q);
      if (std::abs(det) < 1e-14) continue;
      const Vec3 s = p - a;
      const double u = s.dot(q) / det;
      if (u < 0.0 || u > 1.0) continue;
      const Vec3 w = s.cross(e1);
      const double v = dir.dot(w) / det;
      if (v < 0.0 || u + v > 1.0) continue;
      const double dist = e2.dot(w) / det;
      if (dist > 1e-9 && dist < best) {
        best = dist;
        best_back = e1.cross(e2).dot(dir) > 0.0;
      }
    }
    if (best_back) ++back;
  }
  return back * 2 > static_cast<int>(kDirs.size());
}

}  // namespace

double GroundTruth::explorable_volume_m3() const {
  return static_cast<double>(explorable_count) * resolution_m * resolution_m * resolution_m;
}

std::ptrdiff_t GroundTruth::index_of(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d g = (p - origin) / resolution_m;
  const Eigen::Vector3d f = g.array().floor();
  if ((f.array() < 0).any() || (f.array() >= dims.cast<double>().array()).any()) return -1;
  const Eigen::Vector3i i = f.cast<int>();
  return i.x() + static_cast<std::ptrdiff_t>(dims.x()) *
                     (i.y() + static_cast<std::ptrdiff_t>(dims.y()) * i.z());
}

bool GroundTruth::is_explorable(const Eigen::Vector3d& p) const {
  const std::ptrdiff_t i = index_of(p);
  return i >= 0 && explorable[static_cast<std::size_t>(i)] != 0;
}

GroundTruth compute_ground_truth(const Scene& scene, const GroundTruthOptions& options) {
  const double r = options.resolution_m;
  if (!(r > 0.0) || !std::isfinite(r))
    throw InputError(scene.spec_path, "resolution", "must be positive, got " + std::to_string(r));
  if (scene.mesh.triangles.empty()) throw InputError(scene.spec_path, "mesh", "no triangles");
  const Eigen::AlignedBox3d box = scene.bounds();

  GroundTruth truth;
  truth.resolution_m = r;
  truth.origin = (box.min().array() - r).matrix();  // one free voxel of padding on each side
  const Eigen::Vector3d cells = (box.sizes() / r).array() - 1e-9;
  // Too many voxels is the building's size and the resolution together: say both.
  auto too_large = [&] {
    char what[256];
    std::snprintf(what, sizeof(what),
                  "the building (%.4g x %.4g x %.4g m) needs %.3g voxels of %.3g m, over the "
                  "limit of %.3g: a smaller building or a coarser resolution",
                  box.sizes().x(), box.sizes().y(), box.sizes().z(),
                  (box.sizes() / r).array().ceil().prod(), r, static_cast<double>(kMaxVoxels));
    return InputError(scene.spec_path, "size", what);
  };
  if (!(cells.maxCoeff() < 1e6)) throw too_large();
  truth.dims = (cells.array().ceil().cast<int>().max(1) + 2).matrix();
  if (static_cast<double>(truth.dims.cast<double>().prod()) > static_cast<double>(kMaxVoxels))
    throw too_large();

  Voxelizer voxelizer(truth.origin, truth.dims, r);
  const auto& v = scene.mesh.vertices;
  for (const auto& t : scene.mesh.triangles) voxelizer.add(v[t[0]], v[t[1]], v[t[2]]);
  const std::vector<std::uint8_t>& occupied = voxelizer.occupied();

  const Eigen::Vector3d seed_point = scene.home + Eigen::Vector3d(0, 0, kHomeSeedLift_m);
  const std::ptrdiff_t seed = truth.index_of(seed_point);
  if (seed < 0 || !box.contains(seed_point))
    throw InputError(scene.spec_path, "home", "home is outside the mesh's bounding box");
  if (occupied[static_cast<std::size_t>(seed)] != 0 || inside_solid(scene.mesh, seed_point))
    throw InputError(scene.spec_path, "home",
                     "home is inside geometry (the voxel " + std::to_string(kHomeSeedLift_m) +
                         " m above it is not free)");

  // 6-connected breadth-first fill; reaching the padding layer means free space outside.
  const int nx = truth.dims.x();
  const int ny = truth.dims.y();
  const int nz = truth.dims.z();
  truth.explorable.assign(occupied.size(), 0);
  std::vector<std::uint32_t> queue;
  queue.reserve(occupied.size());  // no reallocation while filling
  queue.push_back(static_cast<std::uint32_t>(seed));
  truth.explorable[static_cast<std::size_t>(seed)] = 1;
  const std::array<std::ptrdiff_t, 6> steps{
      1, -1, nx, -nx, static_cast<std::ptrdiff_t>(nx) * ny, -static_cast<std::ptrdiff_t>(nx) * ny};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t c = queue[head];
    const int i = static_cast<int>(c % nx);
    const int j = static_cast<int>((c / nx) % ny);
    const int k = static_cast<int>(c / (static_cast<std::uint32_t>(nx) * ny));
    if (i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1)
      throw InputError(scene.spec_path, "mesh",
                       "not closed: free space from home reaches the bounding box");
    for (const std::ptrdiff_t s : steps) {
      const auto n = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) + s);
      if (occupied[n] != 0 || truth.explorable[n] != 0) continue;
      truth.explorable[n] = 1;
      queue.push_back(static_cast<std::uint32_t>(n));
    }
  }
  truth.explorable_count = queue.size();
  return truth;
}

}  // namespace tabv::scenarios
