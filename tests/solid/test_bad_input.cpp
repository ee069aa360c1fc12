// Bad input is refused before the first step, with a message naming what and where: nu >= 0.5,
// E <= 0, a tag missing from the mesh, a P1 mesh, no support in statics, bad Newmark parameters,
// and the config rules of solid.yaml (file:line, key path).
#include <gtest/gtest.h>

#include <string>

#include "box_mesh.hpp"
#include "fsi/common/config.hpp"
#include "fsi/solid/solid_config.hpp"
#include "fsi/solid/solid_model.hpp"

namespace fsi::solid {
namespace {

using fsi::common::Error;

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "message: " << (text)

const Material kMaterial(MaterialLaw::neo_hookean,
                         LameParameters::from_young_poisson(1e6, 0.3, "test"));

BoundaryConditions fixed_at(const std::string& tag) {
  BoundaryConditions bc;
  bc.dirichlet.push_back(
      {tag, {true, true, true}, {0, 0, 0}, "solid.yaml:9:5: boundary_conditions.0"});
  return bc;
}

TEST(SolidBadInput, RefusesALinearMesh) {
  const std::string msg = error_of(
      [] { SolidModel(testing::box_tri3(2, 1, 1.0, 0.5), kMaterial, 1000.0, fixed_at("left")); });
  EXPECT_CONTAINS(msg, "box_tri3: the solid needs quadratic cells (tri6 in 2D, tet10 in 3D)");
  EXPECT_CONTAINS(msg, "has tri3 cells; mesh the geometry with order 2");
}

TEST(SolidBadInput, RefusesAFixedTagMissingFromTheMesh) {
  const std::string msg = error_of([] {
    SolidModel(testing::box_tri6(2, 1, 1.0, 0.5), kMaterial, 1000.0, fixed_at("clamped"));
  });
  EXPECT_CONTAINS(
      msg, "solid.yaml:9:5: boundary_conditions.0: tag 'clamped' is not in the mesh box_tri6");
  EXPECT_CONTAINS(msg, "(its tags: bottom, left, right, top, corner_00 (point)");
}

TEST(SolidBadInput, RefusesALoadTagMissingFromTheMesh) {
  BoundaryConditions bc = fixed_at("left");
  bc.pressures.push_back({"wet", 1.0, "solid.yaml:12:5: boundary_conditions.1"});
  const std::string msg =
      error_of([&] { SolidModel(testing::box_tri6(2, 1, 1.0, 0.5), kMaterial, 1000.0, bc); });
  EXPECT_CONTAINS(msg,
                  "solid.yaml:12:5: boundary_conditions.1: boundary tag 'wet' is not in the mesh");
}

TEST(SolidBadInput, RefusesAStaticProblemWithoutSupport) {
  const std::string msg =
      error_of([] { SolidModel(testing::box_tri6(2, 1, 1.0, 0.5), kMaterial, 1000.0, {}); });
  EXPECT_CONTAINS(msg, "no displacement is prescribed");
}

TEST(SolidBadInput, RefusesANonPositiveDensity) {
  EXPECT_CONTAINS(error_of([] {
                    SolidModel(testing::box_tri6(2, 1, 1.0, 0.5), kMaterial, 0.0, fixed_at("left"));
                  }),
                  "density must be > 0 (got 0");
}

TEST(SolidBadInput, RefusesAnInvertedReferenceCell) {
  fsi::common::Mesh mesh = testing::box_tri6(2, 1, 1.0, 0.5);
  std::swap(mesh.cells[0], mesh.cells[1]);  // cell 0 now clockwise
  std::swap(mesh.cells[4], mesh.cells[5]);  // keep its edge nodes consistent
  const std::string msg = error_of([&] { SolidModel(mesh, kMaterial, 1000.0, fixed_at("left")); });
  EXPECT_CONTAINS(msg, "box_tri6");
}

// --- solid.yaml rules --------------------------------------------------------------------------

std::string config_error(const std::string& yaml) {
  return error_of([&] {
    const auto doc = fsi::common::config::Document::from_string(yaml, "solid.yaml");
    fsi::common::config::Block root = doc.root("solid");
    (void)read_solid_config(root, "/scene/solid.yaml");
    root.finish();
  });
}

std::string scene(const std::string& material, const std::string& analysis = "analysis: static\n") {
  return "mesh: {file: flag.geo, size: 0.01}\n"
         "material:\n" +
         material +
         "boundary_conditions:\n"
         "  - {type: fixed, tag: clamped}\n" +
         analysis;
}

TEST(SolidBadInput, ConfigAcceptsAValidScene) {
  EXPECT_EQ(
      config_error(scene("  law: neo_hookean\n  density: 1000\n  young: 1e6\n  poisson: 0.3\n")),
      "(no error)");
}

TEST(SolidBadInput, ConfigRefusesPoissonAtOneHalf) {
  const std::string msg =
      config_error(scene("  law: neo_hookean\n  density: 1000\n  young: 1e6\n  poisson: 0.5\n"));
  EXPECT_CONTAINS(msg, "solid.yaml:6:");
  EXPECT_CONTAINS(msg, "material.poisson");
  EXPECT_CONTAINS(msg, "0.5");
}

TEST(SolidBadInput, ConfigRefusesANonPositiveYoungModulus) {
  const std::string msg =
      config_error(scene("  law: neo_hookean\n  density: 1000\n  young: -1e6\n  poisson: 0.3\n"));
  EXPECT_CONTAINS(msg, "solid.yaml:5:");
  EXPECT_CONTAINS(msg, "material.young");
}

TEST(SolidBadInput, ConfigRefusesTwoPairsOfConstants) {
  const std::string msg =
      config_error(scene("  law: neo_hookean\n  density: 1000\n  young: 1e6\n  poisson: 0.3\n  mu: "
                         "1e5\n  lambda: 1e5\n"));
  EXPECT_CONTAINS(msg, "exactly one pair of elastic constants");
}

TEST(SolidBadInput, ConfigRefusesHalfAPair) {
  EXPECT_CONTAINS(config_error(scene("  law: neo_hookean\n  density: 1000\n  young: 1e6\n")),
                  "poisson is required with young");
}

TEST(SolidBadInput, ConfigRefusesAnUnknownLawAndAnUnknownKey) {
  EXPECT_CONTAINS(
      config_error(scene("  law: hooke\n  density: 1000\n  young: 1e6\n  poisson: 0.3\n")),
      "material.law");
  EXPECT_CONTAINS(
      config_error(scene("  law: neo_hookean\n  density: 1000\n  young: 1e6\n  poison: 0.3\n")),
      "poison");
}

TEST(SolidBadInput, ConfigRefusesDynamicsWithoutTimeStepAndBadNewmark) {
  const std::string material =
      "  law: neo_hookean\n  density: 1000\n  young: 1e6\n  poisson: 0.3\n";
  EXPECT_CONTAINS(config_error(scene(material, "analysis: dynamic\ntime: {end_time: 1}\n")),
                  "dt is required for a dynamic run");
  EXPECT_CONTAINS(
      config_error(scene(material,
                         "analysis: dynamic\ntime: {dt: 0.01, end_time: 1}\nnewmark: {beta: 0}\n")),
      "newmark.beta");
  EXPECT_CONTAINS(config_error(scene(material,
                                     "analysis: dynamic\ntime: {dt: 0.01, end_time: 1}\n"
                                     "newmark: {gamma: 0.4}\n")),
                  "newmark.gamma");
}

TEST(SolidBadInput, ConfigRefusesABadBoundaryCondition) {
  const std::string yaml =
      "mesh: {file: flag.geo}\n"
      "material: {law: neo_hookean, density: 1000, young: 1e6, poisson: 0.3}\n"
      "boundary_conditions:\n"
      "  - {type: glued, tag: clamped}\n"
      "analysis: static\n";
  const std::string msg = config_error(yaml);
  EXPECT_CONTAINS(msg, "solid.yaml:4:");
  EXPECT_CONTAINS(msg, "boundary_conditions.0.type");
}

}  // namespace
}  // namespace fsi::solid
