// XDMF/HDF5 series written collectively on 1-3 ranks, read back serially and compared with the
// global mesh and fields; the .xdmf is well-formed and references existing datasets.
#include "fsi/common/xdmf_writer.hpp"

#include <gtest/gtest.h>

#include "fsi/common/distributed_mesh.hpp"
#include "io_test_utils.hpp"
#include "test_meshes.hpp"

namespace fsi::test {
namespace {

using common::DistributedMesh;
using common::Mesh;
using common::XdmfWriter;

int rank() {
  return common::comm_rank(MPI_COMM_WORLD);
}

/// Field values every rank can compute from the global index: exact in binary.
double node_value(std::int64_t g, int k, int step) {
  return g + 0.5 * k + 0.125 * step;
}
double cell_value(std::int64_t c, int k) {
  return -2.0 * c + k;
}

/// Node field of `components` values per local node, from global indices.
std::vector<double> node_field(const DistributedMesh& dm, int components, int step) {
  std::vector<double> v(static_cast<std::size_t>(dm.num_local_nodes()) * components);
  for (std::int32_t i = 0; i < dm.num_local_nodes(); ++i) {
    for (int k = 0; k < components; ++k) {
      v[i * components + k] = node_value(dm.global_node[i], k, step);
    }
  }
  return v;
}

std::vector<double> cell_field(const DistributedMesh& dm, int components) {
  std::vector<double> v(static_cast<std::size_t>(dm.local.num_cells()) * components);
  for (std::int32_t c = 0; c < dm.local.num_cells(); ++c) {
    for (int k = 0; k < components; ++k) {
      v[c * components + k] = cell_value(dm.global_cell[c], k);
    }
  }
  return v;
}

/// The XDMF node order of a cell, from Gmsh's: only tet10 differs (mid-edges 13 and 23 swap).
std::vector<std::int64_t> xdmf_cell(const Mesh& mesh, std::int32_t c) {
  const int npc = common::nodes_per_cell(mesh.cell_type);
  std::vector<std::int64_t> nodes(mesh.cell(c), mesh.cell(c) + npc);
  if (mesh.cell_type == common::CellType::tet10) {
    std::swap(nodes[8], nodes[9]);
  }
  return nodes;
}

void write_two_steps(const DistributedMesh& dm, const std::filesystem::path& dir) {
  XdmfWriter out(dm, dir, "series");
  const int dim = dm.local.dim;
  for (int step = 0; step < 2; ++step) {
    out.begin_step(0.1 * (step + 1));
    out.write_node_field("pressure", node_field(dm, 1, step), 1);
    out.write_node_field("velocity", node_field(dm, dim, step), dim);
    out.write_node_field("stress", node_field(dm, dim * dim, step), dim * dim);
    out.write_cell_field("indicator", cell_field(dm, 1), 1);
    out.end_step();
  }
  EXPECT_EQ(out.num_steps(), 2);
  out.close();
}

void check_geometry_and_topology(const Mesh& global, const std::filesystem::path& h5) {
  const auto x = read_dataset<double>(h5, "/mesh/geometry");
  ASSERT_EQ(x.dims, (std::vector<hsize_t>{static_cast<hsize_t>(global.num_nodes()), 3}));
  for (std::int32_t n = 0; n < global.num_nodes(); ++n) {
    for (int d = 0; d < 3; ++d) {
      EXPECT_EQ(x.values[n * 3 + d], d < global.dim ? global.node(n)[d] : 0.0) << "node " << n;
    }
  }
  const int npc = common::nodes_per_cell(global.cell_type);
  const auto topology = read_dataset<std::int64_t>(h5, "/mesh/topology");
  ASSERT_EQ(topology.dims, (std::vector<hsize_t>{static_cast<hsize_t>(global.num_cells()),
                                                 static_cast<hsize_t>(npc)}));
  for (std::int32_t c = 0; c < global.num_cells(); ++c) {
    const auto expected = xdmf_cell(global, c);
    const std::vector<std::int64_t> row(topology.values.begin() + c * npc,
                                        topology.values.begin() + (c + 1) * npc);
    EXPECT_EQ(row, expected) << "cell " << c;
  }
  const auto region = read_dataset<std::int64_t>(h5, "/mesh/cell_region");
  EXPECT_EQ(region.values,
            std::vector<std::int64_t>(global.cell_region.begin(), global.cell_region.end()));
}

void check_fields(const Mesh& global, const std::filesystem::path& h5) {
  const int dim = global.dim;
  const auto n = static_cast<hsize_t>(global.num_nodes());
  for (int step = 0; step < 2; ++step) {
    const std::string group = "/steps/00000" + std::to_string(step) + "/";
    const auto p = read_dataset<double>(h5, group + "pressure");
    const auto u = read_dataset<double>(h5, group + "velocity");
    const auto s = read_dataset<double>(h5, group + "stress");
    ASSERT_EQ(p.dims, (std::vector<hsize_t>{n, 1}));
    ASSERT_EQ(u.dims, (std::vector<hsize_t>{n, 3}));
    ASSERT_EQ(s.dims, (std::vector<hsize_t>{n, 9}));
    for (std::int64_t g = 0; g < global.num_nodes(); ++g) {
      EXPECT_EQ(p.values[g], node_value(g, 0, step));
      for (int k = 0; k < 3; ++k) {  // vectors padded with zeros to 3 components
        EXPECT_EQ(u.values[g * 3 + k], k < dim ? node_value(g, k, step) : 0.0);
      }
      for (int r = 0; r < 3; ++r) {  // dim x dim row-major tensors padded to 3x3
        for (int c = 0; c < 3; ++c) {
          const double expected = r < dim && c < dim ? node_value(g, r * dim + c, step) : 0.0;
          EXPECT_EQ(s.values[g * 9 + r * 3 + c], expected) << "node " << g << " (" << r << c << ")";
        }
      }
    }
    const auto indicator = read_dataset<double>(h5, group + "indicator");
    ASSERT_EQ(indicator.dims, (std::vector<hsize_t>{static_cast<hsize_t>(global.num_cells()), 1}));
    for (std::int64_t c = 0; c < global.num_cells(); ++c) {
      EXPECT_EQ(indicator.values[c], cell_value(c, 0));
    }
  }
}

void check_xdmf(const Mesh& global, const std::filesystem::path& dir, const char* topology_type) {
  const XdmfSummary xdmf = parse_xdmf(dir / "series.xdmf");
  ASSERT_TRUE(xdmf.well_formed) << read_text(dir / "series.xdmf");
  EXPECT_EQ(xdmf.topology_type, topology_type);
  EXPECT_EQ(xdmf.times, (std::vector<double>{0.1, 0.2}));
  const std::vector<std::string> per_step{"cell_region", "pressure", "velocity", "stress",
                                          "indicator"};
  std::vector<std::string> expected_names = per_step;
  expected_names.insert(expected_names.end(), per_step.begin(), per_step.end());
  EXPECT_EQ(xdmf.attribute_names, expected_names);
  ASSERT_FALSE(xdmf.items.empty());
  for (const DataItem& item : xdmf.items) {
    EXPECT_EQ(item.file, "series.h5");
    const auto data = read_dataset<double>(dir / item.file, item.dataset);
    ASSERT_EQ(data.dims.size(), 2u) << item.dataset << " missing";
    EXPECT_EQ(item.dimensions, std::to_string(data.dims[0]) + " " + std::to_string(data.dims[1]))
        << item.dataset;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "series.xdmf.tmp"));
  (void)global;
}

struct Case {
  const char* name;
  Mesh mesh;
  const char* topology_type;
};

TEST(XdmfWriter, WritesEveryCellTypeInGlobalOrder) {
  const std::vector<Case> cases{
      {"tri3", unit_square_tri3(5), "Triangle"},
      {"tri6", to_quadratic(unit_square_tri3(3)), "Triangle_6"},
      {"tet4", unit_cube_tet4(2), "Tetrahedron"},
      {"tet10", to_quadratic(unit_cube_tet4(2)), "Tetrahedron_10"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const auto dir = fresh_output_dir(std::string("cell_type_") + c.name);
    const DistributedMesh dm = common::distribute(c.mesh, MPI_COMM_WORLD);
    write_two_steps(dm, dir);
    if (rank() == 0) {
      check_geometry_and_topology(c.mesh, dir / "series.h5");
      check_fields(c.mesh, dir / "series.h5");
      check_xdmf(c.mesh, dir, c.topology_type);
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
}

TEST(XdmfWriter, XdmfOnDiskNamesOnlyCompletedSteps) {
  const auto dir = fresh_output_dir("crash_safety");
  const DistributedMesh dm = common::distribute(unit_square_tri3(4), MPI_COMM_WORLD);
  XdmfWriter out(dm, dir, "series");
  EXPECT_FALSE(std::filesystem::exists(out.xdmf_path())) << "no .xdmf before the first step";
  out.begin_step(0.0);
  out.write_node_field("p", node_field(dm, 1, 0), 1);
  out.end_step();
  out.begin_step(1.0);
  out.write_node_field("p", node_field(dm, 1, 1), 1);
  // Mid-step (as after a crash here): the .xdmf on disk still lists only the completed step.
  if (rank() == 0) {
    const XdmfSummary mid = parse_xdmf(out.xdmf_path());
    ASSERT_TRUE(mid.well_formed);
    EXPECT_EQ(mid.times, std::vector<double>{0.0});
  }
  out.end_step();
  if (rank() == 0) {
    EXPECT_EQ(parse_xdmf(out.xdmf_path()).times, (std::vector<double>{0.0, 1.0}));
  }
}

TEST(XdmfWriter, SerialMeshOnOneRankCommunicator) {
  const auto dir = fresh_output_dir("serial_" + std::to_string(rank()));
  const Mesh mesh = to_quadratic(unit_cube_tet4(1));
  {
    XdmfWriter out(MPI_COMM_SELF, dir, "solid", mesh);
    out.begin_step(0.5);
    std::vector<double> u(static_cast<std::size_t>(mesh.num_nodes()) * 3);
    for (std::size_t i = 0; i < u.size(); ++i) {
      u[i] = 0.5 * static_cast<double>(i);
    }
    out.write_node_field("displacement", u, 3);
    out.end_step();
  }
  const auto u = read_dataset<double>(dir / "solid.h5", "/steps/000000/displacement");
  ASSERT_EQ(u.values.size(), static_cast<std::size_t>(mesh.num_nodes()) * 3);
  EXPECT_EQ(u.values.back(), 0.5 * (u.values.size() - 1));
  EXPECT_TRUE(parse_xdmf(dir / "solid.xdmf").well_formed);
}

TEST(XdmfWriter, ReplicatedMeshIsWrittenOnce) {
  const auto dir = fresh_output_dir("replicated");
  const Mesh mesh = unit_square_tri3(3);
  const DistributedMesh dm = common::replicated(mesh, MPI_COMM_WORLD);
  {
    XdmfWriter out(dm, dir, "series");
    out.begin_step(0.0);
    out.write_node_field("p", node_field(dm, 1, 0), 1);
    out.end_step();
  }
  if (rank() == 0) {
    const auto topology = read_dataset<std::int64_t>(dir / "series.h5", "/mesh/topology");
    EXPECT_EQ(topology.values, std::vector<std::int64_t>(mesh.cells.begin(), mesh.cells.end()));
    const auto p = read_dataset<double>(dir / "series.h5", "/steps/000000/p");
    ASSERT_EQ(p.values.size(), static_cast<std::size_t>(mesh.num_nodes()));
    EXPECT_EQ(p.values.back(), node_value(mesh.num_nodes() - 1, 0, 0));
  }
}

}  // namespace
}  // namespace fsi::test
