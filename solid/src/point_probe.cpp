#include "fsi/solid/point_probe.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <sstream>

#include "fsi/common/basis.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/geometry.hpp"

namespace fsi::solid {
namespace {

constexpr double kInsideTolerance = 1e-8;  // barycentric: a fraction of the cell's size

/// Reference coordinates of X in cell c by Newton on the quadratic map, started from the affine
/// guess of the vertices. Returns false when the iteration does not settle inside the cell.
template <int Dim>
bool locate_in_cell(const fsi::common::Mesh& mesh, std::int32_t c,
                    const Eigen::Matrix<double, Dim, 1>& X, Eigen::Matrix<double, Dim, 1>& xi) {
  using Basis = fsi::common::LagrangeBasis<Dim, 2>;
  using Map = fsi::common::IsoparametricMap<Basis>;
  const typename Basis::NodeCoordinates nodes =
      fsi::common::gather_cell_coordinates<Basis>(mesh.x.data(), mesh.cell(c));
  const fsi::common::SimplexVertices<Dim> V = nodes.template leftCols<Dim + 1>();
  const fsi::common::AffineSimplexMap<Dim> affine(V);
  xi = affine.reference_coordinates(X);
  const double h = fsi::common::simplex_diameter<Dim>(V);
  for (int it = 0; it < 20; ++it) {
    const Eigen::Matrix<double, Dim, 1> misfit = Map::map(nodes, xi) - X;
    if (misfit.norm() <= 1e-14 * h) {
      break;
    }
    const Map m = Map::evaluate(nodes, xi);
    xi -= m.inverse_jacobian * misfit;
  }
  if ((Map::map(nodes, xi) - X).norm() > 1e-10 * h) {
    return false;
  }
  return xi.minCoeff() >= -kInsideTolerance && xi.sum() <= 1.0 + kInsideTolerance;
}

template <int Dim>
PointProbe locate(const fsi::common::Mesh& mesh, const std::string& name,
                  std::span<const double> coordinates, const std::string& where) {
  using Basis = fsi::common::LagrangeBasis<Dim, 2>;
  const Eigen::Map<const Eigen::Matrix<double, Dim, 1>> X(coordinates.data());
  PointProbe probe;
  probe.name = name;
  for (int k = 0; k < Dim; ++k) {
    probe.reference[k] = X[k];
  }
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) {
    const std::int32_t* nodes = mesh.cell(c);
    // Cheap rejection by the bounding box of the cell's nodes.
    bool outside = false;
    for (int k = 0; k < Dim && !outside; ++k) {
      double lo = std::numeric_limits<double>::max(), hi = -lo;
      for (int a = 0; a < Basis::num_nodes; ++a) {
        lo = std::min(lo, mesh.x[Dim * nodes[a] + k]);
        hi = std::max(hi, mesh.x[Dim * nodes[a] + k]);
      }
      const double margin = 1e-6 * (hi - lo);
      outside = X[k] < lo - margin || X[k] > hi + margin;
    }
    Eigen::Matrix<double, Dim, 1> xi;
    if (outside || !locate_in_cell<Dim>(mesh, c, X, xi)) {
      continue;
    }
    const typename Basis::Values w = Basis::values(xi);
    for (int a = 0; a < Basis::num_nodes; ++a) {
      probe.nodes.push_back(nodes[a]);
      probe.weights.push_back(w[a]);
    }
    return probe;
  }
  std::ostringstream at;
  for (int k = 0; k < Dim; ++k) {
    at << (k ? ", " : "") << X[k];
  }
  FSI_FAIL(where << ": point '" << name << "' at (" << at.str()
                 << ") is not inside the reference solid mesh " << mesh.source);
}

}  // namespace

void PointProbe::evaluate(std::span<const double> field, int components,
                          std::span<double> out) const {
  FSI_ASSERT(out.size() >= static_cast<std::size_t>(components), "output too small");
  for (int k = 0; k < components; ++k) {
    out[k] = 0.0;
  }
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    for (int k = 0; k < components; ++k) {
      out[k] += weights[a] * field[static_cast<std::size_t>(components) * nodes[a] + k];
    }
  }
}

PointProbe locate_point(const fsi::common::Mesh& mesh, const std::string& name,
                        std::span<const double> X, const std::string& where) {
  FSI_CHECK(X.size() == static_cast<std::size_t>(mesh.dim),
            where << ": point '" << name << "' has " << X.size() << " coordinates; the mesh is "
                  << mesh.dim << "D");
  return mesh.dim == 2 ? locate<2>(mesh, name, X, where) : locate<3>(mesh, name, X, where);
}

}  // namespace fsi::solid
