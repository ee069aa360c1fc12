// P1 element kernels of the fluid (Oks et al. 2022, eqs. 7, 11–16, 24), exact integration on
// straight simplices.
#include "fsi/fluid/p1_operators.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "fsi/common/error.hpp"
#include "fsi/fluid/fluid_config.hpp"

namespace fsi::fluid {
namespace {

// Dimension-templated cell loops: the compiler unrolls every inner loop over D and D + 1.
template <int D>
struct Cell {
  static constexpr int nv = D + 1;
  const std::int32_t* nodes;
  double vol;
  const double* grad;  // grad[D*a + k]
  double g(int a, int k) const { return grad[D * a + k]; }
};

template <int D, class F>
void for_each_cell(const P1Operators& ops, F&& f) {
  for (std::int32_t c = 0; c < ops.num_cells(); ++c) {
    f(Cell<D>{ops.cell(c), ops.volume(c), ops.gradients(c)});
  }
}

// G_ij = d u_i / d x_j on the cell.
template <int D>
std::array<double, D * D> velocity_gradient(const Cell<D>& e, const double* u) {
  std::array<double, D * D> G{};
  for (int b = 0; b < D + 1; ++b) {
    const double* ub = u + D * e.nodes[b];
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j < D; ++j) G[D * i + j] += ub[i] * e.g(b, j);
    }
  }
  return G;
}

template <int D, bool Convect>
void momentum_rhs(const P1Operators& ops, const double* u, double nu, bool symmetric, double* out) {
  constexpr int nv = D + 1;
  [[maybe_unused]] constexpr double w1 = 1.0 / nv;               // int N_a / |e|
  [[maybe_unused]] constexpr double w2 = 1.0 / (nv * (nv + 1));  // int N_a N_b / |e|, a != b
  for_each_cell<D>(ops, [&](const Cell<D>& e) {
    const auto G = velocity_gradient<D>(e, u);
    double div = 0;
    for (int i = 0; i < D; ++i) div += G[D * i + i];
    // EMAC (eq. 7): (2 eps(u) + (div u) I) u, linear on the cell; S is its constant matrix.
    std::array<double, D * D> S;
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j < D; ++j) S[D * i + j] = G[D * i + j] + G[D * j + i] + (i == j ? div : 0.0);
    }
    // Viscous flux matrix: nu G (laplacian form) or nu (G + G^T) (symmetric form, 2 nu eps).
    std::array<double, D * D> V;
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j < D; ++j)
        V[D * i + j] = nu * (symmetric ? G[D * i + j] + G[D * j + i] : G[D * i + j]);
    }
    std::array<double, D> usum{}, grad_k{};
    for (int b = 0; b < nv; ++b) {
      const double* ub = u + D * e.nodes[b];
      double k = 0;
      for (int i = 0; i < D; ++i) {
        usum[i] += ub[i];
        k += ub[i] * ub[i];
      }
      k *= 0.5;  // kinetic energy |u_b|^2 / 2 at node b, interpolated by P1
      for (int j = 0; j < D; ++j) grad_k[j] += k * e.g(b, j);
    }
    for (int a = 0; a < nv; ++a) {
      const double* ua = u + D * e.nodes[a];
      double* oa = out + D * e.nodes[a];
      std::array<double, D> v;  // u_a + sum_b u_b: int N_a u_h = |e| w2 (u_a + sum_b u_b)
      for (int i = 0; i < D; ++i) v[i] = ua[i] + usum[i];
      for (int i = 0; i < D; ++i) {
        double conv = 0, visc = 0;
        for (int j = 0; j < D; ++j) {
          if constexpr (Convect)
            conv += S[D * i + j] * v[j];
          visc += V[D * i + j] * e.g(a, j);
        }
        if constexpr (Convect) {
          oa[i] -= e.vol * (w2 * conv - w1 * grad_k[i] + visc);
        } else {
          oa[i] -= e.vol * visc;
        }
      }
    }
  });
}

template <int D>
void gradient(const P1Operators& ops, const double* phi, double* out) {
  for_each_cell<D>(ops, [&](const Cell<D>& e) {
    double mean = 0;
    for (int b = 0; b < D + 1; ++b) mean += phi[e.nodes[b]];
    mean *= e.vol / (D + 1);  // int_e phi_h
    for (int a = 0; a < D + 1; ++a) {
      for (int i = 0; i < D; ++i) out[D * e.nodes[a] + i] -= mean * e.g(a, i);  // eq. 15
    }
  });
}

template <int D>
void divergence(const P1Operators& ops, const double* u, double* out) {
  for_each_cell<D>(ops, [&](const Cell<D>& e) {
    double div = 0;
    for (int b = 0; b < D + 1; ++b) {
      const double* ub = u + D * e.nodes[b];
      for (int i = 0; i < D; ++i) div += ub[i] * e.g(b, i);
    }
    const double w = div * e.vol / (D + 1);  // eq. 16: (div u_h, N_a)
    for (int a = 0; a < D + 1; ++a) out[e.nodes[a]] += w;
  });
}

template <int D>
void laplacian(const P1Operators& ops, const double* phi, double* out) {
  for_each_cell<D>(ops, [&](const Cell<D>& e) {
    std::array<double, D> gp{};
    for (int b = 0; b < D + 1; ++b) {
      for (int k = 0; k < D; ++k) gp[k] += phi[e.nodes[b]] * e.g(b, k);
    }
    for (int a = 0; a < D + 1; ++a) {
      double s = 0;
      for (int k = 0; k < D; ++k) s += e.g(a, k) * gp[k];
      out[e.nodes[a]] += e.vol * s;
    }
  });
}

template <int D>
void vorticity(const P1Operators& ops, const double* u, double* out) {
  constexpr int nc = D == 2 ? 1 : 3;
  for_each_cell<D>(ops, [&](const Cell<D>& e) {
    const auto G = velocity_gradient<D>(e, u);
    std::array<double, nc> w;
    if constexpr (D == 2) {
      w[0] = G[2] - G[1];  // du_y/dx - du_x/dy
    } else {
      w[0] = G[7] - G[5];  // du_z/dy - du_y/dz
      w[1] = G[2] - G[6];  // du_x/dz - du_z/dx
      w[2] = G[3] - G[1];  // du_y/dx - du_x/dy
    }
    const double m = e.vol / (D + 1);
    for (int a = 0; a < D + 1; ++a) {
      for (int k = 0; k < nc; ++k) out[nc * e.nodes[a] + k] += m * w[k];
    }
  });
}

template <int D>
void convective_rate(const P1Operators& ops, const double* u, double* out) {
  for_each_cell<D>(ops, [&](const Cell<D>& e) {
    double umax2 = 0, gsum = 0;
    for (int b = 0; b < D + 1; ++b) {
      const double* ub = u + D * e.nodes[b];
      double u2 = 0, g2 = 0;
      for (int i = 0; i < D; ++i) {
        u2 += ub[i] * ub[i];
        g2 += e.g(b, i) * e.g(b, i);
      }
      umax2 = std::max(umax2, u2);
      gsum += std::sqrt(g2);
    }
    const double r = e.vol / (D + 1) * std::sqrt(umax2) * gsum;
    for (int a = 0; a < D + 1; ++a) out[e.nodes[a]] += r;
  });
}

template <int D>
void viscous_rate(const P1Operators& ops, double* out) {
  for_each_cell<D>(ops, [&](const Cell<D>& e) {
    for (int a = 0; a < D + 1; ++a) {
      double s = 0;
      for (int b = 0; b < D + 1; ++b) {
        double kab = 0;
        for (int k = 0; k < D; ++k) kab += e.g(a, k) * e.g(b, k);
        s += std::abs(kab);
      }
      out[e.nodes[a]] += e.vol * s;
    }
  });
}

// Volume and shape-function gradients of one straight simplex (|det J| / D!, J^{-T} e_k).
template <int D>
bool cell_geometry(const common::Mesh& mesh, const std::int32_t* nodes, double& vol, double* grad) {
  double J[D][D];
  const double* x0 = mesh.node(nodes[0]);
  for (int k = 0; k < D; ++k) {
    const double* xk = mesh.node(nodes[k + 1]);
    for (int i = 0; i < D; ++i) J[i][k] = xk[i] - x0[i];  // column k: v_{k+1} - v_0
  }
  double inv[D][D];
  double det = 0;
  if constexpr (D == 2) {
    det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    inv[0][0] = J[1][1] / det;
    inv[0][1] = -J[0][1] / det;
    inv[1][0] = -J[1][0] / det;
    inv[1][1] = J[0][0] / det;
  } else {
    det = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
          J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
          J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
    inv[0][0] = (J[1][1] * J[2][2] - J[1][2] * J[2][1]) / det;
    inv[0][1] = (J[0][2] * J[2][1] - J[0][1] * J[2][2]) / det;
    inv[0][2] = (J[0][1] * J[1][2] - J[0][2] * J[1][1]) / det;
    inv[1][0] = (J[1][2] * J[2][0] - J[1][0] * J[2][2]) / det;
    inv[1][1] = (J[0][0] * J[2][2] - J[0][2] * J[2][0]) / det;
    inv[1][2] = (J[0][2] * J[1][0] - J[0][0] * J[1][2]) / det;
    inv[2][0] = (J[1][0] * J[2][1] - J[1][1] * J[2][0]) / det;
    inv[2][1] = (J[0][1] * J[2][0] - J[0][0] * J[2][1]) / det;
    inv[2][2] = (J[0][0] * J[1][1] - J[0][1] * J[1][0]) / det;
  }
  // A degenerate cell: |det J| below 1e-12 of h^D (h the longest edge from v0), as a relative test.
  double h2 = 0;
  for (int k = 0; k < D; ++k) {
    double l2 = 0;
    for (int i = 0; i < D; ++i) l2 += J[i][k] * J[i][k];
    h2 = std::max(h2, l2);
  }
  if (!(std::abs(det) > 1e-12 * std::pow(h2, 0.5 * D)))
    return false;
  vol = std::abs(det) / (D == 2 ? 2.0 : 6.0);
  // grad N_{k+1} = row k of J^{-1}; grad N_0 = -sum of the others.
  for (int i = 0; i < D; ++i) grad[i] = 0;
  for (int k = 0; k < D; ++k) {
    for (int i = 0; i < D; ++i) {
      grad[D * (k + 1) + i] = inv[k][i];
      grad[i] -= inv[k][i];
    }
  }
  return true;
}

}  // namespace

P1Operators::P1Operators(const common::Mesh& mesh, std::int32_t num_cells)
    : dim_(mesh.dim), nv_(mesh.dim + 1), num_cells_(num_cells), num_nodes_(mesh.num_nodes()) {
  const bool p1 =
      mesh.cell_type == common::CellType::tri3 || mesh.cell_type == common::CellType::tet4;
  FSI_CHECK(p1, mesh.source << ": the fluid needs P1 cells (tri3 or tet4), got "
                            << common::cell_type_name(mesh.cell_type)
                            << " (mesh the .geo with order 1)");
  FSI_CHECK(num_cells >= 0 && num_cells <= mesh.num_cells(), "invalid owned cell count");
  cells_.assign(mesh.cells.begin(),
                mesh.cells.begin() + static_cast<std::ptrdiff_t>(nv_) * num_cells);
  volume_.resize(static_cast<std::size_t>(num_cells));
  grad_.resize(static_cast<std::size_t>(num_cells) * nv_ * dim_);
  for (std::int32_t c = 0; c < num_cells; ++c) {
    const std::int32_t* nodes = cell(c);
    const bool ok = dim_ == 2 ? cell_geometry<2>(mesh, nodes, volume_[c], grad_.data() + 6 * c)
                              : cell_geometry<3>(mesh, nodes, volume_[c], grad_.data() + 12 * c);
    if (!ok) {
      std::ostringstream centroid;
      for (int i = 0; i < dim_; ++i) {
        double s = 0;
        for (int a = 0; a < nv_; ++a) s += mesh.node(nodes[a])[i];
        centroid << (i ? ", " : "") << s / nv_;
      }
      FSI_FAIL(mesh.source << ": cell " << c << " (local index) at (" << centroid.str()
                           << ") is degenerate (zero volume)");
    }
  }
}

void P1Operators::add_lumped_mass(std::span<double> mass) const {
  FSI_ASSERT(mass.size() == static_cast<std::size_t>(num_nodes_), "mass size");
  for (std::int32_t c = 0; c < num_cells_; ++c) {
    const double m = volume_[c] / nv_;
    for (int a = 0; a < nv_; ++a) mass[cell(c)[a]] += m;
  }
}

void P1Operators::add_momentum_rhs(std::span<const double> u, double nu, ViscousForm form,
                                   std::span<double> out, ConvectionForm convection) const {
  FSI_ASSERT(u.size() == static_cast<std::size_t>(dim_ * num_nodes_) && out.size() == u.size(),
             "momentum sizes");
  const bool symmetric = form == ViscousForm::symmetric;
  const bool emac = convection == ConvectionForm::emac;
  if (dim_ == 2) {
    emac ? momentum_rhs<2, true>(*this, u.data(), nu, symmetric, out.data())
         : momentum_rhs<2, false>(*this, u.data(), nu, symmetric, out.data());
  } else {
    emac ? momentum_rhs<3, true>(*this, u.data(), nu, symmetric, out.data())
         : momentum_rhs<3, false>(*this, u.data(), nu, symmetric, out.data());
  }
}

void P1Operators::add_gradient(std::span<const double> phi, std::span<double> out) const {
  FSI_ASSERT(phi.size() == static_cast<std::size_t>(num_nodes_) &&
                 out.size() == static_cast<std::size_t>(dim_ * num_nodes_),
             "gradient sizes");
  dim_ == 2 ? gradient<2>(*this, phi.data(), out.data())
            : gradient<3>(*this, phi.data(), out.data());
}

void P1Operators::add_divergence(std::span<const double> u, std::span<double> out) const {
  FSI_ASSERT(u.size() == static_cast<std::size_t>(dim_ * num_nodes_) &&
                 out.size() == static_cast<std::size_t>(num_nodes_),
             "divergence sizes");
  dim_ == 2 ? divergence<2>(*this, u.data(), out.data())
            : divergence<3>(*this, u.data(), out.data());
}

void P1Operators::add_laplacian(std::span<const double> phi, std::span<double> out) const {
  FSI_ASSERT(phi.size() == static_cast<std::size_t>(num_nodes_) && out.size() == phi.size(),
             "laplacian sizes");
  dim_ == 2 ? laplacian<2>(*this, phi.data(), out.data())
            : laplacian<3>(*this, phi.data(), out.data());
}

void P1Operators::add_vorticity(std::span<const double> u, std::span<double> out) const {
  const int nc = dim_ == 2 ? 1 : 3;
  FSI_ASSERT(u.size() == static_cast<std::size_t>(dim_ * num_nodes_) &&
                 out.size() == static_cast<std::size_t>(nc * num_nodes_),
             "vorticity sizes");
  dim_ == 2 ? vorticity<2>(*this, u.data(), out.data()) : vorticity<3>(*this, u.data(), out.data());
}

void P1Operators::add_convective_rate(std::span<const double> u, std::span<double> out) const {
  FSI_ASSERT(u.size() == static_cast<std::size_t>(dim_ * num_nodes_) &&
                 out.size() == static_cast<std::size_t>(num_nodes_),
             "rate sizes");
  dim_ == 2 ? convective_rate<2>(*this, u.data(), out.data())
            : convective_rate<3>(*this, u.data(), out.data());
}

void P1Operators::add_viscous_rate(std::span<double> out) const {
  FSI_ASSERT(out.size() == static_cast<std::size_t>(num_nodes_), "rate size");
  dim_ == 2 ? viscous_rate<2>(*this, out.data()) : viscous_rate<3>(*this, out.data());
}

LocalCsr P1Operators::laplacian_matrix() const {
  // Count per row (with duplicates), fill, then sort and merge each row.
  std::vector<std::int32_t> count(static_cast<std::size_t>(num_nodes_) + 1, 0);
  for (std::int32_t c = 0; c < num_cells_; ++c) {
    for (int a = 0; a < nv_; ++a) count[cell(c)[a] + 1] += nv_;
  }
  for (std::int32_t i = 0; i < num_nodes_; ++i) count[i + 1] += count[i];
  std::vector<std::pair<std::int32_t, double>> entries(static_cast<std::size_t>(count.back()));
  std::vector<std::int32_t> fill(count.begin(), count.end() - 1);
  for (std::int32_t c = 0; c < num_cells_; ++c) {
    const std::int32_t* nodes = cell(c);
    const double* g = gradients(c);
    for (int a = 0; a < nv_; ++a) {
      for (int b = 0; b < nv_; ++b) {
        double kab = 0;
        for (int k = 0; k < dim_; ++k) kab += g[dim_ * a + k] * g[dim_ * b + k];
        entries[static_cast<std::size_t>(fill[nodes[a]]++)] = {nodes[b], volume_[c] * kab};
      }
    }
  }
  LocalCsr csr;
  csr.offsets.assign(static_cast<std::size_t>(num_nodes_) + 1, 0);
  for (std::int32_t i = 0; i < num_nodes_; ++i) {
    auto first = entries.begin() + count[i], last = entries.begin() + count[i + 1];
    std::sort(first, last, [](const auto& x, const auto& y) { return x.first < y.first; });
    for (auto it = first; it != last; ++it) {
      if (csr.columns.size() > static_cast<std::size_t>(csr.offsets[i]) &&
          csr.columns.back() == it->first) {
        csr.values.back() += it->second;
      } else {
        csr.columns.push_back(it->first);
        csr.values.push_back(it->second);
      }
    }
    csr.offsets[i + 1] = static_cast<std::int32_t>(csr.columns.size());
  }
  return csr;
}

}  // namespace fsi::fluid
