#include "solid_output.hpp"

#include "fsi/common/mpi_utils.hpp"

namespace fsi::solid::detail {

SolidOutput::SolidOutput(MPI_Comm comm, const fsi::common::RunDirectory& run,
                         const SolidModel& model, std::vector<PointProbe> points,
                         const std::string& time_column,
                         const std::vector<std::string>& extra_columns, bool with_velocity)
    : model_(model), dim_(model.dim()), with_velocity_(with_velocity), points_(std::move(points)) {
  const int rank = fsi::common::comm_rank(comm);
  MPI_Comm_split(comm, rank == 0 ? 0 : MPI_UNDEFINED, 0, &self_);
  if (rank == 0) {
    xdmf_ = std::make_unique<fsi::common::XdmfWriter>(self_, run.path(), "solid", model.mesh());
  }
  std::vector<std::string> columns{time_column};
  const char* axes[3] = {"_x", "_y", "_z"};
  for (const PointProbe& p : points_) {
    for (int k = 0; k < dim_; ++k) {
      columns.push_back(p.name + axes[k]);
    }
  }
  columns.insert(columns.end(), extra_columns.begin(), extra_columns.end());
  qoi_ = std::make_unique<fsi::common::QoiWriter>(comm, run.path() / "qoi.csv", columns);
  history_.resize(points_.size() * dim_);
  von_mises_.resize(model.num_nodes());
  jacobian_.resize(model.num_nodes());
}

SolidOutput::~SolidOutput() {
  xdmf_.reset();
  if (self_ != MPI_COMM_NULL) {
    MPI_Comm_free(&self_);
  }
}

void SolidOutput::write_fields(double time, std::span<const double> d, std::span<const double> v) {
  // Every rank evaluates (the same) stresses, so an inverted element throws on all ranks alike.
  model_.nodal_stress_fields(d, von_mises_, jacobian_);
  if (!xdmf_) {
    return;
  }
  xdmf_->begin_step(time);
  xdmf_->write_node_field("displacement", d, dim_);
  if (with_velocity_) {
    xdmf_->write_node_field("velocity", v, dim_);
  }
  xdmf_->write_node_field("von_mises", von_mises_, 1);
  xdmf_->write_node_field("J", jacobian_, 1);
  xdmf_->end_step();
}

std::vector<double> SolidOutput::point_displacement(std::size_t p,
                                                    std::span<const double> d) const {
  std::vector<double> u(dim_);
  points_[p].evaluate(d, dim_, u);
  return u;
}

void SolidOutput::write_qoi(double time, std::span<const double> d, std::span<const double> extra) {
  std::vector<double> row{time};
  for (std::size_t p = 0; p < points_.size(); ++p) {
    const std::vector<double> u = point_displacement(p, d);
    for (int k = 0; k < dim_; ++k) {
      row.push_back(u[k]);
      history_[p * dim_ + k].push_back(u[k]);
    }
  }
  row.insert(row.end(), extra.begin(), extra.end());
  times_.push_back(time);
  qoi_->write_row(row);
}

}  // namespace fsi::solid::detail
