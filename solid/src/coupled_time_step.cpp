// The solid's half of the time-step agreement (protocol in coupled_time_step.hpp; the fluid's
// coupled driver reduces the same five numbers in the same order).
#include "fsi/solid/coupled_time_step.hpp"

#include <cmath>
#include <sstream>

#include "fsi/common/error.hpp"

namespace fsi::solid {

std::array<double, 5> TimeStepProposal::packed(bool check) const {
  const double inf = std::numeric_limits<double>::infinity();
  return {safety * stable, stable, fixed ? *fixed : inf, fixed ? -*fixed : inf, check ? 0.0 : 1.0};
}

AgreedTimeStep agree_time_step(const TimeStepProposal& mine, coupler::TransportKind transport,
                               bool check) {
  FSI_ASSERT(mine.stable > 0.0 && mine.safety > 0.0,
             "stable " << mine.stable << ", safety " << mine.safety);
  FSI_ASSERT(!mine.fixed || (*mine.fixed > 0.0 && std::isfinite(*mine.fixed)),
             "fixed dt " << *mine.fixed);
  std::array<double, 5> v = mine.packed(check);
  const bool shared_world =
      transport == coupler::TransportKind::mpmd || transport == coupler::TransportKind::split;
  if (shared_world) {
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_MIN,
                  MPI_COMM_WORLD);
  } else {
    FSI_CHECK(mine.fixed.has_value(),
              "coupling.transport.kind: with '"
                  << coupler::transport_kind_name(transport)
                  << "' the two programs share no MPI world and cannot agree on an automatic "
                     "time step: give the same time.dt to both programs (this program's stable "
                     "step is "
                  << mine.stable << " s: " << mine.stable_reason << ")");
  }
  const double safe = v[0], stable = v[1], fixed_min = v[2], fixed_max = -v[3];
  const bool do_check = v[4] == 0.0;
  const bool mine_sets_stable = mine.stable == stable;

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
                           << (mine_sets_stable ? "this program (" + mine.stable_reason + ")"
                                                : std::string("the partner program"))
                           << ": the explicit coupling would blow up. Lower time.dt, remove it "
                              "for the automatic step, or set coupling.check_time_step: false "
                              "to run anyway");
    out.dt = fixed_min;
    out.fixed = true;
    why << "dt = " << out.dt << " s prescribed by time.dt (stable step " << stable << " s)";
  } else {
    out.dt = safe;
    why << "dt = " << out.dt << " s automatic: the smaller of the two programs' stable steps "
        << "times their safety factors (stable step " << stable << " s, set by "
        << (mine_sets_stable ? "this program: " + mine.stable_reason
                             : std::string("the partner program"))
        << ")";
  }
  out.explanation = why.str();
  return out;
}

}  // namespace fsi::solid
