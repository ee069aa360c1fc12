// Newmark dynamics (Oks et al. 2022, eqs. 41-43): the undamped trapezoidal rule (beta = 1/4, gamma
// = 1/2) conserves the energy of a vibrating cantilever over 1000 steps; gamma > 1/2 dissipates it;
// the frequency of a small vibration matches Euler-Bernoulli beam theory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "box_mesh.hpp"
#include "fsi/solid/newmark.hpp"
#include "fsi/solid/periodic_statistics.hpp"

namespace fsi::solid {
namespace {

// A Turek-Hron-like flag: L = 0.35, H = 0.02, StVK, E = 1.4 MPa, nu = 0.4, rho = 1000.
constexpr double kL = 0.35, kH = 0.02, kRho = 1000.0;
const LameParameters kLame = LameParameters::from_young_poisson(1.4e6, 0.4, "test");

SolidModel cantilever(const fsi::common::Mesh& mesh, MaterialLaw law) {
  BoundaryConditions bc;
  bc.dirichlet.push_back({"left", {true, true, true}, {0, 0, 0}, "test"});
  return SolidModel(mesh, Material(law, kLame), kRho, bc);
}

/// Initial velocity v_y = v_tip (x / L)^2: close to the first bending mode.
std::vector<double> bending_velocity(const SolidModel& model, double v_tip) {
  std::vector<double> v(model.num_dofs(), 0.0);
  for (std::int32_t n = 0; n < model.num_nodes(); ++n) {
    const double x = model.mesh().x[2 * n] / kL;
    v[2 * n + 1] = v_tip * x * x;
  }
  return v;
}

struct EnergyRun {
  double initial = 0.0;
  double max_deviation = 0.0;  ///< max |E(t) - E(0)| over the run
  double final = 0.0;
  std::vector<double> t, tip;
};

EnergyRun run_energy(const SolidModel& model, NewmarkSettings newmark, double v_tip, double dt,
                     int steps) {
  NewtonSettings newton;
  newton.residual_tolerance = 1e-12;
  newton.verbose = std::getenv("SOLID_TEST_VERBOSE") != nullptr;
  NewmarkIntegrator integrator(model, newmark, newton, LinearSolverKind::cholmod);
  const std::vector<double> zero(model.num_dofs(), 0.0);
  integrator.initialize(zero, bending_velocity(model, v_tip));
  const std::int32_t tip = model.mesh().points.at("corner_11");
  EnergyRun r;
  r.initial = integrator.total_energy();
  for (int n = 0; n < steps; ++n) {
    integrator.step(dt);
    const double e = integrator.total_energy();
    r.max_deviation = std::max(r.max_deviation, std::abs(e - r.initial));
    r.t.push_back(integrator.time());
    r.tip.push_back(integrator.displacement()[2 * tip + 1]);
  }
  r.final = integrator.total_energy();
  return r;
}

TEST(SolidDynamics, TrapezoidalRuleConservesEnergyOver1000Steps) {
  const SolidModel model =
      cantilever(testing::box_tri6(12, 2, kL, kH), MaterialLaw::st_venant_kirchhoff);
  // dt = T1 / 93 with T1 ~ 0.93 s; 1000 steps ~ 11 periods. The trapezoidal rule conserves the
  // energy of a linear system exactly; for the geometrically nonlinear flag its energy error is
  // bounded (no drift) and scales with the nonlinearity, i.e. with the amplitude.
  const EnergyRun small = run_energy(model, {}, 0.002, 0.01, 1000);  // tip ~ 0.1 % of L
  const EnergyRun large = run_energy(model, {}, 0.2, 0.01, 1000);    // tip ~ 9 % of L
  const double small_error = small.max_deviation / small.initial;
  const double large_error = large.max_deviation / large.initial;
  ::testing::Test::RecordProperty("relative_energy_error_small", std::to_string(small_error));
  ::testing::Test::RecordProperty("relative_energy_error_large", std::to_string(large_error));
  // Measured 2026-12-14: 1.1e-6 and 1.8e-3. The bounds leave a factor ~4; a first-order or
  // drifting scheme gives > 1e-2 over these 11 periods.
  EXPECT_LT(small_error, 5e-6);
  EXPECT_LT(large_error, 5e-3);
  // Nonlinear, not a scheme defect: 100 x the amplitude gives > 10 x the relative error.
  EXPECT_GT(large_error, 10 * small_error);
  // No drift: the energy at the end is within the bound of the oscillation.
  EXPECT_LT(std::abs(large.final - large.initial), 5e-3 * large.initial);
}

TEST(SolidDynamics, NumericalDampingWithGammaAboveOneHalfDissipates) {
  const SolidModel model = cantilever(testing::box_tri6(12, 1, kL, kH), MaterialLaw::neo_hookean);
  const double gamma = 0.6;
  const EnergyRun damped = run_energy(
      model, {.beta = 0.25 * (gamma + 0.5) * (gamma + 0.5), .gamma = gamma}, 0.02, 0.025, 400);
  // The damping ratio of the first mode is ~ (gamma - 1/2) omega dt / 2 ~ 0.008: e^(-2 zeta omega
  // t) over 10 s keeps < 40 % of the energy; the undamped run keeps all of it.
  EXPECT_LT(damped.final, 0.6 * damped.initial);
}

TEST(SolidDynamics, SmallVibrationFrequencyMatchesBeamTheory) {
  const SolidModel model =
      cantilever(testing::box_tri6(24, 2, kL, kH), MaterialLaw::st_venant_kirchhoff);
  const EnergyRun r = run_energy(model, {}, 0.02, 0.01, 400);
  const PeriodicStatistics s = periodic_statistics(r.t, r.tip, 2);
  ASSERT_TRUE(s.valid) << s.reason;
  // Euler-Bernoulli, plane strain: omega_1 = 1.8751^2 sqrt(E' I / (rho A L^4)), E' = E/(1-nu^2).
  const double E_plane = kLame.young() / (1.0 - kLame.poisson() * kLame.poisson());
  const double omega =
      1.8751 * 1.8751 * std::sqrt(E_plane * kH * kH / 12.0 / (kRho * std::pow(kL, 4)));
  // Shear deformation and rotary inertia lower the frequency by ~ (H/L)^2 ~ 0.3 %, the trapezoidal
  // rule by (omega dt)^2 / 12 ~ 0.04 %, the initial velocity excites higher modes: 1 % is safe.
  EXPECT_NEAR(s.frequency, omega / (2.0 * M_PI), 0.01 * omega / (2.0 * M_PI));
}

}  // namespace
}  // namespace fsi::solid
