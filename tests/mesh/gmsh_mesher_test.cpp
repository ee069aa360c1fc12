// Meshing the test .geo files through libgmsh and reading them back: 2D and 3D, P1 and P2, ASCII
// and binary, tags, node counts, node order, parameters, and the errors of the meshing path.
#include "fsi/common/gmsh_mesher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "fsi/common/gmsh_reader.hpp"
#include "mesh_measures.hpp"
#include "mesh_test_support.hpp"

namespace {

using namespace fsi::common;
using fsi::mesh_test::data_dir;
using fsi::mesh_test::expect_error;
using fsi::mesh_test::output_dir;

Mesh mesh_geo(const std::string& geo, int order, bool binary, const std::string& test,
              std::map<std::string, double> parameters = {}) {
  MeshSpec spec;
  spec.file = data_dir() / geo;
  spec.order = order;
  spec.binary = binary;
  spec.parameters = std::move(parameters);
  spec.output_dir = output_dir(test);
  return load_mesh(spec);
}

// Unique vertex pairs of the cells' edges (P1 meshes).
std::size_t count_edges(const Mesh& m) {
  std::set<std::pair<std::int32_t, std::int32_t>> edges;
  const int nv = vertices_per_cell(m.cell_type);
  for (std::int32_t c = 0; c < m.num_cells(); ++c) {
    for (int i = 0; i < nv; ++i) {
      for (int j = i + 1; j < nv; ++j) {
        const auto a = m.cell(c)[i], b = m.cell(c)[j];
        edges.emplace(std::min(a, b), std::max(a, b));
      }
    }
  }
  return edges.size();
}

// Every P2 edge node sits at the midpoint of its edge's vertices (straight edges): this checks the
// local node order of mesh.hpp against what Gmsh writes. A wrong order is off by O(h).
template <int Dim>
double max_edge_node_offset(const Mesh& m) {
  double worst = 0;
  const int nv = Dim + 1;
  for (std::int32_t c = 0; c < m.num_cells(); ++c) {
    for (int e = 0; e < P2Edges<Dim>::count; ++e) {
      const auto& ij = P2Edges<Dim>::vertices[e];
      for (int k = 0; k < Dim; ++k) {
        const double mid = 0.5 * (m.node(m.cell(c)[ij[0]])[k] + m.node(m.cell(c)[ij[1]])[k]);
        worst = std::max(worst, std::abs(m.node(m.cell(c)[nv + e])[k] - mid));
      }
    }
  }
  return worst;
}

void expect_valid(const Mesh& m) {
  EXPECT_NO_THROW(check_cell_orientation(m));
  const FacetCells fc = facet_to_cell(m);
  EXPECT_EQ(static_cast<std::int32_t>(fc.cell.size()), m.num_facets());
  // Each tagged facet's nodes are the cell's local-facet nodes (same set, P2 nodes included).
  const int npf = nodes_per_facet(m.cell_type);
  for (std::int32_t f = 0; f < m.num_facets(); ++f) {
    const int* local = facet_local_nodes(m.cell_type, fc.local_facet[f]);
    std::set<std::int32_t> from_cell, from_facet(m.facet(f), m.facet(f) + npf);
    for (int k = 0; k < npf; ++k) from_cell.insert(m.cell(fc.cell[f])[local[k]]);
    ASSERT_EQ(from_cell, from_facet) << "facet " << f;
  }
}

// Gmsh places boundary edge nodes through the curve's parametrisation, ~1e-12 off the midpoint
// (0.4999999999986718 seen for 0.5).
constexpr double edge_node_tol = 1e-11;

// Area and perimeter sums are exact for a straight polygon up to round-off of O(n) additions.
constexpr double sum_tol = 1e-13;

TEST(GmshMesher, UnitSquareP1Ascii) {
  const Mesh m = mesh_geo("unit_square.geo", 1, false, "square_p1");
  EXPECT_EQ(m.dim, 2);
  EXPECT_EQ(m.cell_type, CellType::tri3);
  EXPECT_GT(m.num_cells(), 20);
  EXPECT_NEAR(fsi::mesh_test::mesh_measure(m), 1.0, sum_tol);
  for (const char* side : {"bottom", "right", "top", "left"}) {
    EXPECT_NEAR(fsi::mesh_test::facet_measure(m, m.boundary_tag(side)), 1.0, sum_tol) << side;
  }
  for (std::int32_t n : m.boundary_nodes("bottom")) EXPECT_EQ(m.node(n)[1], 0.0);
  for (std::int32_t n : m.boundary_nodes("right")) EXPECT_EQ(m.node(n)[0], 1.0);
  EXPECT_EQ(m.region_tags.size(), 1u);
  for (int r : m.cell_region) EXPECT_EQ(r, m.region_tag("fluid"));
  EXPECT_EQ(m.node(m.point("corner"))[0], 1.0);
  EXPECT_EQ(m.node(m.point("corner"))[1], 1.0);
  expect_valid(m);
}

TEST(GmshMesher, P2AddsOneNodePerEdgeAndBinaryEqualsAscii) {
  const Mesh p1 = mesh_geo("unit_square.geo", 1, false, "square_p1_count");
  const Mesh ascii = mesh_geo("unit_square.geo", 2, false, "square_p2_ascii");
  const Mesh binary = mesh_geo("unit_square.geo", 2, true, "square_p2_binary");
  EXPECT_EQ(ascii.cell_type, CellType::tri6);
  EXPECT_EQ(ascii.num_cells(), p1.num_cells());
  EXPECT_EQ(static_cast<std::size_t>(ascii.num_nodes()), p1.num_nodes() + count_edges(p1));
  EXPECT_EQ(ascii.cells, binary.cells);
  EXPECT_EQ(ascii.facets, binary.facets);
  EXPECT_EQ(ascii.facet_tag, binary.facet_tag);
  EXPECT_EQ(ascii.boundary_tags, binary.boundary_tags);
  EXPECT_EQ(ascii.points, binary.points);
  // ASCII .msh prints 16 significant digits; binary keeps all 17.
  ASSERT_EQ(ascii.x.size(), binary.x.size());
  for (std::size_t i = 0; i < ascii.x.size(); ++i) EXPECT_NEAR(ascii.x[i], binary.x[i], 1e-15);
  EXPECT_LE(max_edge_node_offset<2>(binary), edge_node_tol);
  expect_valid(binary);
}

TEST(GmshMesher, UnitCubeP1AndP2) {
  const Mesh p1 = mesh_geo("unit_cube.geo", 1, true, "cube_p1");
  const Mesh p2 = mesh_geo("unit_cube.geo", 2, false, "cube_p2");
  EXPECT_EQ(p1.dim, 3);
  EXPECT_EQ(p1.cell_type, CellType::tet4);
  EXPECT_EQ(p2.cell_type, CellType::tet10);
  EXPECT_EQ(p2.num_cells(), p1.num_cells());
  EXPECT_EQ(static_cast<std::size_t>(p2.num_nodes()), p1.num_nodes() + count_edges(p1));
  for (const Mesh* m : {&p1, &p2}) {
    EXPECT_NEAR(fsi::mesh_test::mesh_measure(*m), 1.0, sum_tol);
    EXPECT_EQ(m->boundary_tags.size(), 6u);
    for (const char* face : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}) {
      EXPECT_NEAR(fsi::mesh_test::facet_measure(*m, m->boundary_tag(face)), 1.0, sum_tol) << face;
    }
    for (std::int32_t n : m->boundary_nodes("zmax")) EXPECT_EQ(m->node(n)[2], 1.0);
    const double* origin = m->node(m->point("origin"));
    EXPECT_EQ(origin[0] + origin[1] + origin[2], 0.0);
    expect_valid(*m);
  }
  // Gmsh's tet10 order is v0 v1 v2 v3 e01 e12 e20 e03 e23 e13, as documented in mesh.hpp.
  EXPECT_LE(max_edge_node_offset<3>(p2), edge_node_tol);
}

TEST(GmshMesher, HoleIsReorientedAndP2FollowsTheCircle) {
  const double r = 0.2, exact_area = 2.0 - M_PI * r * r;
  const Mesh p1 = mesh_geo("rectangle_with_hole.geo", 1, false, "hole_p1");
  const Mesh p2 = mesh_geo("rectangle_with_hole.geo", 2, false, "hole_p2");
  expect_valid(p1);  // the .geo's clockwise loop gives clockwise triangles: reoriented on reading
  expect_valid(p2);
  EXPECT_EQ(p1.boundary_tags.size(), 4u);
  for (std::int32_t n : p2.boundary_nodes("hole")) {
    EXPECT_NEAR(std::hypot(p2.node(n)[0] - 0.5, p2.node(n)[1] - 0.5), r, 1e-12);
  }
  const double error_p1 = std::abs(fsi::mesh_test::mesh_measure(p1) - exact_area);
  const double error_p2 = std::abs(fsi::mesh_test::mesh_measure(p2) - exact_area);
  // Inscribed polygon: P1 misses O(h^2) of the disc; P2 edges on the circle leave O(h^4).
  EXPECT_GT(error_p1, 1e-4);
  EXPECT_LT(error_p2, error_p1 / 50);
}

TEST(GmshMesher, ParameterChangesTheMesh) {
  const Mesh coarse = mesh_geo("unit_square.geo", 1, false, "square_h_coarse", {{"h", 0.5}});
  const Mesh fine = mesh_geo("unit_square.geo", 1, false, "square_h_fine", {{"h", 0.1}});
  EXPECT_GT(fine.num_cells(), 4 * coarse.num_cells());
  // Full ONELAB names work too.
  const Mesh same = mesh_geo("unit_square.geo", 1, false, "square_h_full", {{"Parameters/h", 0.5}});
  EXPECT_EQ(same.cells, coarse.cells);
}

TEST(GmshMesher, MeshingIsDeterministic) {
  const Mesh a = mesh_geo("rectangle_with_hole.geo", 1, false, "hole_det_a");
  const Mesh b = mesh_geo("rectangle_with_hole.geo", 1, false, "hole_det_b");
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.x, b.x);
}

TEST(GmshMesher, UnknownParameterNamesTheDeclaredOnes) {
  expect_error(
      [] {
        mesh_geo("rectangle_with_hole.geo", 1, false, "hole_typo", {{"hh", 0.1}});
      },
      {"rectangle_with_hole.geo", "parameter 'hh'", "Parameters/hh",
       "it declares: Parameters/h, Parameters/r"});
}

TEST(GmshMesher, UnknownParameterNamesWhereItWasSet) {
  MeshSpec spec;
  spec.file = data_dir() / "rectangle_with_hole.geo";
  spec.parameters = {{"h", 0.1}, {"r_hole", 0.2}};
  spec.parameter_origins = {{"r_hole", "fluid.yaml:3:21: mesh.parameters.r_hole"}};
  spec.output_dir = output_dir("hole_origin");
  expect_error([&] { load_mesh(spec); },
               {"parameter 'r_hole'", "it declares: Parameters/h, Parameters/r",
                "it was set by fluid.yaml:3:21: mesh.parameters.r_hole"});
}

TEST(GmshMesher, OptionsSetByOneGeoDoNotLeakIntoTheNext) {
  const Mesh before = mesh_geo("unit_square.geo", 1, false, "leak_before");
  const auto dir = output_dir("leak_geo");
  std::ofstream(dir / "finer.geo")
      << "Mesh.MeshSizeFactor = 0.5;\nMesh.ElementOrder = 2;\n"
      << "Include \"" << std::filesystem::absolute(data_dir() / "unit_square.geo").string()
      << "\";\n";
  MeshSpec spec;
  spec.file = dir / "finer.geo";
  spec.output_dir = dir;
  const Mesh finer = load_mesh(spec);
  EXPECT_EQ(finer.cell_type, CellType::tri3);  // the requested order wins over Mesh.ElementOrder
  EXPECT_GT(finer.num_cells(), 2 * before.num_cells());
  const Mesh after = mesh_geo("unit_square.geo", 1, false, "leak_after");
  EXPECT_EQ(after.cells, before.cells);
}

TEST(GmshMesher, GeoErrorsAreReported) {
  const auto dir = output_dir("geo_errors");
  std::ofstream(dir / "broken.geo") << "Point(1) = {0, 0, 0;\n";
  MeshSpec spec;
  spec.file = dir / "broken.geo";
  spec.output_dir = dir;
  expect_error([&] { load_mesh(spec); },
               {"broken.geo", "Gmsh failed while reading the .geo", "syntax error"});
  // A parse error must not leave Gmsh's parser broken for the next file of the process.
  EXPECT_GT(mesh_geo("unit_square.geo", 1, false, "after_broken").num_cells(), 0);
  spec.file = dir / "missing.geo";
  expect_error([&] { load_mesh(spec); }, {"missing.geo", "geometry file not found"});
  spec.file = data_dir() / "unit_square.geo";
  spec.order = 3;
  expect_error([&] { load_mesh(spec); }, {"mesh order 3 (expected 1 or 2)"});
  spec.file = dir / "mesh.vtk";
  expect_error([&] { load_mesh(spec); }, {"mesh.vtk", "unknown mesh file type '.vtk'"});
}

TEST(GmshMesher, LoadMeshReadsAMshAsIs) {
  MeshSpec spec;
  spec.file = data_dir() / "unit_square.geo";
  spec.output_dir = output_dir("load_msh");
  const Mesh meshed = load_mesh(spec);
  EXPECT_EQ(mesh_file_for(spec), spec.output_dir / "unit_square.msh");
  MeshSpec msh;
  msh.file = mesh_file_for(spec);
  EXPECT_EQ(mesh_file_for(msh), msh.file);
  const Mesh read = load_mesh(msh);
  EXPECT_EQ(read.cells, meshed.cells);
}

TEST(GmshMesher, TruncatedBinaryFileNamesTheByteOffset) {
  const auto dir = output_dir("binary_truncated");
  GmshMeshingOptions opts;
  opts.geo = data_dir() / "unit_cube.geo";
  opts.output = dir / "cube.msh";
  opts.binary = true;
  generate_gmsh_mesh(opts);
  std::ifstream in(opts.output, std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::size_t cut = bytes.find("$Elements") + 200;
  expect_error([&] { parse_gmsh(bytes.substr(0, cut), "cube.msh"); },
               {"cube.msh: byte offset ", "unexpected end of file", "binary data truncated"});
}

}  // namespace
