#pragma once
// Boundary conditions on named boundary tags (Gmsh physical groups), as read from the config.
//
// Velocity (Dirichlet, Oks et al. 2022, eq. 3):
//   no_slip                 u = 0
//   velocity                u = amplitude(t) * shape(x) * direction, with
//                           shape = 1 (profile uniform) or the parabola that vanishes on the edges
//                           of the tag's bounding box (profile parabolic: the product over the
//                           tangential axes of 4 s (1 - s), s in [0, 1]; DFG / Turek–Hron inflow),
//                           and amplitude(t) the value (peak velocity) or, for a flow rate Q(t),
//                           scaled so that the flux of the P1 interpolant through the tag is
//                           exactly Q(t) (per unit depth in 2D); direction defaults to the inward
//                           normal.
// Slip / symmetry:          u . n = 0, tangential traction free (the normal component is removed
//                           after every projection; a slip tag must be flat or smooth: split it at
//                           sharp edges).
// Outlets (Neumann for u, Oks et al. 2022, eq. 4, Dirichlet for the pseudo-pressure in eqs. 19/22):
//   traction_free           (nu grad u - p I) n = 0 ("do-nothing"), Phi = 0 on the tag
//   pressure                (nu grad u - p I) n = -p_out(t) n, Phi = p_out(t) / rho on the tag
//
// A node on several tags takes the strongest condition: no_slip > velocity > slip > outlet; among
// conditions of the same kind, the one listed first in the config wins. Velocity Dirichlet and an
// outlet may share a node (corner of wall and outlet): the velocity is prescribed there and so is
// Phi.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fsi/fluid/time_function.hpp"

namespace fsi::fluid {

enum class BoundaryType { no_slip, velocity, slip, traction_free, pressure };
enum class VelocityProfile { uniform, parabolic };
/// @brief What the amplitude of a velocity condition means.
enum class VelocityAmplitude {
  velocity,   ///< amplitude(t) is the velocity magnitude (the peak for a parabolic profile)
  flow_rate,  ///< amplitude(t) is the flow rate Q(t) through the tag (m^3/s, m^2/s in 2D)
};

/// @brief u(t, x) written into u (dim values): an analytic Dirichlet datum.
using VelocityFunction = std::function<void(double t, const double* x, double* u)>;

/// @brief Name of a boundary type as written in the config ("no_slip", ...).
const char* boundary_type_name(BoundaryType type);

/// @brief One boundary condition of the config, not yet bound to a mesh.
struct BoundaryConditionSpec {
  std::string tag;  ///< boundary physical-group name
  BoundaryType type = BoundaryType::no_slip;
  // velocity:
  VelocityProfile profile = VelocityProfile::uniform;
  VelocityAmplitude amplitude_kind = VelocityAmplitude::velocity;
  /// velocity (m/s) or flow rate; outlet pressure (Pa)
  TimeFunction amplitude = TimeFunction::constant(0.0);
  /// unit vector after reading; absent: the tag's inward normal
  std::optional<std::vector<double>> direction;
  /// velocity only, set in code (not from YAML): analytic data u(t, x) that replaces profile,
  /// amplitude and direction (manufactured solutions, analytic inflows such as Womersley's).
  VelocityFunction function;
  std::string where;  ///< "file:line:col: boundary_conditions.K" for messages
};

}  // namespace fsi::fluid
