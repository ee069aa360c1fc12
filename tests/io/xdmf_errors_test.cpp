// XdmfWriter refusals: each throws fsi::common::Error on every rank, with a message naming what is
// wrong (so a bad field can never hang the other ranks or reach the file).
#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/xdmf_writer.hpp"
#include "io_test_utils.hpp"
#include "test_meshes.hpp"

namespace fsi::test {
namespace {

using common::DistributedMesh;
using common::XdmfWriter;

int rank() {
  return common::comm_rank(MPI_COMM_WORLD);
}
int size() {
  return common::comm_size(MPI_COMM_WORLD);
}

void expect_error(const std::function<void()>& action, const std::vector<std::string>& fragments) {
  try {
    action();
    ADD_FAILURE() << "expected fsi::common::Error";
  } catch (const common::Error& e) {
    for (const std::string& fragment : fragments) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
          << "'" << fragment << "' not in: " << e.what();
    }
  }
}

class XdmfWriterErrors : public testing::Test {
 protected:
  DistributedMesh dm = common::distribute(unit_square_tri3(4), MPI_COMM_WORLD);
  std::vector<double> scalar = std::vector<double>(dm.num_local_nodes(), 1.0);
};

TEST_F(XdmfWriterErrors, RefusesNaNNamingFieldNodeAndStep) {
  const auto dir = fresh_output_dir("nan");
  XdmfWriter out(dm, dir, "series");
  out.begin_step(0.0);
  out.write_node_field("pressure", scalar, 1);
  out.end_step();
  out.begin_step(0.5);
  // The last global node, on whichever rank owns it.
  const std::int64_t bad = dm.num_global_nodes - 1;
  for (std::int32_t i = 0; i < dm.num_owned_nodes; ++i) {
    if (dm.global_node[i] == bad) {
      scalar[i] = std::numeric_limits<double>::quiet_NaN();
    }
  }
  expect_error([&] { out.write_node_field("pressure", scalar, 1); },
               {"'pressure'", "step 1", "global node " + std::to_string(bad), "x = 1 1"});
  std::vector<double> cells(dm.local.num_cells(), 0.0);
  if (rank() == size() - 1 && !cells.empty()) {
    cells[0] = std::numeric_limits<double>::infinity();
  }
  expect_error([&] { out.write_cell_field("indicator", cells, 1); },
               {"'indicator'", "inf", "global cell"});
  out.end_step();
  // The refused fields never reached the file or the index.
  if (rank() == 0) {
    const XdmfSummary xdmf = parse_xdmf(out.xdmf_path());
    EXPECT_EQ(xdmf.attribute_names,
              (std::vector<std::string>{"cell_region", "pressure", "cell_region"}));
  }
}

TEST_F(XdmfWriterErrors, RefusesBadShapesNamesAndTimes) {
  const auto dir = fresh_output_dir("shapes");
  XdmfWriter out(dm, dir, "series");
  expect_error([&] { out.write_node_field("p", scalar, 1); }, {"outside a step"});
  out.begin_step(1.0);
  expect_error([&] { out.write_node_field("p", scalar, 3); },
               {"3 components", "1 (scalar), 2 (vector) or 4 (tensor)"});
  std::vector<double> short_field(scalar);
  if (rank() == 0) {
    short_field.pop_back();  // wrong on one rank only: every rank must still throw
  }
  expect_error([&] { out.write_node_field("p", short_field, 1); }, {"'p'", "expected"});
  expect_error([&] { out.write_node_field("a/b", scalar, 1); }, {"field name 'a/b'"});
  expect_error([&] { out.write_node_field("cell_region", scalar, 1); }, {"cell_region"});
  out.write_node_field("p", scalar, 1);
  expect_error([&] { out.write_node_field("p", scalar, 1); }, {"written twice"});
  expect_error([&] { out.begin_step(2.0); }, {"still open"});
  expect_error([&] { out.close(); }, {"end_step() first"});
  out.end_step();
  expect_error([&] { out.begin_step(1.0); }, {"greater than the previous one (1)"});
}

TEST_F(XdmfWriterErrors, RefusesBadSeriesNamesAndMultiRankSerialWriter) {
  const auto dir = fresh_output_dir("names");
  expect_error([&] { XdmfWriter(dm, dir, "../escape"); }, {"series name '../escape'"});
  if (size() > 1) {
    expect_error([&] { XdmfWriter(MPI_COMM_WORLD, dir, "solid", unit_square_tri3(2)); },
                 {"one rank"});
  }
}

}  // namespace
}  // namespace fsi::test
