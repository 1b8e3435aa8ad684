#include "harness/cutaway.hpp"

#include <cmath>
#include <map>
#include <vector>

namespace tabv::harness {
namespace {

struct Storey {
  double floor_z;
  double ceiling_z;
  double floor_area_m2;
};

}  // namespace

Cutaway choose_cutaway(const scenarios::TriangleMesh& mesh, const CutawayOptions& options) {
  const Eigen::AlignedBox3d box = mesh.bounds();
  if (box.isEmpty()) return {};
  // Horizontal area per 1 cm height bin.
  std::map<long, double> up_area, down_area;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    if (len <= 0.0 || std::abs(n.z()) < 0.95 * len) continue;
    const long bin = std::lround((a.z() + b.z() + c.z()) / 3.0 * 100.0);
    (n.z() > 0 ? up_area : down_area)[bin] += len / 2.0;
  }
  const Eigen::Vector3d size = box.sizes();
  const double significant = options.significant_fraction * size.x() * size.y();
  std::vector<double> ceilings;  // ascending
  for (const auto& [bin, area] : down_area)
    if (area >= significant && bin / 100.0 > box.min().z() + options.min_storey_m)
      ceilings.push_back(bin / 100.0);

  std::vector<Storey> storeys;  // ascending by floor
  for (const auto& [bin, area] : up_area) {
    if (area < significant) continue;
    const double f = bin / 100.0;
    for (const double c : ceilings)
      if (c > f + options.min_storey_m) {
        storeys.push_back({f, c, area});
        break;
      }
  }
  if (storeys.empty()) return {};
  // Geometry well above the top storey's ceiling (more than a roof slab): walls of an open
  // storey on top, whose rooms are visible from above already.
  const bool open_top = box.max().z() > storeys.back().ceiling_z + options.max_roof_m;
  // Storeys above the point of interest go (the one whose floor it stands on stays).
  std::size_t keep = storeys.size();
  while (keep > 1 && storeys[keep - 1].floor_z > options.interest_top_m) --keep;
  if (keep == storeys.size() && open_top) return {};
  storeys.resize(keep);
  const Storey& top = storeys.back();
  const Storey* main = &top;
  for (const Storey& s : storeys)
    if (s.floor_area_m2 > main->floor_area_m2) main = &s;
  if (top.floor_area_m2 >= options.main_floor_share * main->floor_area_m2) main = &top;

  // A clip plane on a horizontal face (a car roof at 60% of the storey) clips it partly:
  // stripes. Such cuts move down in 3 cm steps until no face lies within 2 cm.
  const auto near_a_face = [&](double z) {
    const long bin = std::lround(z * 100.0);
    for (long b = bin - 2; b <= bin + 2; ++b)
      if (up_area.count(b) || down_area.count(b)) return true;
    return false;
  };
  const auto cut_in = [&](const Storey& s) {
    double z = s.floor_z + options.cut_fraction * (s.ceiling_z - s.floor_z);
    for (int k = 0; k < 20 && near_a_face(z); ++k) z -= 0.03;
    return z;
  };
  Cutaway out;
  out.cut_above_m = cut_in(top);
  if (main != &top) out.translucent_above_m = cut_in(*main);
  return out;
}

}  // namespace tabv::harness
