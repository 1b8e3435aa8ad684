#pragma once
// Wavefront OBJ in and out: scene.obj (CONTRACTS.md) and imported building meshes.

#include <filesystem>
#include <string_view>
#include <iosfwd>

#include "scenarios/mesh.hpp"

namespace tabv::scenarios {

/// Writes `v x y z` lines then `f a b c` lines (1-based), numbers in fixed notation with six
/// decimals, independent of the locale: the same mesh always gives the same bytes.
void write_obj(const TriangleMesh& mesh, std::ostream& out);

/// Reads `v` and `f` lines; polygons are fan-triangulated; indices may be 1-based or negative
/// (relative to the vertices read so far) and may carry `/vt/vn` parts, which are ignored, as
/// are vt, vn, vp, usemtl, mtllib, o, g, s, l and comments. Units metres, z up.
/// Throws InputError(file, "mesh", problem) for an unreadable file, a malformed line (its
/// number named), an index out of range, or a file without triangles.
[[nodiscard]] TriangleMesh read_obj(const std::filesystem::path& file);
/// The same from the file's text; `file` names it in messages.
[[nodiscard]] TriangleMesh parse_obj(std::string_view text, const std::filesystem::path& file);

}  // namespace tabv::scenarios
