#pragma once
// Gmsh meshes (https://gmsh.info/doc/texinfo/gmsh.html#MSH-file-format), format 4.1 ASCII, as
// a TriangleMesh: the 3-node triangles (element type 2) and the nodes they use. Gmsh itself is
// not needed.
#include <string>

#include "geometry/triangle_mesh.hpp"

namespace pum {

/// Reads `file`. Sections: $MeshFormat (must be "4.1 0 8" or another 4.x ASCII version, else
/// InputError "expected Gmsh format 4 ASCII"), $Nodes (x, y; z must be 0 to 1e-9 of the mesh
/// extent: a planar mesh), $Elements: triangles (type 2) are kept, 2-node lines (type 1) and
/// points (type 15), which Gmsh writes for boundary curves and physical groups, are skipped; any
/// other element type is an InputError naming it. Every other section ($PhysicalNames,
/// $Entities, ...) is skipped: physical groups are not used (boundary conditions name the
/// domain's parts). Clockwise triangles are turned counter-clockwise (Gmsh orients them by the
/// surface's normal); nodes that no triangle uses are dropped and the rest renumbered in the
/// file's order. Errors are InputErrors naming `path` (the JSON path that gave the file),
/// the file and, for syntax errors, the section; the mesh's own checks throw MeshError.
TriangleMesh read_gmsh_mesh(const std::string& file, const std::string& path = "mesh.file");

}  // namespace pum
