#pragma once
// The time loop of the solid's coupled driver (seed Algorithm 1, solid side) with its recording
// and its checks. Private to solid/src/coupled_*.cpp.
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
#include "fsi/common/timer.hpp"
#include "fsi/common/xdmf_writer.hpp"
#include "fsi/coupler/solid_coupling.hpp"
#include "fsi/solid/coupled_extra_inertia.hpp"
#include "fsi/solid/coupled_solid_settings.hpp"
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

class CoupledSolidLoop {
 public:
  /// @brief Prepare the state (FsiSolid, extra inertia) on rank 0 and the outputs (solid.xdmf,
  /// solid-qoi.csv). `points` are located in the model's mesh; the first is the tip.
  /// @note Collective over comm (the solid program's communicator).
  CoupledSolidLoop(MPI_Comm comm, const SolidModel& model, coupler::SolidCoupling& coupling,
                   const std::vector<PointSettings>& points, const CoupledSolidRunSettings& run,
                   const common::RunDirectory& dir, common::Timers& timers);
  ~CoupledSolidLoop();

  /// @brief Take every step, then close the series (the fluid joins it once the coupling ends).
  /// Throws fsi::common::Error on every solid rank when a check fails. @note Collective.
  void run();

  std::int64_t steps() const { return step_; }
  double time() const { return static_cast<double>(step_) * run_.dt; }

 private:
  void step();
  void check_velocity();
  void advance();
  void flag_force(std::span<const double> sent);
  void record();
  void write_fields();

  MPI_Comm comm_;
  bool root_;  ///< rank 0: holds the solid
  const SolidModel& model_;
  coupler::SolidCoupling& coupling_;
  CoupledSolidRunSettings run_;
  common::Timers& timers_;
  std::optional<FsiSolid> solid_;
  std::optional<ExtraInertia> extra_;
  std::vector<PointProbe> probes_;
  std::vector<double> sent_, velocity_, previous_velocity_, flag_force_;
  std::int64_t step_ = 0;
  std::unique_ptr<common::XdmfWriter> fields_;
  std::unique_ptr<common::QoiWriter> series_;
  std::vector<double> von_mises_, jacobian_;
  common::Progress progress_;
};

}  // namespace fsi::solid
