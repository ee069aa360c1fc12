// The time-step agreement of the two programs (protocol in time_step_agreement.hpp).
#include "fsi/coupler/time_step_agreement.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fsi/common/error.hpp"

namespace fsi::coupler {

std::array<double, 8> TimeStepProposal::packed(bool check) const {
  const double inf = std::numeric_limits<double>::infinity();
  const bool cell_bound = cell_bound_wave_speed > 0.0;
  return {safety * stable,
          stable,
          fixed ? *fixed : inf,
          fixed ? -*fixed : inf,
          check ? 0.0 : 1.0,
          fluid_cell_size,
          cell_bound ? -cell_bound_wave_speed : inf,
          cell_bound ? safety : inf};
}

AgreedTimeStep agree_time_step(const TimeStepProposal& mine, TransportKind transport, bool check) {
  FSI_ASSERT(mine.stable > 0.0 && mine.safety > 0.0,
             "stable " << mine.stable << ", safety " << mine.safety);
  FSI_ASSERT(!mine.fixed || (*mine.fixed > 0.0 && std::isfinite(*mine.fixed)),
             "fixed dt " << *mine.fixed);
  std::array<double, 8> v = mine.packed(check);
  if (shares_world(transport)) {
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MIN,
                  MPI_COMM_WORLD);
  } else {
    FSI_CHECK(mine.fixed.has_value(),
              "coupling.transport.kind: with '"
                  << transport_kind_name(transport)
                  << "' the two programs share no MPI world and cannot agree on an automatic "
                     "time step: give the same time.dt to both programs (this program's stable "
                     "step is "
                  << mine.stable << " s: " << mine.stable_reason << ")");
  }
  double safe = v[0], stable = v[1];
  const double fixed_min = v[2], fixed_max = -v[3];
  const bool do_check = v[4] == 0.0;
  const bool mine_sets_stable = mine.stable == stable;

  // The fluid-cell limit of a solid coupled at quadrature points (both halves known once reduced).
  const double fluid_cell = v[5], wave_speed = -v[6], cell_safety = v[7];
  std::string cell_reason;
  bool cells_set_stable = false;
  if (std::isfinite(fluid_cell) && std::isfinite(wave_speed) && wave_speed > 0.0) {
    const double cell_stable = kFluidCellFraction * fluid_cell / wave_speed;
    std::ostringstream os;
    os << "the fluid-cell limit of the quadrature-point coupling " << kFluidCellFraction
       << " h_f / c = " << kFluidCellFraction << " x " << fluid_cell << " m / " << wave_speed
       << " m/s = " << cell_stable << " s";
    cell_reason = os.str();
    if (cell_stable < stable) {
      stable = cell_stable;
      cells_set_stable = true;
    }
    safe = std::min(safe, cell_safety * cell_stable);
  }
  // What sets the stable step, for the log ("this program: why") and the refusal ("this program
  // (why)").
  const auto stable_source = [&](const char* open, const char* close) {
    if (cells_set_stable)
      return cell_reason;
    return mine_sets_stable ? std::string("this program") + open + mine.stable_reason + close
                            : std::string("the partner program");
  };

  AgreedTimeStep out;
  out.stable = stable;
  std::ostringstream why;
  if (std::isfinite(fixed_min)) {
    FSI_CHECK(fixed_min == fixed_max,
              "time.dt: the programs prescribe different steps ("
                  << fixed_min << " s and " << fixed_max
                  << " s); a coupled run has one step: give the same time.dt to both, or remove "
                     "it from both for the automatic step");
    FSI_CHECK(!do_check || fixed_min <= stable,
              "time.dt = " << fixed_min << " s is above the stable step " << stable << " s of "
                           << stable_source(" (", ")")
                           << ": the explicit coupling would blow up. Lower time.dt, remove it "
                              "for the automatic step, or set coupling.check_time_step: false "
                              "to run anyway");
    out.dt = fixed_min;
    out.fixed = true;
    why << "dt = " << out.dt << " s prescribed by time.dt (stable step " << stable << " s)";
  } else {
    out.dt = safe;
    why << "dt = " << out.dt
        << " s automatic: the smallest of the stable steps times their safety factors "
        << "(stable step " << stable << " s, set by " << stable_source(": ", "") << ")";
  }
  if (!cell_reason.empty() && !cells_set_stable)
    why << "; " << cell_reason;
  out.explanation = why.str();
  return out;
}

}  // namespace fsi::coupler
