#pragma once
// FSI mode of the solid (Oks et al. 2022, Algorithm 1, lines 10-13): the solid has no inertia or
// time integrator of its own; the immersed coupling moves it with the fluid velocity interpolated
// at its nodes and asks for the nodal forces it exerts back:
//   advance(u~, dt):  d_n+1 = d_n + dt u~_n+1   (Algorithm 1, line 11; Dirichlet unknowns held)
//   forces():         f = f_ext(d_n+1) - f_int(d_n+1) in the deformed state (line 12, eq. 37's
//                     right-hand side minus internal force), to be spread with S = J^T (eq. 52).
//
// Forces on held (Dirichlet) unknowns are the support's reaction, not a force on the fluid:
// forces() returns 0 there and reaction_forces() returns them.
//
// The class only needs a SolidModel; it does not know about the fluid or the transport (the coupler
// drives it). Arrays are node-major, dim values per node.
#include <cstdint>
#include <span>
#include <vector>

#include "fsi/solid/solid_model.hpp"

namespace fsi::solid {

/// @brief The solid as the immersed coupling sees it: positions in, velocities in, forces out.
class FsiSolid {
 public:
  /// @brief Start undeformed (prescribed displacements applied in full) at t = 0.
  explicit FsiSolid(const SolidModel& model);

  int dim() const { return model_.dim(); }
  std::int32_t num_nodes() const { return model_.num_nodes(); }

  /// @brief d <- d + dt * velocity on the free unknowns (Algorithm 1, line 11), then evaluates the
  /// forces in the new state. `velocity` has dim * num_nodes() values. Throws fsi::common::Error on
  /// a wrong size, a non-finite velocity or dt <= 0, and InvertedElementError (state left at the
  /// previous step) when the motion inverts an element.
  void advance(std::span<const double> velocity, double dt);

  /// @brief Replace the displacement (restart, tests); prescribed unknowns are reset to their
  /// values.
  void set_displacement(std::span<const double> d);
  /// @brief Resume from a checkpoint: the displacement d^n as stored (forces evaluated from it,
  /// as after the step that produced it) and the clock of step n.
  void restore(std::span<const double> d, double time, long steps);

  /// Nodal forces f = f_ext - f_int of the current state, 0 on held unknowns (N; N/m in 2D).
  std::span<const double> forces() const { return forces_; }
  /// f_ext - f_int on the held unknowns (0 elsewhere): what the supports carry.
  std::span<const double> reaction_forces() const { return reactions_; }
  /// Current nodal positions x = X + d.
  std::span<const double> positions() const { return positions_; }
  std::span<const double> displacement() const { return d_; }
  /// Elastic energy int psi dV of the current state (J).
  double elastic_energy() const { return energy_; }
  /// Lumped (HRZ) mass per unknown, for couplers that need the solid's excess inertia.
  std::span<const double> lumped_mass() const { return model_.lumped_mass(); }
  double time() const { return time_; }
  long steps() const { return steps_; }

  const SolidModel& model() const { return model_; }

 private:
  void evaluate();

  const SolidModel& model_;
  std::vector<double> d_, positions_, forces_, reactions_, f_int_, f_ext_, previous_;
  double energy_ = 0.0;
  double time_ = 0.0;
  long steps_ = 0;
};

}  // namespace fsi::solid
