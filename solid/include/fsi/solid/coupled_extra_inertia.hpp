#pragma once
// The extra inertia of a solid denser or lighter than the fluid, carried on the solid side.
//
// In the immersed method the fluid mesh covers the solid, so the fluid already carries the solid
// region's mass at the fluid density rho_f (seed sec. 2.3.1: with rho_s = rho_f, as in FSI3, the
// solid needs no inertia of its own). A solid of density rho_s != rho_f has the excess mass
//   dm_A = (1 - rho_f / rho_s) m_A          (m_A: the solid's lumped mass per unknown, at rho_s)
// and the force it exerts on the fluid is its elastic force minus what it takes to accelerate that
// excess, f_A = f_el,A - dm_A a_A (negative dm: a lighter solid pushes the fluid along).
//
// The acceleration is only known one step late, a^{n+1} = (u~^{n+1} - u~^n) / dt, and the plain
// lagged force g^{n+1} = -dm a^{n+1} is unstable when dm exceeds the fluid mass it acts on: for a
// mode of fluid mass m_f, the increment of velocity is multiplied by -dm/m_f each step, so the
// lag diverges for rho_s > 2 rho_f (Turek-Hron FSI2 has rho_s = 10 rho_f). The force is therefore
// relaxed,
//   g^{n+1} = (1 - w) g^n - w dm a^{n+1},     w = min(1, rho_f / rho_s),
// whose fixed point is the exact g = -dm a. For one mode the combined recursion multiplies the
// error by 1 - w (1 + r_eff), r_eff = dm / m_eff, where m_eff is the fluid mass the mode moves: at
// least the fluid mass inside the solid (rho_f V; more with the added mass of the flow around it),
// so r_eff lies between 0 and r = rho_s / rho_f - 1. With w = 1 / (1 + r) for rho_s >= rho_f, and
// w = 1 for rho_s < rho_f, the factor lies in [0, 1) for every rho_s > 0. The price is a lag of
// about 1 / w steps (10 steps for FSI2), negligible against periods of 10^4 steps.
// tests/fsi/extra_inertia_test.cpp checks the fixed point and the recursion.
//
// Held (Dirichlet) unknowns never move: their excess force is zero.
#include <span>
#include <vector>

namespace fsi::solid {

class ExtraInertia {
 public:
  /// @brief lumped_mass: the solid's lumped mass per unknown (at rho_s); prescribed: 1 for held
  /// unknowns. Throws fsi::common::Error when a density is not positive or the sizes differ.
  ExtraInertia(std::span<const double> lumped_mass, std::span<const char> prescribed,
               double solid_density, double fluid_density);

  /// True when rho_s != rho_f (otherwise force() stays zero and update() does nothing).
  bool active() const { return active_; }
  /// The relaxation weight w = min(1, rho_f / rho_s).
  double relaxation() const { return relaxation_; }
  /// 1 - rho_f / rho_s: the excess mass per unit solid mass.
  double excess_fraction() const { return excess_fraction_; }

  /// @brief Take the velocity of the next step, u~^{n+1} (dim per node, all unknowns), and update
  /// the force: a = (u~^{n+1} - u~^n) / dt, g <- (1 - w) g - w dm a. The first call measures a
  /// from the velocity given to the constructor's start state (rest).
  void update(std::span<const double> velocity, double dt);
  /// @brief Resume from a checkpoint: the velocity of the last update (u~^n) and the force g^n.
  /// Throws fsi::common::Error when a size differs.
  void restore(std::span<const double> previous_velocity, std::span<const double> force);

  /// The current excess-inertia force g (N; N/m in 2D), to add to the elastic force sent to the
  /// fluid. Zero on held unknowns.
  std::span<const double> force() const { return force_; }
  /// The last measured acceleration a (m/s^2), zero on held unknowns.
  std::span<const double> acceleration() const { return acceleration_; }

 private:
  std::vector<double> excess_mass_, previous_velocity_, acceleration_, force_;
  double relaxation_ = 1.0;
  double excess_fraction_ = 0.0;
  bool active_ = false;
};

}  // namespace fsi::solid
