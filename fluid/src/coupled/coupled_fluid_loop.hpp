#pragma once
// The time loop of the fluid's coupled driver (Oks et al. 2022, Algorithm 1, fluid side) with its
// recording and its checks. Private to fluid/src/coupled_*.cpp.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "fsi/common/progress.hpp"
#include "fsi/common/qoi_writer.hpp"
#include "fsi/common/run_directory.hpp"
#include "fsi/common/run_guard.hpp"
#include "fsi/common/timer.hpp"
#include "fsi/common/xdmf_writer.hpp"
#include "fsi/coupler/fluid_coupling.hpp"
#include "fsi/coupler/stop_watchdog.hpp"
#include "fsi/fluid/coupled_fluid_settings.hpp"
#include "fsi/fluid/fluid_solver.hpp"
#include "fsi/fluid/forces.hpp"

namespace fsi::fluid {

class CoupledFluidLoop {
 public:
  /// @brief Prepare the outputs (fluid.xdmf, fluid-qoi.csv), the body reaction and the checks.
  /// `guard` decides the checkpoints and stops (agreed with the solid through the coupling);
  /// `force` is the spread coupling force to start from (a restart's; empty: zero), and a
  /// restarted run (`restarted`) continues the series after its step.
  /// @note Collective over the fluid's communicator.
  CoupledFluidLoop(FluidSolver& solver, coupler::FluidCoupling& coupling,
                   const CoupledFluidSettings& settings, double dt, double end_time,
                   const common::RunDirectory& run, common::Timers& timers, common::RunGuard& guard,
                   std::vector<double> force = {}, bool restarted = false);

  /// @brief Step until the solid finalizes (it owns the end time), then finalize the coupling.
  /// Throws fsi::common::Error on every fluid rank when the flow diverges or outgrows dt, and
  /// RunStopped (checkpoint written, coupling finalized) when either program was stopped by a
  /// signal. @note Collective.
  void run();

  std::int64_t steps() const { return solver_.steps(); }

 private:
  void step();                    ///< one pass of Algorithm 1 on the fluid side
  void check_flow();              ///< finite and bounded speed, every step
  void check_convective_limit();  ///< the current stable step against dt, every N steps
  void record();                  ///< a fluid-qoi.csv row
  void write_fields();            ///< an XDMF step
  void follow(const coupler::StepControl& agreed);  ///< the agreed checkpoint (stops: run())
  void stop(const coupler::StepControl& agreed);    ///< end the coupling, throw RunStopped

  FluidSolver& solver_;
  coupler::FluidCoupling& coupling_;
  const CoupledFluidSettings& settings_;
  const double dt_;
  common::Timers& timers_;
  common::RunGuard& guard_;
  std::vector<double> force_;
  std::optional<ReactionForces> body_;
  double max_speed_ = 0.0;
  common::XdmfWriter fields_;
  common::QoiWriter series_;
  common::Progress progress_;
  coupler::StopWatchdog watchdog_;  ///< a stop that the solid never answers (it has gone)
};

}  // namespace fsi::fluid
