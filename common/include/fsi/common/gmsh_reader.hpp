#pragma once
// Reader for Gmsh .msh files, format 4.1, ASCII and binary (written from the format description in
// the Gmsh reference manual, section "MSH file format"; the libgmsh API is not used for reading).
//
// What is kept (see mesh.hpp for the storage):
//   * cells: the elements of the mesh's top dimension (tri3/tri6 in 2D, tet4/tet10 in 3D). Mixed
//     top-dimensional types (e.g. tri3 with tri6, or with quadrangles) are refused. cell_region is
//     the physical group of the cell's entity, 0 when the entity has none; an entity in two or more
//     cell-dimension physical groups is refused (a cell has one region).
//   * facets: the (dim-1)-elements of entities that belong to a physical group, once per group (a
//     facet in two groups is stored twice, with each tag). Their type must match the cells' (line2
//     for tri3, line3 for tri6, tri3 for tet4, tri6 for tet10).
//   * points: point elements (type 15) of entities in a physical group: name -> node.
//   * tags: physical names; an unnamed physical group is named by its number ("7").
// Nodes used by kept elements are renumbered 0..n-1 in increasing Gmsh node tag; other nodes are
// dropped. A 2D mesh (top dimension 2) stores dim = 2 and refuses nodes with z != 0.
// Orientation: Gmsh orients the triangles of a plane surface by the surface's normal, so a surface
// whose curve loop runs clockwise yields clockwise triangles. Each entity's cells are therefore
// flipped to positive orientation when *all* of them are negatively oriented (a convention, not an
// error); an entity with mixed orientations is left alone, for check_cell_orientation to refuse.
// Node order: Gmsh's local order, which is the one documented in mesh.hpp for all four types.
//
// Errors (fsi::common::Error) name the file and the line (ASCII) or byte offset (binary), and say
// what was expected: wrong version, truncated section, garbage where a number was expected, node
// tags not defined in $Nodes, unsupported element types at the top dimension.
//
// Collective: no; reading touches only the file. Every rank of a job may read the same file.
#include <filesystem>
#include <string>
#include <string_view>

#include "fsi/common/mesh.hpp"

namespace fsi::common {

/// @brief Read a .msh 4.1 file (ASCII or binary). Mesh::source is set to the path.
Mesh read_gmsh(const std::filesystem::path& path);

/// @brief Parse the contents of a .msh 4.1 file held in memory; source_name appears in errors and
/// in Mesh::source.
Mesh parse_gmsh(std::string_view contents, const std::string& source_name);

}  // namespace fsi::common
