#pragma once
// A uniform grid of bins over this rank's cells: each bin lists the cells whose bounding box
// overlaps it. About one cell per bin, so a point's bin holds a handful of candidates. The fluid
// mesh is fixed, so the bins are built once.
#include <cstdint>
#include <vector>

#include "fsi/common/mesh.hpp"

namespace fsi::coupler::detail {

class CellBins {
 public:
  /// Bins over the first num_cells cells of mesh.
  CellBins(const common::Mesh& mesh, std::int32_t num_cells);

  /// @brief Cells whose bounding box overlaps the bin of x (empty outside the grid).
  std::pair<const std::int32_t*, const std::int32_t*> candidates(const double* x) const;
  /// @brief Cells in every bin overlapping the box [x - radius, x + radius], sorted, unique.
  std::vector<std::int32_t> candidates_within(const double* x, double radius) const;

  /// Lower and upper corner of the cells' bounding box (dim values each; empty when no cells).
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }

 private:
  int bin_coordinate(double value, int k) const;  ///< clamped to the grid
  std::int64_t bin_index(const int* b) const;

  int dim_ = 0;
  std::vector<double> lower_, upper_, width_;
  std::vector<int> count_;  ///< bins per direction
  std::vector<std::int64_t> offsets_;
  std::vector<std::int32_t> cells_;
};

}  // namespace fsi::coupler::detail
