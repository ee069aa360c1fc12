// Point values of P1 fields (pressure probes).
#include "fsi/fluid/point_probes.hpp"

#include <Eigen/Dense>

#include "fsi/common/error.hpp"
#include "fsi/common/geometry.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/reductions.hpp"

namespace fsi::fluid {
namespace {

// Barycentric coordinates of p in owned cell c when it lies inside (tolerance 1e-10: a point on a
// shared facet is inside both cells, either gives the same P1 value).
template <int D>
bool locate(const common::Mesh& m, std::int32_t c, const double* p, double* weights) {
  common::SimplexVertices<D> V;
  for (int a = 0; a <= D; ++a) {
    for (int k = 0; k < D; ++k) V(k, a) = m.node(m.cell(c)[a])[k];
  }
  Eigen::Matrix<double, D, 1> x;
  for (int k = 0; k < D; ++k) x[k] = p[k];
  const common::AffineSimplexMap<D> map(V);
  if (!map.contains(x, 1e-10))
    return false;
  const auto l = map.barycentric(x);
  for (int a = 0; a <= D; ++a) weights[a] = l[a];
  return true;
}

}  // namespace

PointProbes::PointProbes(const common::DistributedMesh& mesh, std::span<const ProbeSettings> probes)
    : mesh_(mesh) {
  const int d = mesh.local.dim;
  const int rank = common::comm_rank(mesh.comm);
  for (const auto& probe : probes) {
    FSI_CHECK(probe.x.size() == static_cast<std::size_t>(d),
              "quantities.probes '" << probe.name << "': " << probe.x.size()
                                    << " coordinates, expected " << d);
    std::vector<double> w(static_cast<std::size_t>(d + 1), 0.0);
    std::int32_t found = -1;
    for (std::int32_t c = 0; c < mesh.num_owned_cells && found < 0; ++c) {
      const bool inside = d == 2 ? locate<2>(mesh.local, c, probe.x.data(), w.data())
                                 : locate<3>(mesh.local, c, probe.x.data(), w.data());
      if (inside)
        found = c;
    }
    // The lowest rank that found it evaluates it.
    const std::int64_t owner =
        common::global_min(mesh.comm, static_cast<std::int64_t>(found >= 0 ? rank : INT32_MAX));
    std::ostringstream point;
    for (int k = 0; k < d; ++k) point << (k ? ", " : "") << probe.x[k];
    FSI_CHECK(owner != INT32_MAX, "quantities.probes '" << probe.name << "': the point ("
                                                        << point.str() << ") is outside the mesh "
                                                        << mesh.local.source);
    names_.push_back(probe.name);
    cell_.push_back(owner == rank ? found : -1);
    weights_.insert(weights_.end(), w.begin(), w.end());
  }
}

std::vector<double> PointProbes::evaluate(std::span<const double> field) const {
  const int nv = mesh_.local.dim + 1;
  std::vector<double> values(names_.size(), 0.0);
  for (std::size_t p = 0; p < names_.size(); ++p) {
    if (cell_[p] < 0)
      continue;
    const std::int32_t* nodes = mesh_.local.cell(cell_[p]);
    for (int a = 0; a < nv; ++a) values[p] += weights_[nv * p + a] * field[nodes[a]];
  }
  common::global_sum_in_place(mesh_.comm, values);
  return values;
}

int PointProbes::index(const std::string& name) const {
  for (std::size_t p = 0; p < names_.size(); ++p) {
    if (names_[p] == name)
      return static_cast<int>(p);
  }
  return -1;
}

}  // namespace fsi::fluid
