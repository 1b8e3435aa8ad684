// The only CGAL translation unit (building.hpp). Boxes -> Surface_mesh -> triangles.

#include "scenarios/building.hpp"

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <stdexcept>

namespace tabv::scenarios {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

/// make_hexahedron(p0..p7) makes faces (p5 p6 p7 p4), (p3 p2 p1 p0), (p2 p7 p6 p1),
/// (p1 p6 p5 p0), (p0 p5 p4 p3), (p3 p4 p7 p2): with the bottom p0..p3 counter-clockwise seen
/// from above and p4, p5, p6, p7 above p3, p0, p1, p2, every face points out of the box
/// (checked by building_test through each box's signed volume).
void add_hexahedron(const Box& b, SurfaceMesh& mesh) {
  const auto& lo = b.min();
  const auto& hi = b.max();
  const Point p0(lo.x(), lo.y(), lo.z());
  const Point p1(hi.x(), lo.y(), lo.z());
  const Point p2(hi.x(), hi.y(), lo.z());
  const Point p3(lo.x(), hi.y(), lo.z());
  const Point p4(lo.x(), hi.y(), hi.z());
  const Point p5(lo.x(), lo.y(), hi.z());
  const Point p6(hi.x(), lo.y(), hi.z());
  const Point p7(hi.x(), hi.y(), hi.z());
  CGAL::make_hexahedron(p0, p1, p2, p3, p4, p5, p6, p7, mesh);
}

}  // namespace

TriangleMesh mesh_from_boxes(const std::vector<Box>& boxes) {
  SurfaceMesh mesh;
  mesh.reserve(static_cast<SurfaceMesh::size_type>(8 * boxes.size()),
               static_cast<SurfaceMesh::size_type>(18 * boxes.size()),
               static_cast<SurfaceMesh::size_type>(12 * boxes.size()));
  for (const Box& b : boxes) add_hexahedron(b, mesh);
  if (!CGAL::Polygon_mesh_processing::triangulate_faces(mesh))
    throw std::logic_error("CGAL could not triangulate the building's faces");

  TriangleMesh out;
  out.vertices.reserve(mesh.number_of_vertices());
  for (const auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    out.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  out.triangles.reserve(mesh.number_of_faces());
  for (const auto f : mesh.faces()) {
    Eigen::Vector3i tri;
    int i = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if (i < 3) tri[i] = static_cast<int>(v.idx());
      ++i;
    }
    if (i != 3) throw std::logic_error("CGAL left a non-triangular face");
    out.triangles.push_back(tri);
  }
  return out;
}

TriangleMesh build_building(const SceneSpec& spec) { return mesh_from_boxes(building_boxes(spec)); }

}  // namespace tabv::scenarios
