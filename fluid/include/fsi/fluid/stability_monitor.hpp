#pragma once
// Detection of an unstable run after every step: a non-finite velocity or pressure, a speed above
// stability.max_speed, or a kinetic energy above stability.max_kinetic_energy stops the run with a
// diagnosis (step, time, quantity, the worst node, its global index and position, and the estimated
// stable step) before anything of that step is written: the last good output stays on disk.
#include <cstdint>
#include <string>

#include "fsi/fluid/fluid_solver.hpp"

namespace fsi::fluid {

class StabilityMonitor {
 public:
  /// @brief Bounds from the config, with the defaults derived from the largest boundary speed U
  /// (max_speed = 100 U) and the domain volume V (max_kinetic_energy = 1/2 V max_speed^2 / 100).
  /// @note Collective.
  StabilityMonitor(const FluidSolver& solver, const StabilitySettings& settings);

  /// @brief Throw fsi::common::Error (the same on every rank) when the current state is unstable.
  /// @note Collective.
  void check(const FluidSolver& solver) const;

  double max_speed() const { return max_speed_; }
  double max_kinetic_energy() const { return max_kinetic_energy_; }

 private:
  double max_speed_ = 0.0;
  double max_kinetic_energy_ = 0.0;
};

}  // namespace fsi::fluid
