#pragma once
// One time step for both programs of a coupled run (seed sec. 2.3.3: "The time step is the same for
// both fluid and solid solvers, but the critical time step is dominated by the critical time step
// of the solid problem").
//
// Each program proposes what it knows: its stable step (the fluid: convective and viscous limits of
// its tableau, time_step_limit.hpp; the solid: its wave speed over its element size) times its
// safety factor, and the fixed step its config asks for, if any. The agreed step is
//   * the fixed step, when a config gives one (both fixed steps must be equal), refused when it is
//     above the smaller of the two stable steps unless the check is switched off;
//   * otherwise the smaller of the two proposals.
//
// Protocol (the solid's coupled driver implements the same, solid/coupled_time_step.hpp): with the
// mpmd and split transports both programs share MPI_COMM_WORLD, and every rank of both calls one
// MPI_Allreduce(MIN) of the five doubles of TimeStepProposal::packed(), right after the Participant
// is built and before the coupling handshake. With mpi-port and socket there is no common world:
// each program must then be given the same fixed step (the handshake compares it).
#include <mpi.h>

#include <array>
#include <limits>
#include <optional>
#include <string>

#include "fsi/coupler/settings.hpp"

namespace fsi::fluid {

/// @brief What one program proposes.
struct TimeStepProposal {
  double stable = std::numeric_limits<double>::infinity();  ///< its stable step, no safety (s)
  double safety = 1.0;                                      ///< its safety factor (> 0)
  std::optional<double> fixed;  ///< the step its config prescribes, if any (s)
  std::string stable_reason;    ///< what sets `stable`, for the log and the errors

  /// {safety * stable, stable, fixed or inf, -fixed or inf, check ? 0 : 1}: the MIN-reduced
  /// layout (the check is made when either program asks for it).
  std::array<double, 5> packed(bool check) const;
};

/// @brief The agreed step and where it came from.
struct AgreedTimeStep {
  double dt = 0.0;
  double stable = 0.0;      ///< the smaller stable step of the two programs (no safety)
  bool fixed = false;       ///< true when a config prescribed dt
  std::string explanation;  ///< one line for the start-up log
};

/// @brief Agree on the step with the partner program (see the file comment).
///
/// Throws fsi::common::Error on every rank of both programs (they reduce the same data) when the
/// fixed steps differ, when a fixed step exceeds the smaller stable step and `check` is on, or,
/// for the mpi-port and socket transports, when this program has no fixed step.
/// @note Collective over MPI_COMM_WORLD for mpmd/split (both programs); local otherwise.
AgreedTimeStep agree_time_step(const TimeStepProposal& mine, coupler::TransportKind transport,
                               bool check);

}  // namespace fsi::fluid
