#include "fsi/solid/material.hpp"

#include <Eigen/LU>
#include <cmath>

#include "fsi/common/error.hpp"

namespace fsi::solid {
namespace {

// Voigt index -> tensor indices (see the header for the order).
template <int Dim>
constexpr int voigt_i(int a);
template <int Dim>
constexpr int voigt_j(int a);
template <>
constexpr int voigt_i<2>(int a) {
  constexpr int i[3] = {0, 1, 0};
  return i[a];
}
template <>
constexpr int voigt_j<2>(int a) {
  constexpr int j[3] = {0, 1, 1};
  return j[a];
}
template <>
constexpr int voigt_i<3>(int a) {
  constexpr int i[6] = {0, 1, 2, 1, 0, 0};
  return i[a];
}
template <>
constexpr int voigt_j<3>(int a) {
  constexpr int j[6] = {0, 1, 2, 2, 2, 1};
  return j[a];
}

void check_stable(const LameParameters& p, const std::string& where) {
  FSI_CHECK(std::isfinite(p.mu) && std::isfinite(p.lambda),
            where << ": material parameters must be finite (got mu = " << p.mu
                  << ", lambda = " << p.lambda << ")");
  FSI_CHECK(p.mu > 0.0, where << ": the shear modulus must be > 0 (got mu = " << p.mu << " Pa)");
  FSI_CHECK(p.bulk() > 0.0, where << ": the bulk modulus lambda + 2 mu / 3 must be > 0 (got "
                                  << p.bulk() << " Pa from mu = " << p.mu
                                  << ", lambda = " << p.lambda << ")");
}

template <int Dim>
void st_venant_kirchhoff(const LameParameters& p, const Eigen::Matrix<double, Dim, Dim>& F,
                         bool with_tangent, MaterialResponse<Dim>& out) {
  using Tensor = Eigen::Matrix<double, Dim, Dim>;
  const Tensor E = 0.5 * (F.transpose() * F - Tensor::Identity());
  const double trE = E.trace();
  out.S = p.lambda * trE * Tensor::Identity() + 2.0 * p.mu * E;
  out.psi = 0.5 * p.lambda * trE * trE + p.mu * E.squaredNorm();
  out.S_out_of_plane = Dim == 2 ? p.lambda * trE : 0.0;  // E_33 = 0 in plane strain
  if (with_tangent) {
    out.D.setZero();
    for (int a = 0; a < Dim; ++a) {
      for (int b = 0; b < Dim; ++b) {
        out.D(a, b) = p.lambda;
      }
      out.D(a, a) += 2.0 * p.mu;
    }
    for (int a = Dim; a < voigt_size<Dim>; ++a) {
      out.D(a, a) = p.mu;
    }
  }
}

template <int Dim>
void neo_hookean(const LameParameters& p, const Eigen::Matrix<double, Dim, Dim>& F,
                 bool with_tangent, MaterialResponse<Dim>& out) {
  using Tensor = Eigen::Matrix<double, Dim, Dim>;
  const Tensor C = F.transpose() * F;
  const Tensor Ci = C.inverse();
  const double J = F.determinant();
  const double lnJ = std::log(J);
  // Plane strain: C_33 = 1 adds 1 to tr C, so tr C - 3 = tr C_2x2 - 2.
  const double trC_minus_3 = C.trace() - static_cast<double>(Dim);
  out.S = p.lambda * lnJ * Ci + p.mu * (Tensor::Identity() - Ci);                // eq. 35
  out.psi = 0.5 * p.lambda * lnJ * lnJ - p.mu * lnJ + 0.5 * p.mu * trC_minus_3;  // eq. 34
  out.S_out_of_plane = Dim == 2 ? p.lambda * lnJ : 0.0;  // C^-1_33 = 1: S_33 = lambda ln J
  if (with_tangent) {
    const double shear_term = p.mu - p.lambda * lnJ;
    for (int a = 0; a < voigt_size<Dim>; ++a) {
      const int I = voigt_i<Dim>(a);
      const int J1 = voigt_j<Dim>(a);
      for (int b = a; b < voigt_size<Dim>; ++b) {
        const int K = voigt_i<Dim>(b);
        const int L = voigt_j<Dim>(b);
        const double d = p.lambda * Ci(I, J1) * Ci(K, L) +
                         shear_term * (Ci(I, K) * Ci(J1, L) + Ci(I, L) * Ci(J1, K));
        out.D(a, b) = d;
        out.D(b, a) = d;
      }
    }
  }
}

}  // namespace

const char* material_law_name(MaterialLaw law) {
  switch (law) {
    case MaterialLaw::st_venant_kirchhoff: return "st_venant_kirchhoff";
    case MaterialLaw::neo_hookean: return "neo_hookean";
  }
  return "?";
}

LameParameters LameParameters::from_young_poisson(double young, double poisson,
                                                  const std::string& where) {
  FSI_CHECK(std::isfinite(young) && young > 0.0,
            where << ": Young's modulus E must be > 0 (got " << young << " Pa)");
  FSI_CHECK(std::isfinite(poisson) && poisson > -1.0 && poisson < 0.5,
            where << ": Poisson's ratio nu must satisfy -1 < nu < 0.5 (got " << poisson
                  << "); nu = 0.5 is the incompressible limit, which this displacement-only "
                     "formulation cannot represent (see docs/solid.md, locking)");
  LameParameters p;
  p.mu = young / (2.0 * (1.0 + poisson));
  p.lambda = young * poisson / ((1.0 + poisson) * (1.0 - 2.0 * poisson));
  check_stable(p, where);
  return p;
}

LameParameters LameParameters::from_lame(double mu, double lambda, const std::string& where) {
  LameParameters p{mu, lambda};
  check_stable(p, where);
  return p;
}

LameParameters LameParameters::from_shear_bulk(double shear, double bulk,
                                               const std::string& where) {
  FSI_CHECK(std::isfinite(shear) && shear > 0.0,
            where << ": the shear modulus G must be > 0 (got " << shear << " Pa)");
  FSI_CHECK(std::isfinite(bulk) && bulk > 0.0,
            where << ": the bulk modulus K must be > 0 (got " << bulk << " Pa)");
  LameParameters p{shear, bulk - 2.0 * shear / 3.0};
  check_stable(p, where);
  return p;
}

template <int Dim>
void Material::evaluate(const Eigen::Matrix<double, Dim, Dim>& F, bool with_tangent,
                        MaterialResponse<Dim>& out) const {
  switch (law_) {
    case MaterialLaw::st_venant_kirchhoff:
      st_venant_kirchhoff<Dim>(lame_, F, with_tangent, out);
      break;
    case MaterialLaw::neo_hookean: neo_hookean<Dim>(lame_, F, with_tangent, out); break;
  }
}

template <int Dim>
Eigen::Matrix3d cauchy_stress(const Eigen::Matrix<double, Dim, Dim>& F,
                              const MaterialResponse<Dim>& response) {
  const double J = F.determinant();
  const Eigen::Matrix<double, Dim, Dim> sigma = F * response.S * F.transpose() / J;
  Eigen::Matrix3d full = Eigen::Matrix3d::Zero();
  full.template topLeftCorner<Dim, Dim>() = sigma;
  if constexpr (Dim == 2) {
    full(2, 2) = response.S_out_of_plane / J;  // F_33 = 1
  }
  return full;
}

double von_mises(const Eigen::Matrix3d& sigma) {
  const Eigen::Matrix3d s = sigma - sigma.trace() / 3.0 * Eigen::Matrix3d::Identity();
  return std::sqrt(1.5 * s.squaredNorm());  // eq. 56
}

template void Material::evaluate<2>(const Eigen::Matrix2d&, bool, MaterialResponse<2>&) const;
template void Material::evaluate<3>(const Eigen::Matrix3d&, bool, MaterialResponse<3>&) const;
template Eigen::Matrix3d cauchy_stress<2>(const Eigen::Matrix2d&, const MaterialResponse<2>&);
template Eigen::Matrix3d cauchy_stress<3>(const Eigen::Matrix3d&, const MaterialResponse<3>&);

}  // namespace fsi::solid
