#pragma once
// One time step for both programs of a coupled run (seed sec. 2.3.3: "The time step is the same for
// both fluid and solid solvers, but the critical time step is dominated by the critical time step
// of the solid problem").
//
// Each program proposes what it knows: its stable step (the fluid: convective and viscous limits of
// its tableau, fluid/time_step_limit.hpp; the solid: its wave speed over its element size,
// solid/coupled_critical_step.hpp) times its safety factor, and the fixed step its config asks
// for, if any. A third limit needs both: a solid coupled at its quadrature points
// (solid/coupling_points.hpp) pushes on fluid nodes whose mass is set by the fluid's cells, not by
// its own, so its explicit coupling is stable only while a shear wave of the solid takes a given
// fraction of a step to cross the smallest fluid cell,
//   dt_cells = kFluidCellFraction h_f / c    (h_f: the fluid's smallest cell altitude, c: the
//                                             solid's shear wave speed; safety: the solid's).
// The agreed step is
//   * the fixed step, when a config gives one (both fixed steps must be equal), refused when it is
//     above the smallest stable step unless the check is switched off;
//   * otherwise the smallest proposal.
//
// Protocol: with the mpmd and split transports both programs share MPI_COMM_WORLD, and every rank
// of both calls one MPI_Allreduce(MIN) of the eight doubles of TimeStepProposal::packed(), right
// after the Participant is built and before the coupling handshake. With mpi-port and socket there
// is no common world: each program must then be given the same fixed step (the handshake compares
// it), and the fluid-cell limit is not known to either (the fixed step is the user's).
#include <array>
#include <limits>
#include <optional>
#include <string>

#include "fsi/coupler/settings.hpp"

namespace fsi::coupler {

/// Stable fraction of h_f / c for a solid coupled at quadrature points (see the file comment),
/// h_f being the fluid's smallest altitude. Measured on Turek-Hron FSI3 (c = 44.7 m/s;
/// docs/validation.md, "Coupling at quadrature points"): unstable within 50 steps at 0.78 h_f / c
/// (fluid 7.5 mm, solid 7.5 mm) and at 0.87 (fluid 5 mm, solid 10 mm); stable through the whole
/// run at 0.68, 0.65 and 0.64 (fluid 7.5 / solid 7.5, 5 / 10 and 7.5 / 15 mm). The solid's safety
/// factor applies on top (FSI3: 0.8, so dt = 0.52 h_f / c).
inline constexpr double kFluidCellFraction = 0.65;

/// @brief What one program proposes.
struct TimeStepProposal {
  double stable = std::numeric_limits<double>::infinity();  ///< its stable step, no safety (s)
  double safety = 1.0;                                      ///< its safety factor (> 0)
  std::optional<double> fixed;  ///< the step its config prescribes, if any (s)
  std::string stable_reason;    ///< what sets `stable`, for the log and the errors
  /// The fluid: its smallest cell altitude h_f (m) on this rank; inf from the solid.
  double fluid_cell_size = std::numeric_limits<double>::infinity();
  /// The solid: its shear wave speed c (m/s) when its coupling is bound by the fluid's cells
  /// (coupling points at quadrature points); 0 otherwise and from the fluid.
  double cell_bound_wave_speed = 0.0;

  /// {safety * stable, stable, fixed or inf, -fixed or inf, check ? 0 : 1, fluid_cell_size,
  /// -cell_bound_wave_speed or inf, safety when cell-bound or inf}: the MIN-reduced layout (the
  /// check is made when either program asks for it).
  std::array<double, 8> packed(bool check) const;
};

/// @brief The agreed step and where it came from.
struct AgreedTimeStep {
  double dt = 0.0;
  double stable = 0.0;      ///< the smallest stable step (no safety)
  bool fixed = false;       ///< true when a config prescribed dt
  std::string explanation;  ///< one line for the start-up log
};

/// @brief Agree on the step with the partner program (see the file comment).
///
/// Throws fsi::common::Error on every rank of both programs (they reduce the same data) when the
/// fixed steps differ, when a fixed step exceeds the smallest stable step and `check` is on, or,
/// for the mpi-port and socket transports, when this program has no fixed step.
/// @note Collective over MPI_COMM_WORLD for mpmd/split (both programs); local otherwise.
AgreedTimeStep agree_time_step(const TimeStepProposal& mine, TransportKind transport, bool check);

}  // namespace fsi::coupler
