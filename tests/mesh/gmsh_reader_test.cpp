// The .msh 4.1 reader on small hand-written files: selection, renumbering, tags, orientation, and
// the error messages for malformed input (each names the file and the line).
#include "fsi/common/gmsh_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "mesh_test_support.hpp"

namespace {

using namespace fsi::common;
using fsi::mesh_test::expect_error;

// Unit square as two triangles. Nodes: tag 1 (0,0), 2 (1,0), 4 (0,1), 10 (1,1) and tag 3, which no
// element uses and the reader must drop. Physical groups: curve "bottom" (1), surface "fluid" (2),
// point "corner" (3, at node 10).
const std::string square_msh = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$PhysicalNames
3
1 1 "bottom"
2 2 "fluid"
0 3 "corner"
$EndPhysicalNames
$Entities
1 1 1 0
7 1 1 0 1 3
1 0 0 0 1 0 0 1 1 0
1 0 0 0 1 1 0 1 2 0
$EndEntities
$Nodes
3 5 1 10
0 7 0 1
10
1 1 0
1 1 0 1
2
1 0 0
2 1 0 3
1
4
3
0 0 0
0 1 0
5 5 0
$EndNodes
$Elements
3 4 1 4
0 7 15 1
1 10
1 1 1 1
2 1 2
2 1 2 2
3 1 2 10
4 1 10 4
$EndElements
)";

// Line numbers in square_msh used by the error tests.
constexpr int line_of_version = 2;
constexpr int line_of_node_3_coordinates = 30;  // "5 5 0"
constexpr int line_of_end_elements = 41;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the file";
  return text.replace(at, from.size(), to);
}

TEST(GmshReader, ReadsCellsFacetsPointsAndTags) {
  const Mesh m = parse_gmsh(square_msh, "square.msh");
  EXPECT_EQ(m.source, "square.msh");
  EXPECT_EQ(m.dim, 2);
  EXPECT_EQ(m.cell_type, CellType::tri3);
  // Used Gmsh tags 1, 2, 4, 10 -> 0, 1, 2, 3; tag 3 dropped.
  ASSERT_EQ(m.num_nodes(), 4);
  EXPECT_EQ(m.x, (std::vector<double>{0, 0, 1, 0, 0, 1, 1, 1}));
  EXPECT_EQ(m.cells, (std::vector<std::int32_t>{0, 1, 3, 0, 3, 2}));
  EXPECT_EQ(m.cell_region, (std::vector<int>{2, 2}));
  EXPECT_EQ(m.facets, (std::vector<std::int32_t>{0, 1}));
  EXPECT_EQ(m.facet_tag, (std::vector<int>{1}));
  EXPECT_EQ(m.boundary_tag("bottom"), 1);
  EXPECT_EQ(m.region_tag("fluid"), 2);
  EXPECT_EQ(m.point("corner"), 3);
  EXPECT_EQ(m.boundary_nodes("bottom"), (std::vector<std::int32_t>{0, 1}));
  EXPECT_NO_THROW(check_cell_orientation(m));
}

TEST(GmshReader, SparseNodeTagsGiveTheSameMesh) {
  // Tag 10 -> 1000000: the tag range is far above the node count, so the reader's sorted-list
  // index is used instead of its flat table; the renumbering must not change.
  std::string text =
      replaced(square_msh, "3 5 1 10\n0 7 0 1\n10\n", "3 5 1 1000000\n0 7 0 1\n1000000\n");
  text = replaced(text, "1 10\n1 1 1 1", "1 1000000\n1 1 1 1");
  text = replaced(text, "3 1 2 10\n4 1 10 4", "3 1 2 1000000\n4 1 1000000 4");
  const Mesh sparse = parse_gmsh(text, "sparse.msh");
  const Mesh dense = parse_gmsh(square_msh, "square.msh");
  EXPECT_EQ(sparse.x, dense.x);
  EXPECT_EQ(sparse.cells, dense.cells);
  EXPECT_EQ(sparse.points, dense.points);
}

TEST(GmshReader, DuplicateNodeTagIsRefused) {
  expect_error([&] { parse_gmsh(replaced(square_msh, "1\n4\n3\n", "1\n4\n4\n"), "dup.msh"); },
               {"dup.msh", "node tag 4 is defined twice"});
  // The same through the sparse index.
  std::string text = replaced(square_msh, "1\n4\n3\n", "1\n4\n4\n");
  text = replaced(text, "3 5 1 10\n0 7 0 1\n10\n", "3 5 1 1000000\n0 7 0 1\n1000000\n");
  expect_error([&] { parse_gmsh(text, "dup.msh"); }, {"node tag 4 is defined twice"});
}

TEST(GmshReader, UnnamedGroupsAreNamedByNumberAndUngroupedCellsAreRegionZero) {
  std::string text = replaced(square_msh, "3\n1 1 \"bottom\"\n2 2 \"fluid\"\n", "1\n");
  text = replaced(text, "1 0 0 0 1 1 0 1 2 0", "1 0 0 0 1 1 0 0 0");  // surface in no group
  const Mesh m = parse_gmsh(text, "square.msh");
  EXPECT_EQ(m.boundary_tag("1"), 1);
  EXPECT_TRUE(m.region_tags.empty());
  EXPECT_EQ(m.cell_region, (std::vector<int>{0, 0}));
}

TEST(GmshReader, ReorientsAnEntityWhoseCellsAreAllClockwise) {
  std::string text = replaced(square_msh, "3 1 2 10\n4 1 10 4", "3 1 10 2\n4 1 4 10");
  const Mesh m = parse_gmsh(text, "square.msh");
  EXPECT_EQ(m.cells, (std::vector<std::int32_t>{0, 1, 3, 0, 3, 2}));
  EXPECT_NO_THROW(check_cell_orientation(m));
}

TEST(GmshReader, LeavesMixedOrientationForTheOrientationCheck) {
  const Mesh m = parse_gmsh(replaced(square_msh, "4 1 10 4", "4 1 4 10"), "square.msh");
  expect_error([&] { check_cell_orientation(m); }, {"square.msh", "cell 1", "inverted"});
}

TEST(GmshReader, WrongVersion) {
  expect_error(
      [&] { parse_gmsh(replaced(square_msh, "4.1 0 8", "2.2 0 8"), "square.msh"); },
      {"square.msh:" + std::to_string(line_of_version) + ":", "version '2.2'", "expected 4.1"});
}

TEST(GmshReader, NotAMeshFile) {
  expect_error([] { parse_gmsh("hello world\nthis is not a mesh\n", "notes.txt"); },
               {"notes.txt:1:", "expected '$MeshFormat'", "hello world"});
  expect_error([] { parse_gmsh("", "empty.msh"); }, {"empty.msh:1:", "unexpected end of file"});
}

TEST(GmshReader, GarbageWhereANumberIsExpected) {
  expect_error([&] { parse_gmsh(replaced(square_msh, "5 5 0", "5 five 0"), "square.msh"); },
               {"square.msh:" + std::to_string(line_of_node_3_coordinates) + ":",
                "expected node coordinate (a number), got 'five'"});
}

TEST(GmshReader, TruncatedFile) {
  const std::string cut = square_msh.substr(0, square_msh.find("4 1 10 4"));
  expect_error([&] { parse_gmsh(cut, "square.msh"); },
               {"square.msh:", "unexpected end of file (expected element tag)"});
  const std::string no_elements = square_msh.substr(0, square_msh.find("$Elements"));
  expect_error([&] { parse_gmsh(no_elements, "square.msh"); }, {"no $Elements section"});
}

TEST(GmshReader, SectionShorterThanItsCounts) {
  // Announce 5 elements but give 4: the reader meets $EndElements where an element should be.
  expect_error([&] { parse_gmsh(replaced(square_msh, "3 4 1 4", "3 5 1 4"), "square.msh"); },
               {"$Elements announced 5 elements but its blocks hold 4"});
  expect_error([&] { parse_gmsh(replaced(square_msh, "2 1 2 2\n", "2 1 2 3\n"), "square.msh"); },
               {"square.msh:" + std::to_string(line_of_end_elements) + ":", "found '$EndElements'",
                "section ends early"});
}

TEST(GmshReader, UndefinedNodeTag) {
  expect_error([&] { parse_gmsh(replaced(square_msh, "4 1 10 4", "4 1 10 99"), "square.msh"); },
               {"square.msh:", "surface 1 uses node tag 99", "$Nodes does not define"});
}

TEST(GmshReader, MixedCellTypesAreRefused) {
  std::string text = replaced(square_msh, "3 4 1 4", "4 5 1 5");
  text = replaced(text, "$EndElements", "2 2 9 1\n5 1 2 10 4 4 4\n$EndElements");
  expect_error([&] { parse_gmsh(text, "square.msh"); },
               {"mixed cell types", "type 2 (3-node triangle) in surface 1",
                "type 9 (6-node triangle) in surface 2"});
}

TEST(GmshReader, UnsupportedCellTypeIsRefused) {
  std::string text = replaced(square_msh, "2 1 2 2\n3 1 2 10\n4 1 10 4", "2 1 3 1\n3 1 2 10 4");
  text = replaced(text, "3 4 1 4", "3 3 1 4");
  expect_error([&] { parse_gmsh(text, "square.msh"); },
               {"type 3 (4-node quadrangle)", "only triangles (types 2, 9) and tetrahedra"});
}

TEST(GmshReader, NonPlanarTwoDimensionalMeshIsRefused) {
  expect_error([&] { parse_gmsh(replaced(square_msh, "0 1 0\n5 5 0", "0 1 0.5\n5 5 0"), "s.msh"); },
               {"s.msh", "off the plane z = 0", "max |z| = 0.5"});
}

TEST(GmshReader, CellEntityInTwoRegionsIsRefused) {
  std::string text = replaced(square_msh, "1 0 0 0 1 1 0 1 2 0", "1 0 0 0 1 1 0 2 2 5 0");
  expect_error([&] { parse_gmsh(text, "square.msh"); }, {"surface 1 belongs to 2 physical groups"});
}

TEST(GmshReader, FacetTypeMustMatchCells) {
  std::string text = replaced(square_msh, "1 1 1 1\n2 1 2", "1 1 8 1\n2 1 2 4");
  expect_error([&] { parse_gmsh(text, "square.msh"); },
               {"curve 1 (physical group 'bottom')", "type 8 (3-node line)", "expected type 1"});
}

// Found by fuzzing: triangles on an entity of dimension 5 made the mesh 5-dimensional, and the
// coordinate copy read 5 numbers per node from a buffer of 3.
TEST(GmshReader, EntityDimensionMustMatchTheElementType) {
  std::string text = replaced(square_msh, "2 1 2 2\n3 1 2 10", "5 1 2 2\n3 1 2 10");
  expect_error([&] { parse_gmsh(text, "square.msh"); },
               {"square.msh:", "3-node triangles on an entity of dimension 5",
                "expected 2, the dimension of its element type"});
}

TEST(GmshReader, MissingFile) {
  expect_error([] { read_gmsh("/nonexistent/dir/mesh.msh"); },
               {"/nonexistent/dir/mesh.msh", "cannot open"});
}

TEST(GmshReader, ReadsFromDisk) {
  const auto dir = fsi::mesh_test::output_dir("reader_from_disk");
  std::ofstream(dir / "square.msh") << square_msh;
  const Mesh m = read_gmsh(dir / "square.msh");
  EXPECT_EQ(m.num_cells(), 2);
  EXPECT_EQ(m.source, (dir / "square.msh").string());
}

}  // namespace
