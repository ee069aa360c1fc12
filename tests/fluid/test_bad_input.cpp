// Bad input is a clear error before the first step: each message names where (file:line:col or
// the tag / file) and what was expected.
#include <gtest/gtest.h>
#include <mpi.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "fluid_test_meshes.hpp"
#include "fsi/common/config.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"
#include "fsi/fluid/fluid_config.hpp"
#include "fsi/fluid/fluid_solver.hpp"

namespace fsi::fluid {
namespace {

namespace fs = std::filesystem;

// A valid config for the unit square mesh (tags left, right, bottom, top); each test breaks it.
const char* const kValid = R"(mesh: {file: square.msh}
fluid: {density: 1.0, kinematic_viscosity: 0.01}
boundary_conditions:
  - {tag: left, type: velocity, profile: parabolic, value: 1.0}
  - {tag: bottom, type: no_slip}
  - {tag: top, type: no_slip}
  - {tag: right, type: traction_free}
time: {scheme: ssp_rk3, end_time: 1.0}
)";

fs::path scratch() {
  const fs::path dir =
      fs::temp_directory_path() / ("fsi_fluid_bad_input_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

FluidConfig read(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  const auto doc =
      common::config::Document::from_string(yaml, (scratch() / "fluid.yaml").string(), overrides);
  return common::config::read(doc, "fluid", [](common::config::Block& root) {
    return read_fluid_config(root, scratch() / "fluid.yaml");
  });
}

// Expect an Error whose message contains every fragment.
template <class F>
void expect_error(F&& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one mentioning '" << fragments.front() << "'";
  } catch (const common::Error& e) {
    const std::string what = e.what();
    for (const auto& fragment : fragments) {
      EXPECT_NE(what.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << what;
    }
  }
}

void build_solver(const FluidConfig& config) {
  const auto mesh = common::distribute(testing::rectangle_mesh(4, 4), MPI_COMM_SELF);
  FluidSolver solver(mesh, config);
}

TEST(BadInput, ValidConfigIsAccepted) {
  const FluidConfig c = read(kValid);
  EXPECT_EQ(c.boundary_conditions.size(), 4u);
  EXPECT_NO_THROW(build_solver(c));
}

TEST(BadInput, BoundaryTagTheMeshLacks) {
  const FluidConfig c = read(std::string(kValid), {"boundary_conditions.0.tag=inflow"});
  expect_error([&] { build_solver(c); },
               {"boundary tag 'inflow' is not in the mesh", "it has: bottom, left, right, top",
                "boundary_conditions.0"});
}

TEST(BadInput, MeshTagWithoutCondition) {
  std::string yaml = kValid;
  yaml.erase(yaml.find("  - {tag: top, type: no_slip}\n"), 29);
  expect_error([&] { build_solver(read(yaml)); }, {"boundary tag 'top' has no condition"});
}

TEST(BadInput, TwoConditionsOnOneTag) {
  std::string yaml = kValid;
  yaml.insert(yaml.find("time:"), "  - {tag: bottom, type: slip}\n");
  expect_error([&] { read(yaml); },
               {"fluid.yaml:8:", "boundary_conditions.4", "'bottom' already has a condition"});
}

TEST(BadInput, FlowRateTableUnsorted) {
  std::ofstream(scratch() / "unsorted.csv") << "time,flow_rate\n0.0,1.0\n0.2,2.0\n0.1,3.0\n";
  const std::string yaml = std::string(kValid).replace(std::string(kValid).find("value: 1.0}"), 11,
                                                       "flow_rate: {table: unsorted.csv}}");
  expect_error([&] { read(yaml); },
               {"unsorted.csv:4", "strictly increasing", "t = 0.1 follows t = 0.2"});
}

TEST(BadInput, FlowRateTableWithNonNumbers) {
  std::ofstream(scratch() / "words.csv") << "# Q(t)\n0.0, 1.0\n0.1, one\n";
  const std::string yaml = std::string(kValid).replace(std::string(kValid).find("value: 1.0}"), 11,
                                                       "flow_rate: {table: words.csv}}");
  expect_error([&] { read(yaml); }, {"words.csv:3", "not a number"});
}

TEST(BadInput, FlowRateTableMissing) {
  const std::string yaml = std::string(kValid).replace(std::string(kValid).find("value: 1.0}"), 11,
                                                       "flow_rate: {table: nowhere.csv}}");
  expect_error([&] { read(yaml); }, {"nowhere.csv", "cannot open"});
}

TEST(BadInput, NonPositiveViscosityAndDensity) {
  expect_error([&] { read(kValid, {"fluid.kinematic_viscosity=0"}); },
               {"fluid.kinematic_viscosity", "must be > 0", "got 0"});
  expect_error([&] { read(kValid, {"fluid.density=-1000"}); },
               {"fluid.density", "must be > 0", "got -1000"});
}

TEST(BadInput, UnknownSchemeAndBadTableau) {
  expect_error([&] { read(kValid, {"time.scheme=rk5"}); }, {"time.scheme", "rk4"});
  std::string yaml = kValid;
  yaml.replace(yaml.find("scheme: ssp_rk3"), 15,
               "tableau: {a: [0, 0.5, 1, 0], b: [0.5, 0.5], c: [0, 1], order: 2}");
  expect_error([&] { read(yaml); }, {"fluid.yaml:8:", "time.tableau", "strictly lower triangular"});
}

TEST(BadInput, VelocityNeedsValueOrFlowRate) {
  std::string yaml = kValid;
  yaml.replace(yaml.find(", value: 1.0}"), 13, "}");
  expect_error([&] { read(yaml); }, {"boundary_conditions.0", "exactly one of value"});
}

TEST(BadInput, UnknownKeySuggestsTheRightOne) {
  std::string yaml = kValid;
  yaml.replace(yaml.find("end_time"), 8, "end_tim");
  expect_error([&] { read(yaml); }, {"end_tim", "end_time"});
}

TEST(BadInput, ProbeNamesOfThePressureDifference) {
  std::string yaml = kValid;
  yaml += "quantities:\n  probes: [{name: a, x: [0.5, 0.5]}]\n  pressure_difference: [a, b]\n";
  expect_error([&] { read(yaml); }, {"quantities.pressure_difference", "'b'"});
}

TEST(BadInput, ForceReferenceLengthAndAreaExcludeEachOther) {
  const std::string force = "quantities:\n  forces: [{name: body, boundaries: [bottom], ";
  const std::string both =
      kValid + force + "reference_velocity: 1, reference_length: 0.1, reference_area: 0.04}]\n";
  expect_error([&] { read(both); }, {"quantities.forces", "reference_area", "exclude each other"});
  const std::string no_measure = kValid + force + "reference_velocity: 1}]\n";
  expect_error([&] { read(no_measure); },
               {"reference_velocity", "reference_length (2D) or reference_area (3D)"});
  const std::string area = kValid + force + "reference_velocity: 0.2, reference_area: 0.041}]\n";
  const FluidConfig config = read(area);
  ASSERT_EQ(config.quantities.forces.size(), 1u);
  EXPECT_EQ(config.quantities.forces[0].reference_area, 0.041);
  EXPECT_FALSE(config.quantities.forces[0].reference_length.has_value());
}

// mesh.parameters: the .geo's other numbers by name, from the file and from --set; the names
// themselves are checked by the mesher against the .geo (tests/mesh/gmsh_mesher_test.cpp).
TEST(MeshParameters, AreReadFromTheFileAndFromSet) {
  std::string yaml = kValid;
  yaml.replace(yaml.find("{file: square.msh}"), 18,
               "{file: scene.geo, size: 0.01, parameters: {h_far: 0.04}}");
  const FluidConfig config = read(yaml, {"mesh.parameters.box_x0=0.2"});
  EXPECT_EQ(config.mesh.parameters.values,
            (std::map<std::string, double>{{"box_x0", 0.2}, {"h_far", 0.04}}));
  // Each name is located where it was written: its value in the file, or its --set.
  const auto& origins = config.mesh.parameters.origins;
  ASSERT_EQ(origins.size(), 2u);
  const std::string h_far_at = "/fluid.yaml:1:57: mesh.parameters.h_far";  // the value 0.04
  EXPECT_TRUE(origins.at("h_far").ends_with(h_far_at)) << origins.at("h_far");
  EXPECT_EQ(origins.at("box_x0"), "--set mesh.parameters.box_x0=0.2: mesh.parameters.box_x0");
  // Without the block there are none, and no origins.
  std::string plain = kValid;
  plain.replace(plain.find("{file: square.msh}"), 18, "{file: scene.geo, size: 0.01}");
  EXPECT_TRUE(read(plain).mesh.parameters.values.empty());
  EXPECT_TRUE(read(plain).mesh.parameters.origins.empty());
}

TEST(MeshParameters, RefuseTheMeshSizeAMshAndNonNumbers) {
  std::string geo = kValid;
  geo.replace(geo.find("{file: square.msh}"), 18, "{file: scene.geo, size: 0.01}");
  expect_error([&] { read(geo, {"mesh.parameters.h=0.02"}); },
               {"mesh.parameters.h", "is the mesh size: set it with mesh.size"});
  expect_error([&] { read(geo, {"mesh.parameters.h_far=fine"}); },
               {"mesh.parameters.h_far", "'fine'"});
  expect_error([&] { read(kValid, {"mesh.parameters.h_far=0.04"}); },
               {"mesh.parameters", "only applies to a .geo mesh.file"});
}

}  // namespace
}  // namespace fsi::fluid
