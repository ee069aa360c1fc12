#pragma once
// Unstructured simplicial mesh in 2D or 3D: tri3/tet4 (fluid, P1) and tri6/tet10 (solid, P2).
//
// Storage is flat and row-major so that it maps 1:1 onto HDF5/XDMF and MPI buffers:
//   x[dim*i + k]               coordinate k of node i
//   cells[npc*c + j]           node j of cell c, in Gmsh's local node order
//   facets[npf*f + j]          node j of tagged boundary facet f (the facets Gmsh put in a physical
//   group)
// Tags are Gmsh physical groups, addressed by name in configs.
//
// Gmsh local node order (used everywhere in this project):
//   tri3: v0 v1 v2;  tri6: v0 v1 v2, e01 e12 e20
//   tet4: v0 v1 v2 v3; tet10: v0 v1 v2 v3, e01 e12 e20 e03 e23 e13   (Gmsh order: note e23 before
//   e13)
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace fsi::common {

enum class CellType { tri3, tri6, tet4, tet10 };

/// Topological dimension of the cell (2 for triangles, 3 for tetrahedra).
int cell_dimension(CellType type);
/// Number of nodes of the cell (3, 6, 4, 10).
int nodes_per_cell(CellType type);
/// Polynomial degree of the geometry/basis (1 or 2).
int cell_degree(CellType type);
/// Type of the cell's facets (tri3 -> a 2-node line is not a CellType: use nodes_per_facet).
int nodes_per_facet(CellType type);
/// Number of vertices (corner nodes): 3 for triangles, 4 for tetrahedra.
int vertices_per_cell(CellType type);
/// "tri3", "tet10", ...
const char* cell_type_name(CellType type);
/// Number of facets of the cell (3 for triangles, 4 for tetrahedra).
int facets_per_cell(CellType type);
/// @brief Local node indices (into the cell's node list) of local facet `local_facet`.
///
/// Local facet i is the facet opposite vertex i. The vertices are listed so that, on a positively
/// oriented cell (det J > 0), they wind with the outward normal: in 2D the facet runs from its
/// first to its second vertex with the cell on the left; in 3D the right-hand rule gives the
/// outward normal. P2 facets list their vertices, then their edge midpoints in the line3/tri6 order
/// (line3: v0 v1 e01; tri6: v0 v1 v2 e01 e12 e20). Returns nodes_per_facet(type) indices.
const int* facet_local_nodes(CellType type, int local_facet);
/// The P1 type with the same vertices (tri6 -> tri3, tet10 -> tet4; P1 types map to themselves).
CellType linear_cell_type(CellType type);

struct Mesh {
  int dim = 0;  ///< spatial dimension, 2 or 3 (equal to the cell dimension)
  CellType cell_type = CellType::tri3;
  std::vector<double> x;                       ///< node coordinates, dim per node
  std::vector<std::int32_t> cells;             ///< nodes_per_cell(cell_type) per cell
  std::vector<int> cell_region;                ///< physical-group id of each cell (0 when untagged)
  std::vector<std::int32_t> facets;            ///< nodes_per_facet(cell_type) per tagged facet
  std::vector<int> facet_tag;                  ///< physical-group id of each tagged facet
  std::map<std::string, int> boundary_tags;    ///< facet physical-group name -> id
  std::map<std::string, int> region_tags;      ///< cell physical-group name -> id
  std::map<std::string, std::int32_t> points;  ///< point physical-group name -> node index
  std::string source;                          ///< file it was read from (for error messages)

  std::int32_t num_nodes() const { return static_cast<std::int32_t>(x.size() / dim); }
  std::int32_t num_cells() const {
    return static_cast<std::int32_t>(cells.size() / nodes_per_cell(cell_type));
  }
  std::int32_t num_facets() const {
    return static_cast<std::int32_t>(facets.size() / nodes_per_facet(cell_type));
  }
  const std::int32_t* cell(std::int32_t c) const {
    return cells.data() + static_cast<std::size_t>(c) * nodes_per_cell(cell_type);
  }
  const std::int32_t* facet(std::int32_t f) const {
    return facets.data() + static_cast<std::size_t>(f) * nodes_per_facet(cell_type);
  }
  const double* node(std::int32_t i) const { return x.data() + static_cast<std::size_t>(i) * dim; }

  /// Id of a boundary tag; throws fsi::common::Error naming the mesh file, the tag and the tags
  /// the mesh has, when it is missing.
  int boundary_tag(const std::string& name) const;
  /// Id of a region tag (same error rule).
  int region_tag(const std::string& name) const;
  /// Node index of a named point (same error rule).
  std::int32_t point(const std::string& name) const;
  /// Sorted, unique node indices on the facets of a boundary tag.
  std::vector<std::int32_t> boundary_nodes(const std::string& name) const;
};

/// Compressed adjacency list: the items of entity i are items[offsets[i] .. offsets[i+1]).
struct Adjacency {
  std::vector<std::int32_t> offsets;
  std::vector<std::int32_t> items;
  std::int32_t size() const { return static_cast<std::int32_t>(offsets.size()) - 1; }
  std::int32_t count(std::int32_t i) const { return offsets[i + 1] - offsets[i]; }
  const std::int32_t* begin(std::int32_t i) const { return items.data() + offsets[i]; }
  const std::int32_t* end(std::int32_t i) const { return items.data() + offsets[i + 1]; }
};

/// @brief Cells around each node (every node of the cell, P2 edge nodes included), in increasing
/// cell order.
Adjacency node_to_cells(const Mesh& mesh);

/// @brief Smallest altitude of the vertex simplex of cell c: 2 area / longest edge (triangle),
/// 3 volume / largest face (tetrahedron). The length an elastic wave must cross for the explicit
/// coupling's stability limits (solid/coupled_critical_step.hpp).
double smallest_altitude(const Mesh& mesh, std::int32_t c);
/// @brief The smallest of smallest_altitude() over the cells (inf for a mesh without cells).
double smallest_altitude(const Mesh& mesh);

/// For each tagged facet f, the cell it bounds (cell[f]) and which local facet of that cell it is
/// (local_facet[f], numbered as in facet_local_nodes: facet i is opposite vertex i).
struct FacetCells {
  std::vector<std::int32_t> cell;
  std::vector<int> local_facet;
};
/// @brief Find the cell of each tagged facet. A tagged interior facet (an interface between two
/// regions) has two cells: the one with the lower index is returned. Throws fsi::common::Error
/// naming the mesh file, the facet and its nodes when no cell has all the facet's vertices.
FacetCells facet_to_cell(const Mesh& mesh);

/// @brief Refuse inverted or degenerate cells.
///
/// Throws fsi::common::Error naming the mesh file, the first bad cell's index, its centroid and its
/// Jacobian determinant when det J <= relative_tolerance * h^dim (h: the cell's longest vertex-to-
/// vertex edge, so the test does not depend on the mesh's units). P1 cells have a constant J; for
/// P2 cells J is checked at the vertices, at the edge midpoints and at the points of a degree-4
/// quadrature rule, because a curved cell can invert inside while its vertices look fine.
void check_cell_orientation(const Mesh& mesh, double relative_tolerance = 1e-12);

}  // namespace fsi::common
