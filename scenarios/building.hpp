#pragma once
// Building meshes with CGAL (Surface_mesh, make_hexahedron, triangulate_faces). building.cpp
// is the only translation unit that includes CGAL (each costs > 20 s and 1-3 GB to compile,
// ../shared/notes/dependencies.md); this header stays CGAL-free.

#include <vector>

#include "scenarios/layout.hpp"
#include "scenarios/mesh.hpp"

namespace tabv::scenarios {

/// One closed hexahedron per box, merged into one CGAL Surface_mesh, triangulated: 12
/// triangles per box, wound counter-clockwise seen from outside the box (normals into free
/// space). No corefinement: overlapping boxes stay overlapping (fine for rays and flood fill).
/// Faces with area <= 1e-12 m^2 never occur (boxes thinner than 1e-6 m are not made).
[[nodiscard]] TriangleMesh mesh_from_boxes(const std::vector<Box>& boxes);

/// The building of a resolved spec: mesh_from_boxes(building_boxes(spec)).
[[nodiscard]] TriangleMesh build_building(const SceneSpec& spec);

}  // namespace tabv::scenarios
