// Cell-type constants, local facets, tag lookups, adjacency and orientation checks on small
// hand-built meshes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <set>

#include "fsi/common/basis.hpp"
#include "fsi/common/mesh.hpp"
#include "mesh_test_support.hpp"

namespace {

using namespace fsi::common;
using fsi::mesh_test::expect_error;

// Two triangles of the unit square: (0,1,2) and (0,2,3), with tagged bottom and top sides.
Mesh two_triangles() {
  Mesh m;
  m.dim = 2;
  m.cell_type = CellType::tri3;
  m.x = {0, 0, 1, 0, 1, 1, 0, 1};
  m.cells = {0, 1, 2, 0, 2, 3};
  m.cell_region = {5, 5};
  m.facets = {0, 1, 3, 2};
  m.facet_tag = {1, 3};
  m.boundary_tags = {{"bottom", 1}, {"top", 3}};
  m.region_tags = {{"fluid", 5}};
  m.points = {{"corner", 2}};
  m.source = "two_triangles.msh";
  return m;
}

TEST(CellTypes, Constants) {
  EXPECT_EQ(nodes_per_cell(CellType::tri3), 3);
  EXPECT_EQ(nodes_per_cell(CellType::tri6), 6);
  EXPECT_EQ(nodes_per_cell(CellType::tet4), 4);
  EXPECT_EQ(nodes_per_cell(CellType::tet10), 10);
  EXPECT_EQ(nodes_per_facet(CellType::tri6), 3);
  EXPECT_EQ(nodes_per_facet(CellType::tet10), 6);
  EXPECT_EQ(vertices_per_cell(CellType::tet10), 4);
  EXPECT_EQ(facets_per_cell(CellType::tri6), 3);
  EXPECT_EQ(cell_degree(CellType::tet10), 2);
  EXPECT_EQ(cell_dimension(CellType::tri6), 2);
  EXPECT_STREQ(cell_type_name(CellType::tet10), "tet10");
  EXPECT_EQ(linear_cell_type(CellType::tet10), CellType::tet4);
  EXPECT_EQ(linear_cell_type(CellType::tri3), CellType::tri3);
}

// Each local facet is opposite its vertex, its P2 nodes are the midpoints of its vertices in the
// facet's own (v0 v1 e01 / v0 v1 v2 e01 e12 e20) order, and it winds with the outward normal.
template <class Basis>
void expect_outward_facets(CellType type) {
  constexpr int d = Basis::dim;
  const Eigen::Matrix<double, d, 1> centroid = Eigen::Matrix<double, d, 1>::Constant(1.0 / (d + 1));
  for (int f = 0; f < facets_per_cell(type); ++f) {
    const int* local = facet_local_nodes(type, f);
    std::set<int> vertices(local, local + d);
    EXPECT_EQ(vertices.count(f), 0u) << "facet " << f << " contains its opposite vertex";
    const auto a = Basis::node(local[0]), b = Basis::node(local[1]);
    Eigen::Matrix<double, d, 1> normal;
    if constexpr (d == 2) {
      normal << (b - a)[1], -(b - a)[0];  // tangent rotated clockwise: outward for a CCW cell
    } else {
      normal = (b - a).cross(Basis::node(local[2]) - a);
    }
    EXPECT_GT(normal.dot(a - centroid), 0.0) << "facet " << f << " winds inward";
    if (Basis::degree == 2) {
      const int nv = d;
      for (int e = 0; e < (d == 2 ? 1 : 3); ++e) {
        const int i = local[e], j = local[(e + 1) % nv];
        const typename Basis::Point mid = 0.5 * (Basis::node(i) + Basis::node(j));
        EXPECT_LE((Basis::node(local[nv + e]) - mid).norm(), 1e-15) << "facet " << f;
      }
    }
  }
}

TEST(CellTypes, LocalFacetsWindOutward) {
  expect_outward_facets<P1Triangle>(CellType::tri3);
  expect_outward_facets<P2Triangle>(CellType::tri6);
  expect_outward_facets<P1Tetrahedron>(CellType::tet4);
  expect_outward_facets<P2Tetrahedron>(CellType::tet10);
}

TEST(MeshTags, LookupsAndBoundaryNodes) {
  const Mesh m = two_triangles();
  EXPECT_EQ(m.num_nodes(), 4);
  EXPECT_EQ(m.num_cells(), 2);
  EXPECT_EQ(m.num_facets(), 2);
  EXPECT_EQ(m.boundary_tag("top"), 3);
  EXPECT_EQ(m.region_tag("fluid"), 5);
  EXPECT_EQ(m.point("corner"), 2);
  EXPECT_EQ(m.boundary_nodes("top"), (std::vector<std::int32_t>{2, 3}));
}

TEST(MeshTags, MissingTagNamesFileTagAndAvailableTags) {
  const Mesh m = two_triangles();
  expect_error([&] { m.boundary_tag("inlet"); },
               {"two_triangles.msh", "boundary tag named 'inlet'", "the mesh has bottom, top"});
  expect_error([&] { m.region_tag("solid"); }, {"two_triangles.msh", "'solid'", "fluid"});
  expect_error([&] { m.point("A"); }, {"named point named 'A'", "corner"});
  expect_error([&] { m.boundary_nodes("wall"); }, {"'wall'"});
  Mesh untagged = two_triangles();
  untagged.points.clear();
  expect_error([&] { untagged.point("A"); }, {"the mesh has none"});
}

TEST(MeshTopology, NodeToCells) {
  const Adjacency a = node_to_cells(two_triangles());
  ASSERT_EQ(a.size(), 4);
  EXPECT_EQ(a.count(0), 2);
  EXPECT_EQ(a.count(1), 1);
  EXPECT_EQ(a.count(2), 2);
  EXPECT_EQ(*a.begin(3), 1);
  EXPECT_EQ(std::vector<std::int32_t>(a.begin(2), a.end(2)), (std::vector<std::int32_t>{0, 1}));
}

TEST(MeshTopology, FacetToCell) {
  const Mesh m = two_triangles();
  const FacetCells fc = facet_to_cell(m);
  // bottom (0,1) is facet 2 of cell 0 (opposite vertex 2); top (3,2) is facet 0 of cell 1
  // (opposite vertex 0, nodes 2 3).
  EXPECT_EQ(fc.cell, (std::vector<std::int32_t>{0, 1}));
  EXPECT_EQ(fc.local_facet, (std::vector<int>{2, 0}));
  Mesh broken = m;
  broken.facets = {0, 1, 1, 3};  // (1,3) is no cell's facet
  expect_error([&] { facet_to_cell(broken); },
               {"two_triangles.msh", "tagged facet 1", "nodes 1 3", "not a facet of any cell"});
}

TEST(MeshTopology, InteriorTaggedFacetMapsToLowerCell) {
  Mesh m = two_triangles();
  m.facets = {0, 2};  // the diagonal, shared by both cells
  m.facet_tag = {1};
  const FacetCells fc = facet_to_cell(m);
  EXPECT_EQ(fc.cell[0], 0);
  EXPECT_EQ(fc.local_facet[0], 1);
}

TEST(CellOrientation, AcceptsPositiveCells) {
  EXPECT_NO_THROW(check_cell_orientation(two_triangles()));
}

TEST(CellOrientation, RefusesInvertedCellWithIndexCentroidAndDet) {
  Mesh m = two_triangles();
  m.cells = {0, 1, 2, 0, 3, 2};  // second cell clockwise
  expect_error(
      [&] { check_cell_orientation(m); },
      {"two_triangles.msh", "cell 1", "centroid (0.333333, 0.666667)", "inverted", "det J = -1"});
}

TEST(CellOrientation, RefusesDegenerateCell) {
  Mesh m = two_triangles();
  m.x = {0, 0, 1, 0, 2, 0, 0, 1};  // cell 0 = (0,0),(1,0),(2,0): zero area
  expect_error([&] { check_cell_orientation(m); }, {"cell 0", "degenerate", "det J = 0"});
}

// A P2 triangle whose vertices are fine but whose edge node e12 is pushed across the opposite
// vertex: J changes sign inside the cell, which a vertex-only check would miss.
TEST(CellOrientation, RefusesP2CellInvertedInside) {
  Mesh m;
  m.dim = 2;
  m.cell_type = CellType::tri6;
  m.x = {0, 0, 1, 0, 0, 1, 0.5, 0, 0.5, 0.5, 0, 0.5};
  m.cells = {0, 1, 2, 3, 4, 5};
  m.cell_region = {0};
  m.source = "curved.msh";
  EXPECT_NO_THROW(check_cell_orientation(m));
  m.x[8] = -0.2;  // e12 at (-0.2, -0.2): beyond vertex 0
  m.x[9] = -0.2;
  expect_error([&] { check_cell_orientation(m); }, {"curved.msh", "cell 0", "tri6", "inverted"});
}

TEST(CellOrientation, RefusesInvertedTetrahedron) {
  Mesh m;
  m.dim = 3;
  m.cell_type = CellType::tet4;
  m.x = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.cells = {0, 2, 1, 3};
  m.cell_region = {0};
  expect_error([&] { check_cell_orientation(m); },
               {"mesh: cell 0", "centroid (0.25, 0.25, 0.25)", "det J = -1"});
}

}  // namespace
