#pragma once
// Private: the outputs of a standalone solid run (XDMF fields, qoi.csv rows, the point history
// kept for the end-of-run statistics).
#include <mpi.h>

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fsi/common/qoi_writer.hpp"
#include "fsi/common/run_directory.hpp"
#include "fsi/common/xdmf_writer.hpp"
#include "fsi/solid/point_probe.hpp"
#include "fsi/solid/solid_model.hpp"

namespace fsi::solid::detail {

class SolidOutput {
 public:
  /// @brief Open solid.xdmf/.h5 (rank 0, on a one-rank communicator) and qoi.csv with the columns
  /// `time_column`, <point>_x, <point>_y[, <point>_z] and `extra_columns`. @note Collective.
  SolidOutput(MPI_Comm comm, const fsi::common::RunDirectory& run, const SolidModel& model,
              std::vector<PointProbe> points, const std::string& time_column,
              const std::vector<std::string>& extra_columns, bool with_velocity);
  ~SolidOutput();

  /// @brief Fields of one output time: displacement, velocity (when enabled), von Mises, J.
  /// @note Collective (rank 0 writes).
  void write_fields(double time, std::span<const double> d, std::span<const double> v);
  /// @brief A qoi.csv row: time, the points' displacements, then `extra` (one per extra column).
  /// The points' values are also kept for point_history().
  void write_qoi(double time, std::span<const double> d, std::span<const double> extra);

  const std::vector<PointProbe>& points() const { return points_; }
  /// Times of the qoi rows written so far.
  const std::vector<double>& times() const { return times_; }
  /// History of point p, component k (one value per qoi row).
  const std::vector<double>& history(std::size_t p, int k) const { return history_[p * dim_ + k]; }
  /// Displacement of point p at d (dim values).
  std::vector<double> point_displacement(std::size_t p, std::span<const double> d) const;

 private:
  const SolidModel& model_;
  int dim_;
  bool with_velocity_;
  MPI_Comm self_ = MPI_COMM_NULL;  ///< rank 0 alone (MPI_COMM_NULL elsewhere)
  std::unique_ptr<fsi::common::XdmfWriter> xdmf_;
  std::unique_ptr<fsi::common::QoiWriter> qoi_;
  std::vector<PointProbe> points_;
  std::vector<double> times_;
  std::vector<std::vector<double>> history_;
  std::vector<double> von_mises_, jacobian_;
};

}  // namespace fsi::solid::detail
