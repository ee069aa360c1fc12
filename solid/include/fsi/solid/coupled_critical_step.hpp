#pragma once
// The critical step of the solid in the explicit staggered coupling (seed sec. 2.3.3): the solid
// nodes move with the interpolated fluid velocity, d^{n+1} = d^n + dt u~^{n+1}, and the elastic
// force acts on the next fluid step. For elastic waves this is the symplectic Euler scheme, stable
// while dt < 2 / omega_max; the usual bound is the time an elastic wave takes to cross the
// smallest element,
//   dt_crit = h_min / c,   c = sqrt(mu / rho_eff)   (the shear wave speed),
// with h_min the smallest altitude over the solid's cells (vertex simplex: 2 area / longest edge in
// 2D, 3 volume / largest face in 3D) and rho_eff the density that carries the fastest modes: the
// smaller of rho_s and rho_f (the fluid carries rho_f at once, the relaxed extra inertia of
// coupled_extra_inertia.hpp follows only slowly).
//
// Why the shear and not the dilatational speed sqrt((lambda + 2 mu) / rho): the velocity that
// moves the solid is the fluid's, projected to be divergence-free (Oks et al. 2022, eqs. 19-23), so
// the solid deforms isochorically up to the projection's error and carries no dilatational waves
// (Oks et al. 2022 note that the immersed solid is incompressible, §3.1); the lambda part of its
// stress is mostly a gradient that the pressure absorbs. Measured on configs/fsi-tiny (FSI3 flag,
// nu = 0.4, solid h_min = 5.6 mm, fluid h = 20 mm): stable at dt = 1.6 h_min/c_s (2e-4 s), unstable
// at 2.0 (2.5e-4 s), where h_min/c_p = 5.1e-5 s would have been 4x too pessimistic. The coupled
// run's safety factor (default 0.5) keeps a margin of about 3 for large strains, which stiffen the
// solid.
#include <array>
#include <cstdint>

#include "fsi/solid/solid_model.hpp"

namespace fsi::solid {

struct CriticalStep {
  double dt = 0.0;                          ///< h_min / c (s), without a safety factor
  double wave_speed = 0.0;                  ///< c (m/s)
  double min_size = 0.0;                    ///< h_min (m)
  std::int32_t cell = -1;                   ///< the cell with the smallest altitude
  std::array<double, 3> centroid{0, 0, 0};  ///< its centroid (reference configuration)
};

/// @brief The critical step of `model` for the effective density rho_eff (kg/m^3, > 0).
CriticalStep critical_step(const SolidModel& model, double effective_density);

}  // namespace fsi::solid
