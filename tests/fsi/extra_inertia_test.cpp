// The relaxed extra inertia of a solid denser or lighter than the fluid
// (solid/coupled_extra_inertia.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/solid/coupled_extra_inertia.hpp"

namespace {

using fsi::solid::ExtraInertia;

TEST(ExtraInertia, EqualDensitiesNeedNoForce) {
  const std::vector<double> mass{1.0, 1.0};
  const std::vector<char> held{0, 0};
  ExtraInertia extra(mass, held, 1000.0, 1000.0);
  EXPECT_FALSE(extra.active());
  const std::vector<double> u{1.0, -2.0};
  extra.update(u, 1e-3);
  EXPECT_EQ(extra.force()[0], 0.0);
  EXPECT_EQ(extra.force()[1], 0.0);
}

TEST(ExtraInertia, ConvergesToMinusExcessMassTimesAcceleration) {
  // A constant acceleration a: the relaxed force converges geometrically (factor 1 - w per step)
  // to the exact -dm a, with dm = (1 - rho_f/rho_s) m. Held unknowns carry nothing.
  const std::vector<double> mass{2.0, 3.0, 5.0};
  const std::vector<char> held{0, 0, 1};
  const double rho_s = 10000.0, rho_f = 1000.0, dt = 1e-4;
  ExtraInertia extra(mass, held, rho_s, rho_f);
  EXPECT_TRUE(extra.active());
  EXPECT_DOUBLE_EQ(extra.relaxation(), 0.1);
  EXPECT_DOUBLE_EQ(extra.excess_fraction(), 0.9);
  const std::vector<double> a{4.0, -1.0, 7.0};
  std::vector<double> u(3, 0.0);
  for (int n = 1; n <= 400; ++n) {
    for (int i = 0; i < 3; ++i) u[i] = a[i] * n * dt;
    extra.update(u, dt);
  }
  // After 400 steps the transient is 0.9^400 ~ 5e-19 of the force; what is left is the rounding of
  // (u^{n+1} - u^n) / dt, about 1e-16 u / (a dt) = 4e-14 relative at n = 400.
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(extra.force()[i], -0.9 * mass[i] * a[i], 1e-11 * std::abs(mass[i] * a[i])) << i;
    EXPECT_NEAR(extra.acceleration()[i], a[i], 1e-11 * std::abs(a[i])) << i;
  }
  EXPECT_EQ(extra.force()[2], 0.0);
  EXPECT_EQ(extra.acceleration()[2], 0.0);
}

/// One fluid mode of mass m_eff (the fluid mass it moves, >= rho_f V) pushed by a constant force F
/// and carrying the solid of mass rho_s V, stepped as the coupled drivers do: the fluid advances
/// with the force of the previous step, the solid measures the new velocity. Returns the
/// acceleration over the last step and the largest |velocity| seen.
struct ModeRun {
  double acceleration = 0.0;
  double max_speed = 0.0;
};
ModeRun run_mode(double rho_s, double rho_f, double volume, double added_mass_factor, int steps) {
  const double dt = 1e-3, force = 1.0;
  const double m_solid = rho_s * volume;
  const double m_eff = added_mass_factor * rho_f * volume;
  const std::vector<double> mass{m_solid};
  const std::vector<char> held{0};
  ExtraInertia extra(mass, held, rho_s, rho_f);
  std::vector<double> u{0.0};
  ModeRun run;
  double previous = 0.0;
  for (int n = 0; n < steps; ++n) {
    previous = u[0];
    u[0] += dt * (force + extra.force()[0]) / m_eff;  // the fluid step with f^n
    extra.update(u, dt);                              // the solid sees u^{n+1}
    run.max_speed = std::max(run.max_speed, std::abs(u[0]));
  }
  run.acceleration = (u[0] - previous) / dt;
  return run;
}

TEST(ExtraInertia, CoupledModeAcceleratesWithTheSolidsWholeInertia) {
  // The combined body must accelerate as F / (m_eff + dm) for every density ratio tested
  // (0.5 to 10) and beyond, with or without the added mass of the surrounding flow (m_eff / rho_f V
  // = 1, 3). With the plain lagged force (w = 1) the ratio 10 multiplies the error by -9 per step.
  for (double ratio : {0.5, 0.8, 1.0, 2.0, 5.0, 10.0, 100.0}) {
    for (double added : {1.0, 3.0}) {
      const double rho_f = 1000.0, volume = 1e-3;
      const ModeRun run = run_mode(ratio * rho_f, rho_f, volume, added, 4000);
      const double dm = (ratio - 1.0) * rho_f * volume;
      const double expected = 1.0 / (added * rho_f * volume + dm);
      // The error is multiplied by 1 - w (1 + dm / m_eff) per step: at most 0.66 here (ratio 100,
      // added-mass factor 3), so after 4000 steps only rounding is left.
      EXPECT_NEAR(run.acceleration, expected, 1e-8 * expected)
          << "rho_s/rho_f " << ratio << ", added-mass factor " << added;
      EXPECT_TRUE(std::isfinite(run.max_speed));
    }
  }
}

TEST(ExtraInertia, RefusesNonPositiveDensitiesAndMismatchedSizes) {
  const std::vector<double> mass{1.0};
  const std::vector<char> held{0}, two{0, 0};
  EXPECT_THROW(ExtraInertia(mass, held, 0.0, 1000.0), fsi::common::Error);
  EXPECT_THROW(ExtraInertia(mass, held, 1000.0, -1.0), fsi::common::Error);
  EXPECT_THROW(ExtraInertia(mass, two, 1000.0, 1000.0), fsi::common::Error);
}

}  // namespace
