#include "surface_loads.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "fsi/common/basis.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/quadrature.hpp"

namespace fsi::solid::detail {
namespace {

/// P2 shape functions of a facet tabulated at the facet quadrature points.
template <int Dim>
struct FacetTable {
  static constexpr int num_nodes = Dim == 2 ? 3 : 6;
  static constexpr int param_dim = Dim - 1;
  std::vector<double> weights;
  std::vector<Eigen::Matrix<double, num_nodes, 1>> values;
  std::vector<Eigen::Matrix<double, num_nodes, param_dim>> gradients;

  FacetTable() {
    if constexpr (Dim == 2) {
      // 3-point Gauss-Legendre on [0, 1] (degree 5); line3 order v0 v1 e01.
      const double r = 0.5 * std::sqrt(0.6);
      const double s[3] = {0.5 - r, 0.5, 0.5 + r};
      const double w[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
      for (int q = 0; q < 3; ++q) {
        Eigen::Matrix<double, 3, 1> n;
        n << (1 - s[q]) * (1 - 2 * s[q]), s[q] * (2 * s[q] - 1), 4 * s[q] * (1 - s[q]);
        Eigen::Matrix<double, 3, 1> g;
        g << 4 * s[q] - 3, 4 * s[q] - 1, 4 - 8 * s[q];
        weights.push_back(w[q]);
        values.push_back(n);
        gradients.push_back(g);
      }
    } else {
      // tri6 facets list v0 v1 v2 e01 e12 e20: the P2 triangle basis order.
      const fsi::common::BasisTabulation<fsi::common::P2Triangle> tab(
          fsi::common::simplex_quadrature(2, 4));
      weights = tab.weights;
      values = tab.values;
      gradients = tab.gradients;
    }
  }
};

template <int Dim>
const FacetTable<Dim>& facet_table() {
  static const FacetTable<Dim> table;
  return table;
}

template <int Dim>
using FacetCoordinates = Eigen::Matrix<double, Dim, FacetTable<Dim>::num_nodes>;

template <int Dim>
FacetCoordinates<Dim> gather_facet(const fsi::common::Mesh& mesh, const OrientedFacets& facets,
                                   std::int32_t f, std::span<const double> d) {
  FacetCoordinates<Dim> x;
  const std::int32_t* cell = mesh.cell(facets.cell[f]);
  for (int a = 0; a < facets.nodes_per_facet; ++a) {
    const std::int32_t node = cell[facets.local_index[f * facets.nodes_per_facet + a]];
    for (int k = 0; k < Dim; ++k) {
      x(k, a) = mesh.x[Dim * node + k] + (d.empty() ? 0.0 : d[Dim * node + k]);
    }
  }
  return x;
}

/// Outward normal scaled by the area element, n da / d(xi), from the tangent vectors.
template <int Dim>
Eigen::Matrix<double, Dim, 1> scaled_normal(const Eigen::Matrix<double, Dim, Dim - 1>& t) {
  Eigen::Matrix<double, Dim, 1> n;
  if constexpr (Dim == 2) {
    n << t(1, 0), -t(0, 0);  // the cell is on the left of the facet's direction
  } else {
    n = t.col(0).cross(t.col(1));
  }
  return n;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0;
  return s;
}

template <int Dim>
double reference_area_impl(const fsi::common::Mesh& mesh, const OrientedFacets& facets) {
  const auto& table = facet_table<Dim>();
  double area = 0.0;
  for (std::int32_t f = 0; f < facets.size(); ++f) {
    const FacetCoordinates<Dim> X = gather_facet<Dim>(mesh, facets, f, {});
    for (std::size_t q = 0; q < table.weights.size(); ++q) {
      const Eigen::Matrix<double, Dim, Dim - 1> t = X * table.gradients[q];
      area += table.weights[q] * scaled_normal<Dim>(t).norm();
    }
  }
  return area;
}

template <int Dim>
void dead_traction_impl(const fsi::common::Mesh& mesh, const OrientedFacets& facets,
                        const std::array<double, 3>& traction, std::span<double> f) {
  const auto& table = facet_table<Dim>();
  for (std::int32_t e = 0; e < facets.size(); ++e) {
    const FacetCoordinates<Dim> X = gather_facet<Dim>(mesh, facets, e, {});
    const std::int32_t* cell = mesh.cell(facets.cell[e]);
    for (std::size_t q = 0; q < table.weights.size(); ++q) {
      const Eigen::Matrix<double, Dim, Dim - 1> t = X * table.gradients[q];
      const double w = table.weights[q] * scaled_normal<Dim>(t).norm();
      for (int a = 0; a < facets.nodes_per_facet; ++a) {
        const std::int32_t node = cell[facets.local_index[e * facets.nodes_per_facet + a]];
        for (int k = 0; k < Dim; ++k) {
          f[Dim * node + k] += w * table.values[q][a] * traction[k];
        }
      }
    }
  }
}

template <int Dim>
void follower_pressure_impl(const fsi::common::Mesh& mesh, const NodeBlockPattern& pattern,
                            const PressureSurface& surface, double factor,
                            std::span<const double> d, const std::vector<char>& prescribed,
                            std::span<double> f, SparseMatrix* K) {
  constexpr int nf = FacetTable<Dim>::num_nodes;
  const auto& table = facet_table<Dim>();
  const OrientedFacets& facets = surface.facets;
  const double p = factor * surface.pressure;
  double* values = K ? K->valuePtr() : nullptr;
  for (std::int32_t e = 0; e < facets.size(); ++e) {
    const FacetCoordinates<Dim> x = gather_facet<Dim>(mesh, facets, e, d);
    const std::int32_t c = facets.cell[e];
    const std::int32_t* cell = mesh.cell(c);
    const std::int8_t* local = &facets.local_index[e * nf];
    for (std::size_t q = 0; q < table.weights.size(); ++q) {
      const Eigen::Matrix<double, Dim, Dim - 1> t = x * table.gradients[q];
      const Eigen::Matrix<double, Dim, 1> n = scaled_normal<Dim>(t);
      const double w = table.weights[q];
      for (int a = 0; a < nf; ++a) {
        const std::int32_t node = cell[local[a]];
        for (int k = 0; k < Dim; ++k) {
          f[Dim * node + k] -= p * w * table.values[q][a] * n[k];
        }
      }
      if (values == nullptr) {
        continue;
      }
      // K_ab += p w N_a dn/dx_b: residual = f_int - f_ext and f_ext = -p int N n da.
      for (int b = 0; b < nf; ++b) {
        Eigen::Matrix<double, Dim, Dim> dn_dxb;
        if constexpr (Dim == 2) {
          dn_dxb << 0.0, table.gradients[q](b, 0), -table.gradients[q](b, 0), 0.0;
        } else {
          dn_dxb = -table.gradients[q](b, 0) * skew(t.col(1)) +
                   table.gradients[q](b, 1) * skew(t.col(0));
        }
        const std::int32_t node_b = cell[local[b]];
        for (int a = 0; a < nf; ++a) {
          const std::int32_t node_a = cell[local[a]];
          const double scale = p * w * table.values[q][a];
          for (int j = 0; j < Dim; ++j) {
            if (prescribed[Dim * node_b + j]) {
              continue;
            }
            for (int i = 0; i < Dim; ++i) {
              if (prescribed[Dim * node_a + i]) {
                continue;
              }
              values[pattern.slot(c, local[a], i, node_b, local[b], j)] += scale * dn_dxb(i, j);
            }
          }
        }
      }
    }
  }
}

}  // namespace

OrientedFacets oriented_facets(const fsi::common::Mesh& mesh, const std::string& tag,
                               const std::string& where) {
  const auto it = mesh.boundary_tags.find(tag);
  if (it == mesh.boundary_tags.end()) {
    std::ostringstream names;
    for (const auto& [name, id] : mesh.boundary_tags) {
      names << (names.tellp() > 0 ? ", " : "") << name;
    }
    FSI_FAIL(where << ": boundary tag '" << tag << "' is not in the mesh " << mesh.source
                   << " (its boundary tags: " << (names.str().empty() ? "none" : names.str())
                   << ")");
  }
  const int id = it->second;
  const fsi::common::FacetCells owners = fsi::common::facet_to_cell(mesh);
  OrientedFacets out;
  out.nodes_per_facet = fsi::common::nodes_per_facet(mesh.cell_type);
  for (std::int32_t f = 0; f < mesh.num_facets(); ++f) {
    if (mesh.facet_tag[f] != id) {
      continue;
    }
    out.cell.push_back(owners.cell[f]);
    const int* local = fsi::common::facet_local_nodes(mesh.cell_type, owners.local_facet[f]);
    for (int a = 0; a < out.nodes_per_facet; ++a) {
      out.local_index.push_back(static_cast<std::int8_t>(local[a]));
    }
  }
  FSI_CHECK(out.size() > 0, where << ": boundary tag '" << tag << "' of the mesh " << mesh.source
                                  << " has no facets");
  return out;
}

double reference_area(const fsi::common::Mesh& mesh, const OrientedFacets& facets) {
  return mesh.dim == 2 ? reference_area_impl<2>(mesh, facets)
                       : reference_area_impl<3>(mesh, facets);
}

void add_dead_traction(const fsi::common::Mesh& mesh, const OrientedFacets& facets,
                       const std::array<double, 3>& traction, std::span<double> f) {
  if (mesh.dim == 2) {
    dead_traction_impl<2>(mesh, facets, traction, f);
  } else {
    dead_traction_impl<3>(mesh, facets, traction, f);
  }
}

void add_follower_pressure(const fsi::common::Mesh& mesh, const NodeBlockPattern& pattern,
                           const PressureSurface& surface, double factor, std::span<const double> d,
                           const std::vector<char>& prescribed, std::span<double> f,
                           SparseMatrix* K) {
  if (mesh.dim == 2) {
    follower_pressure_impl<2>(mesh, pattern, surface, factor, d, prescribed, f, K);
  } else {
    follower_pressure_impl<3>(mesh, pattern, surface, factor, d, prescribed, f, K);
  }
}

}  // namespace fsi::solid::detail
