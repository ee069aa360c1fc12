// The solid's critical step in the explicit coupling (solid/coupled_critical_step.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "fsi/common/mesh.hpp"
#include "fsi/solid/coupled_critical_step.hpp"
#include "fsi/solid/material.hpp"
#include "fsi/solid/solid_model.hpp"

namespace {

/// Two tri6 cells: the unit right triangle and a flat one, (0,0) (1,0) (0.5,0.1) shifted to y < 0,
/// whose smallest altitude is 2 * (1 * 0.1 / 2) / 1 = 0.1 (longest edge 1).
fsi::common::Mesh two_triangles() {
  fsi::common::Mesh m;
  m.dim = 2;
  m.cell_type = fsi::common::CellType::tri6;
  m.x = {0,   0,    1,    0,     0,    1,
         0.5, 0,    0.5,  0.5,   0,    0.5,     // cell 0: vertices, then e01 e12 e20
         0.5, -0.1, 0.25, -0.05, 0.75, -0.05};  // cell 1 adds its apex and two midpoints
  m.cells = {0, 1, 2, 3, 4, 5,                  //
             0, 6, 1, 7, 8, 3};                 // (0,0) (0.5,-0.1) (1,0): counter-clockwise
  m.cell_region = {0, 0};
  m.source = "two_triangles";
  return m;
}

TEST(CriticalStep, IsTheSmallestAltitudeOverTheShearWaveSpeed) {
  const auto mesh = two_triangles();
  const auto lame = fsi::solid::LameParameters::from_young_poisson(5.6e6, 0.4, "test");
  const fsi::solid::Material material(fsi::solid::MaterialLaw::st_venant_kirchhoff, lame);
  const fsi::solid::SolidModel model(mesh, material, 1000.0, {}, /*allow_floating=*/true);
  const auto step = fsi::solid::critical_step(model, 1000.0);
  // FSI3's flag: mu = 2e6 Pa, so c = sqrt(2e6 / 1000) = 44.72 m/s.
  EXPECT_NEAR(step.wave_speed, std::sqrt(2e6 / 1000.0), 1e-12);
  EXPECT_NEAR(step.min_size, 0.1, 1e-14);
  EXPECT_EQ(step.cell, 1);
  EXPECT_NEAR(step.centroid[0], 0.5, 1e-15);
  EXPECT_NEAR(step.centroid[1], -0.1 / 3.0, 1e-15);
  EXPECT_NEAR(step.dt, 0.1 / std::sqrt(2e6 / 1000.0), 1e-15);
  // A lighter effective density (rho_eff = min(rho_s, rho_f)) makes waves faster, the step smaller.
  EXPECT_NEAR(fsi::solid::critical_step(model, 500.0).dt, step.dt / std::sqrt(2.0), 1e-15);
}

}  // namespace
