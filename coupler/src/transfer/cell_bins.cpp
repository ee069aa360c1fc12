// Uniform bins over the cells (cell_bins.hpp).
#include "transfer/cell_bins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fsi::coupler::detail {

CellBins::CellBins(const common::Mesh& mesh, std::int32_t num_cells) : dim_(mesh.dim) {
  const int nv = dim_ + 1;
  const double inf = std::numeric_limits<double>::infinity();
  lower_.assign(dim_, inf);
  upper_.assign(dim_, -inf);
  for (std::int32_t c = 0; c < num_cells; ++c) {
    for (int i = 0; i < nv; ++i) {
      const double* x = mesh.node(mesh.cell(c)[i]);
      for (int k = 0; k < dim_; ++k) {
        lower_[k] = std::min(lower_[k], x[k]);
        upper_[k] = std::max(upper_[k], x[k]);
      }
    }
  }
  count_.assign(dim_, 1);
  width_.assign(dim_, 1.0);
  offsets_.assign(2, 0);
  if (num_cells == 0)
    return;

  // About one cell per bin, bins as close to cubes as the box allows.
  double volume = 1.0;
  double max_extent = 0.0;
  for (int k = 0; k < dim_; ++k) max_extent = std::max(max_extent, upper_[k] - lower_[k]);
  const double floor_extent = 1e-12 * max_extent + std::numeric_limits<double>::min();
  for (int k = 0; k < dim_; ++k) volume *= std::max(upper_[k] - lower_[k], floor_extent);
  const double bin_size = std::pow(volume / num_cells, 1.0 / dim_);
  std::int64_t total = 1;
  for (int k = 0; k < dim_; ++k) {
    const double extent = std::max(upper_[k] - lower_[k], floor_extent);
    count_[k] = static_cast<int>(std::clamp(std::ceil(extent / bin_size), 1.0, 4096.0));
    width_[k] = extent / count_[k];
    total *= count_[k];
  }
  // Two passes (count, fill) into a compressed list.
  offsets_.assign(static_cast<std::size_t>(total) + 1, 0);
  auto for_each_bin = [&](std::int32_t c, auto&& visit) {
    int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
    for (int k = 0; k < dim_; ++k) {
      double cmin = std::numeric_limits<double>::infinity(), cmax = -cmin;
      for (int i = 0; i < nv; ++i) {
        const double x = mesh.node(mesh.cell(c)[i])[k];
        cmin = std::min(cmin, x);
        cmax = std::max(cmax, x);
      }
      lo[k] = bin_coordinate(cmin, k);
      hi[k] = bin_coordinate(cmax, k);
    }
    int b[3] = {0, 0, 0};
    for (b[2] = lo[2]; b[2] <= hi[2]; ++b[2]) {
      for (b[1] = lo[1]; b[1] <= hi[1]; ++b[1]) {
        for (b[0] = lo[0]; b[0] <= hi[0]; ++b[0]) visit(bin_index(b));
      }
    }
  };
  for (std::int32_t c = 0; c < num_cells; ++c) {
    for_each_bin(c, [&](std::int64_t bin) { ++offsets_[bin + 1]; });
  }
  for (std::int64_t i = 0; i < total; ++i) offsets_[i + 1] += offsets_[i];
  cells_.resize(static_cast<std::size_t>(offsets_[total]));
  std::vector<std::int64_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::int32_t c = 0; c < num_cells; ++c) {
    for_each_bin(c, [&](std::int64_t bin) { cells_[fill[bin]++] = c; });
  }
}

int CellBins::bin_coordinate(double value, int k) const {
  const double t = (value - lower_[k]) / width_[k];
  return static_cast<int>(std::clamp(std::floor(t), 0.0, static_cast<double>(count_[k] - 1)));
}

std::int64_t CellBins::bin_index(const int* b) const {
  std::int64_t index = 0;
  for (int k = dim_ - 1; k >= 0; --k) index = index * count_[k] + b[k];
  return index;
}

std::pair<const std::int32_t*, const std::int32_t*> CellBins::candidates(const double* x) const {
  for (int k = 0; k < dim_; ++k) {
    // Outside the cells' box (NaN included): no candidates. Points within round-off of the box
    // still land in the edge bins, whose cells the tolerance test then accepts or refuses.
    const double slack = 1e-9 * width_[k];
    if (!(x[k] >= lower_[k] - slack && x[k] <= upper_[k] + slack))
      return {nullptr, nullptr};
  }
  int b[3] = {0, 0, 0};
  for (int k = 0; k < dim_; ++k) b[k] = bin_coordinate(x[k], k);
  const std::int64_t bin = bin_index(b);
  return {cells_.data() + offsets_[bin], cells_.data() + offsets_[bin + 1]};
}

std::vector<std::int32_t> CellBins::candidates_within(const double* x, double radius) const {
  std::vector<std::int32_t> found;
  int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (int k = 0; k < dim_; ++k) {
    if (!(x[k] + radius >= lower_[k] && x[k] - radius <= upper_[k]))
      return found;
    lo[k] = bin_coordinate(x[k] - radius, k);
    hi[k] = bin_coordinate(x[k] + radius, k);
  }
  int b[3] = {0, 0, 0};
  for (b[2] = lo[2]; b[2] <= hi[2]; ++b[2]) {
    for (b[1] = lo[1]; b[1] <= hi[1]; ++b[1]) {
      for (b[0] = lo[0]; b[0] <= hi[0]; ++b[0]) {
        const std::int64_t bin = bin_index(b);
        found.insert(found.end(), cells_.begin() + offsets_[bin],
                     cells_.begin() + offsets_[bin + 1]);
      }
    }
  }
  std::sort(found.begin(), found.end());
  found.erase(std::unique(found.begin(), found.end()), found.end());
  return found;
}

}  // namespace fsi::coupler::detail
