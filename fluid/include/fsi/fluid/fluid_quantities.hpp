#pragma once
// The quantities of interest of a fluid run: forces on named bodies (reaction form, forces.hpp),
// pressure probes, the pressure difference, the kinetic energy; one row per step kept in memory
// for the end-of-run analysis (steady values or periodic statistics), every qoi_every-th row
// written to qoi.csv by the caller.
//
// Column names: time, dt, then per force [<name>_]drag, lift, drag_coefficient, lift_coefficient
// (the prefix only when there are several forces; coefficients only with a reference), p_<probe>,
// pressure_difference, kinetic_energy, and pressure_iterations for the iterative solver.
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fsi/fluid/fluid_solver.hpp"
#include "fsi/fluid/forces.hpp"
#include "fsi/fluid/periodic_analysis.hpp"
#include "fsi/fluid/point_probes.hpp"

namespace fsi::fluid {

class FluidQuantities {
 public:
  /// @brief Bind forces and probes to the solver's mesh and ask it for the reaction at the force
  /// nodes. Throws fsi::common::Error for unknown tags or probes outside the mesh. @note
  /// Collective.
  FluidQuantities(FluidSolver& solver, const QuantitySettings& settings);

  const std::vector<std::string>& columns() const { return columns_; }
  /// @brief Evaluate the row of the solver's current state and keep it. @note Collective.
  const std::vector<double>& record(const FluidSolver& solver);
  /// @brief The values of one column over all recorded rows.
  std::span<const double> series(const std::string& column) const;
  std::size_t rows() const { return history_.empty() ? 0 : history_.front().size(); }

  /// @brief The end-of-run scalars: steady values, or periodic statistics (max, min, mean,
  /// amplitude per column, frequency, Strouhal number, whether the flow settled), and, for each
  /// configured reference, <key>_reference and <key>_error (relative). Keys in insertion order.
  std::vector<std::pair<std::string, double>> summary() const;
  /// @brief Text lines "key: value (reference r, error e %)" for the log.
  std::vector<std::string> report_lines() const;
  /// @brief The periodic analysis of the record (valid only for analysis: periodic).
  PeriodicAnalysis periodic() const;

 private:
  const QuantitySettings settings_;
  std::unique_ptr<ReactionForces> forces_;
  std::unique_ptr<PointProbes> probes_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> history_;  ///< per column
  std::vector<double> row_;
  int dp_first_ = -1, dp_second_ = -1;
  bool iterative_ = false;
};

}  // namespace fsi::fluid
