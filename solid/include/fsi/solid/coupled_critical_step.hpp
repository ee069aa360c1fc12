#pragma once
// The critical step of the solid in the explicit staggered coupling (seed sec. 2.3.3): the solid
// nodes move with the interpolated fluid velocity, d^{n+1} = d^n + dt u~^{n+1}, and the elastic
// force acts on the next fluid step. For elastic waves this is the symplectic Euler scheme, stable
// while dt < 2 / omega_max; the usual bound is the time an elastic wave takes to cross the
// smallest element,
//   dt_crit = h_min / c,   c = sqrt((lambda + 2 mu) / rho_eff)   (dilatational wave speed),
// with h_min the smallest altitude over the solid's cells (vertex simplex: 2 area / longest edge in
// 2D, 3 volume / largest face in 3D) and rho_eff the density that carries the fastest modes: the
// smaller of rho_s and rho_f (the fluid carries rho_f at once, the relaxed extra inertia of
// coupled_extra_inertia.hpp follows only slowly).
//
// Why the dilatational speed although the fluid projection removes most of the divergence: the P1
// projection with the stabilising Laplacian (seed eq. 24) leaves a small divergence at the solid's
// scale, and the bound must hold for it. For a St Venant-Kirchhoff or Neo-Hookean solid the
// initial tangent moduli are lambda and mu; large strains stiffen the solid in compression, which
// the safety factor of the coupled run covers (default 0.5).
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
