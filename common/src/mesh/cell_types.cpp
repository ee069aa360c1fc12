// Per-cell-type constants of mesh.hpp, including the local facet numbering.
#include <array>

#include "fsi/common/error.hpp"
#include "fsi/common/mesh.hpp"

namespace fsi::common {
namespace {

// Local facet i is opposite vertex i, wound so that the normal points out of a positive cell
// (mesh.hpp). Derivation for the reference tetrahedron (v0 = 0, v1 = e1, v2 = e2, v3 = e3):
// (v2-v1)x(v3-v1) = (1,1,1) for facet (1,2,3); facet (0,3,2) has normal e3 x e2 = -e1; facet
// (0,1,3) has e1 x e3 = -e2; facet (0,2,1) has e2 x e1 = -e3: all outward.
// P2 facets append their edge nodes in the facet's own order (e_ab, e_bc, e_ca), using the cell's
// edge numbering tri6: 3 = e01, 4 = e12, 5 = e20; tet10: 4 = e01, 5 = e12, 6 = e20, 7 = e03,
// 8 = e23, 9 = e13.
constexpr std::array<std::array<int, 2>, 3> tri3_facets{{{1, 2}, {2, 0}, {0, 1}}};
constexpr std::array<std::array<int, 3>, 3> tri6_facets{{{1, 2, 4}, {2, 0, 5}, {0, 1, 3}}};
constexpr std::array<std::array<int, 3>, 4> tet4_facets{
    {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};
constexpr std::array<std::array<int, 6>, 4> tet10_facets{
    {{1, 2, 3, 5, 8, 9}, {0, 3, 2, 7, 8, 6}, {0, 1, 3, 4, 9, 7}, {0, 2, 1, 6, 5, 4}}};

}  // namespace

int cell_dimension(CellType type) {
  return type == CellType::tri3 || type == CellType::tri6 ? 2 : 3;
}

int nodes_per_cell(CellType type) {
  switch (type) {
    case CellType::tri3: return 3;
    case CellType::tri6: return 6;
    case CellType::tet4: return 4;
    case CellType::tet10: return 10;
  }
  FSI_ASSERT(false, "unknown cell type " << static_cast<int>(type));
}

int cell_degree(CellType type) {
  return type == CellType::tri3 || type == CellType::tet4 ? 1 : 2;
}

int nodes_per_facet(CellType type) {
  switch (type) {
    case CellType::tri3: return 2;
    case CellType::tri6: return 3;
    case CellType::tet4: return 3;
    case CellType::tet10: return 6;
  }
  FSI_ASSERT(false, "unknown cell type " << static_cast<int>(type));
}

int vertices_per_cell(CellType type) {
  return cell_dimension(type) + 1;
}

int facets_per_cell(CellType type) {
  return cell_dimension(type) + 1;
}

const char* cell_type_name(CellType type) {
  switch (type) {
    case CellType::tri3: return "tri3";
    case CellType::tri6: return "tri6";
    case CellType::tet4: return "tet4";
    case CellType::tet10: return "tet10";
  }
  return "unknown";
}

const int* facet_local_nodes(CellType type, int local_facet) {
  FSI_ASSERT(local_facet >= 0 && local_facet < facets_per_cell(type),
             "local facet " << local_facet << " of a " << cell_type_name(type));
  switch (type) {
    case CellType::tri3: return tri3_facets[local_facet].data();
    case CellType::tri6: return tri6_facets[local_facet].data();
    case CellType::tet4: return tet4_facets[local_facet].data();
    case CellType::tet10: return tet10_facets[local_facet].data();
  }
  FSI_ASSERT(false, "unknown cell type " << static_cast<int>(type));
}

CellType linear_cell_type(CellType type) {
  return cell_dimension(type) == 2 ? CellType::tri3 : CellType::tet4;
}

}  // namespace fsi::common
