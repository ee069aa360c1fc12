#pragma once
// The time loop of the solid's coupled driver (Oks et al. 2022, Algorithm 1, solid side) with its
// recording and its checks. Private to solid/src/coupled_*.cpp.
//
// The solid is small (~1/200 of the fluid): rank 0 of the solid program holds it whole and lists
// every node to the coupler; further solid ranks hold no nodes and only take part in the
// collective checks, so that an error stops every solid rank together.
#include <mpi.h>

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
#include "fsi/coupler/solid_coupling.hpp"
#include "fsi/coupler/step_control.hpp"
#include "fsi/coupler/stop_watchdog.hpp"
#include "fsi/solid/coupled_extra_inertia.hpp"
#include "fsi/solid/coupled_solid_settings.hpp"
#include "fsi/solid/coupling_points.hpp"
#include "fsi/solid/fsi_solid.hpp"
#include "fsi/solid/point_probe.hpp"
#include "fsi/solid/solid_config.hpp"

namespace fsi::solid {

struct CoupledSolidRunSettings {
  double dt = 0.0;
  std::int64_t steps = 0;      ///< steps to take (end time / dt, or time.max_steps)
  double max_speed = 0.0;      ///< stop when a node is faster (m/s)
  double fluid_density = 0.0;  ///< rho_f
  bool extra_inertia = true;
  std::int64_t output_every = 0;
  std::int64_t qoi_every = 1;
};

/// @brief The state a coupled solid resumes from (coupled_solid_checkpoint.cpp), on every rank.
struct CoupledSolidRestart {
  std::int64_t step = 0;
  std::vector<double> displacement;  ///< d^n
  std::vector<double> velocity;      ///< u~^n, the last interpolated fluid velocity
  std::vector<double> extra_force;   ///< g^n of the extra inertia
};

/// @brief Read the checkpoint `--restart PATH` names. @note Collective over comm.
CoupledSolidRestart read_coupled_solid_restart(MPI_Comm comm, const std::filesystem::path& path,
                                               const std::string& config_hash,
                                               const SolidModel& model);

class CoupledSolidLoop {
 public:
  /// @brief Prepare the state (FsiSolid, extra inertia) on rank 0 and the outputs (solid.xdmf,
  /// solid-qoi.csv). `points` are located in the model's mesh; the first is the tip.
  /// @note Collective over comm (the solid program's communicator).
  /// With `restart`, the state resumes there (and the series continues after its step).
  /// `coupling_points`: where the solid meets the fluid, the coupling's "nodes" (rank 0 uses them;
  /// not null there). `guard` decides the checkpoints and stops, agreed with the fluid's through
  /// the coupling.
  CoupledSolidLoop(MPI_Comm comm, const SolidModel& model, coupler::SolidCoupling& coupling,
                   const std::vector<PointSettings>& points, const CoupledSolidRunSettings& run,
                   const common::RunDirectory& dir, common::Timers& timers, common::RunGuard& guard,
                   CouplingPoints* coupling_points, const CoupledSolidRestart* restart = nullptr);
  ~CoupledSolidLoop();

  /// @brief Take every step, then close the series (the fluid joins it once the coupling ends).
  /// Throws fsi::common::Error on every solid rank when a check fails, and RunStopped (coupling
  /// finalized, checkpoint written) when either program was stopped by a signal. @note Collective.
  void run();

  /// @brief The agreed control of the last step, for the BYE of the normal end (the fluid
  /// writes the final checkpoint when it asks for one).
  coupler::StepControl last_control() const { return agreed_; }

  /// @brief Write the checkpoint of the state after the last step. Called once the fluid has
  /// written its own of the same step (it does on the control it receives), so that a crash in
  /// between leaves the solid behind, never ahead (restore_fluid_state pairs them). @note
  /// Collective.
  void write_checkpoint();

  std::int64_t steps() const { return step_; }
  /// @brief Volume conservation over this run (rank 0): |Omega|/|Omega_0| of the last row of
  /// solid-qoi.csv, and the smallest and largest det F of its start state and its rows. A restarted
  /// run covers its own part only.
  const VolumeStatistics& volume_record() const { return volume_record_; }
  double time() const { return static_cast<double>(step_) * run_.dt; }

 private:
  void step();
  void check_velocity();
  void advance();
  void flag_force(std::span<const double> sent);
  void record();
  void write_fields();
  void decide();  ///< after a step: agree on the checkpoint and stop with the fluid
  void close_outputs();

  MPI_Comm comm_;
  bool root_;  ///< rank 0: holds the solid
  const SolidModel& model_;
  coupler::SolidCoupling& coupling_;
  CoupledSolidRunSettings run_;
  common::Timers& timers_;
  common::RunGuard& guard_;
  coupler::StepControl agreed_{};  ///< of the last step: sent with the next STEP or the BYE
  CouplingPoints* points_;         ///< rank 0: the coupling points and their maps to the nodes
  std::vector<double> incoming_;   ///< the next step's velocities at the points
  std::vector<double> point_positions_, point_forces_;  ///< what is sent, at the points
  std::optional<FsiSolid> solid_;
  std::optional<ExtraInertia> extra_;
  std::vector<PointProbe> probes_;
  std::vector<double> sent_, velocity_, previous_velocity_, flag_force_;
  std::int64_t step_ = 0;
  std::unique_ptr<common::XdmfWriter> fields_;
  std::unique_ptr<common::QoiWriter> series_;
  std::vector<double> von_mises_, jacobian_;
  VolumeStatistics volume_record_;
  common::Progress progress_;
  coupler::StopWatchdog watchdog_;  ///< a stop that the fluid never answers (it has gone)
};

}  // namespace fsi::solid
