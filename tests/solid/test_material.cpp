// Materials (Oks et al. 2022, eqs. 32-35): parameter conversions and their refusals, S = dpsi/dE
// and D = dS/dE against central differences, rigid rotations stress-free, von Mises (eq. 56).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "fsi/common/error.hpp"
#include "fsi/solid/material.hpp"

namespace fsi::solid {
namespace {

using fsi::common::Error;

template <int Dim>
Eigen::Matrix<double, Dim, Dim> sample_deformation() {
  Eigen::Matrix<double, Dim, Dim> F = Eigen::Matrix<double, Dim, Dim>::Identity();
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      F(i, j) += 0.13 * std::sin(1.0 + 3 * i + 7 * j);  // a finite, unsymmetric deformation
    }
  }
  return F;
}

// Voigt pair (I, J) and the engineering factor of each entry, as in material.hpp.
template <int Dim>
std::pair<int, int> voigt_pair(int a) {
  if constexpr (Dim == 2) {
    constexpr int I[3] = {0, 1, 0}, J[3] = {0, 1, 1};
    return {I[a], J[a]};
  } else {
    constexpr int I[6] = {0, 1, 2, 1, 0, 0}, J[6] = {0, 1, 2, 2, 2, 1};
    return {I[a], J[a]};
  }
}

// F with right Cauchy-Green C = F^T F: F = sqrt(C) (the symmetric square root).
template <int Dim>
Eigen::Matrix<double, Dim, Dim> stretch_for(const Eigen::Matrix<double, Dim, Dim>& C) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, Dim, Dim>> eig(C);
  return eig.eigenvectors() * eig.eigenvalues().cwiseSqrt().asDiagonal() *
         eig.eigenvectors().transpose();
}

template <int Dim>
void check_derivatives(MaterialLaw law) {
  const Material material(law, LameParameters::from_young_poisson(1.4e6, 0.4, "test"));
  const Eigen::Matrix<double, Dim, Dim> F = sample_deformation<Dim>();
  const Eigen::Matrix<double, Dim, Dim> C = F.transpose() * F;
  MaterialResponse<Dim> r;
  material.evaluate<Dim>(F, true, r);
  // psi and S depend on F only through C: perturb E_IJ symmetrically, use F = sqrt(C + 2 dE).
  const double h = 1e-6;  // central differences: error ~ h^2 |psi'''| ~ 1e-12 relative
  double scale_S = r.S.norm(), scale_D = r.D.norm();
  for (int a = 0; a < voigt_size<Dim>; ++a) {
    const auto [I, J] = voigt_pair<Dim>(a);
    Eigen::Matrix<double, Dim, Dim> dE = Eigen::Matrix<double, Dim, Dim>::Zero();
    dE(I, J) += 0.5 * h;  // engineering shear: dE_IJ = dE_JI = h/2 for a shear entry
    dE(J, I) += 0.5 * h;
    if (I == J) {
      dE(I, I) = h;
    }
    MaterialResponse<Dim> plus, minus;
    material.evaluate<Dim>(stretch_for<Dim>(C + 2.0 * dE), false, plus);
    material.evaluate<Dim>(stretch_for<Dim>(C - 2.0 * dE), false, minus);
    // S_IJ = dpsi/dE_IJ (the derivative along the Voigt direction gives S_IJ for shear too,
    // since the direction's engineering strain is h: dpsi = S : dE = S_IJ h).
    const double dpsi = (plus.psi - minus.psi) / (2 * h);
    EXPECT_NEAR(dpsi, r.S(I, J), 1e-7 * scale_S) << "S(" << I << "," << J << ")";
    for (int b = 0; b < voigt_size<Dim>; ++b) {
      const auto [K, L] = voigt_pair<Dim>(b);
      const double dS = (plus.S(K, L) - minus.S(K, L)) / (2 * h);
      EXPECT_NEAR(dS, r.D(b, a), 1e-7 * scale_D) << "D(" << b << "," << a << ")";
    }
  }
}

TEST(SolidMaterial, StressAndTangentAreDerivativesStVK2D) {
  check_derivatives<2>(MaterialLaw::st_venant_kirchhoff);
}
TEST(SolidMaterial, StressAndTangentAreDerivativesStVK3D) {
  check_derivatives<3>(MaterialLaw::st_venant_kirchhoff);
}
TEST(SolidMaterial, StressAndTangentAreDerivativesNeoHookean2D) {
  check_derivatives<2>(MaterialLaw::neo_hookean);
}
TEST(SolidMaterial, StressAndTangentAreDerivativesNeoHookean3D) {
  check_derivatives<3>(MaterialLaw::neo_hookean);
}

template <int Dim>
void check_rigid_rotation(MaterialLaw law) {
  const Material material(law, LameParameters::from_young_poisson(5.6e6, 0.4, "test"));
  Eigen::Matrix<double, Dim, Dim> R;
  if constexpr (Dim == 2) {
    R = Eigen::Rotation2Dd(2.0).toRotationMatrix();
  } else {
    R = Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  }
  MaterialResponse<Dim> r;
  material.evaluate<Dim>(R, false, r);
  // Exact zero in exact arithmetic; R^T R = I to ~1e-16, times the modulus.
  const double tol = 50 * 1e-16 * material.lame().lambda;
  EXPECT_LT(r.S.norm(), tol);
  EXPECT_LT(std::abs(r.psi), tol);
  EXPECT_LT(von_mises(cauchy_stress<Dim>(R, r)), tol);
}

TEST(SolidMaterial, RigidRotationIsStressFree) {
  check_rigid_rotation<2>(MaterialLaw::st_venant_kirchhoff);
  check_rigid_rotation<3>(MaterialLaw::st_venant_kirchhoff);
  check_rigid_rotation<2>(MaterialLaw::neo_hookean);
  check_rigid_rotation<3>(MaterialLaw::neo_hookean);
}

TEST(SolidMaterial, SmallStrainLimitIsHooke) {
  // Both laws reduce to linear elasticity: D(F = I) = lambda I(x)I + 2 mu II.
  const LameParameters p = LameParameters::from_young_poisson(1.4e6, 0.4, "test");
  for (const MaterialLaw law : {MaterialLaw::st_venant_kirchhoff, MaterialLaw::neo_hookean}) {
    MaterialResponse<3> r;
    Material(law, p).evaluate<3>(Eigen::Matrix3d::Identity(), true, r);
    EXPECT_NEAR(r.D(0, 0), p.lambda + 2 * p.mu, 1e-9 * p.mu);
    EXPECT_NEAR(r.D(0, 1), p.lambda, 1e-9 * p.mu);
    EXPECT_NEAR(r.D(3, 3), p.mu, 1e-9 * p.mu);
    EXPECT_NEAR(r.S.norm(), 0.0, 1e-9 * p.mu);
  }
}

TEST(SolidMaterial, ParameterConversionsAgree) {
  // Turek-Hron CSM1: mu = 0.5 MPa, nu = 0.4, E = 1.4 MPa.
  const LameParameters a = LameParameters::from_young_poisson(1.4e6, 0.4, "test");
  EXPECT_NEAR(a.mu, 0.5e6, 1e-9);
  EXPECT_NEAR(a.lambda, 2.0e6, 1e-8);
  EXPECT_NEAR(a.young(), 1.4e6, 1e-8);
  EXPECT_NEAR(a.poisson(), 0.4, 1e-15);
  const LameParameters b = LameParameters::from_shear_bulk(a.mu, a.bulk(), "test");
  EXPECT_NEAR(b.lambda, a.lambda, 1e-8);
  const LameParameters c = LameParameters::from_lame(a.mu, a.lambda, "test");
  EXPECT_EQ(c.mu, a.mu);
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SolidMaterial, RefusesUnphysicalParameters) {
  EXPECT_NE(error_of([] {
              LameParameters::from_young_poisson(1e6, 0.5, "solid.yaml:7:3");
            }).find("solid.yaml:7:3: Poisson's ratio nu must satisfy -1 < nu < 0.5 (got 0.5)"),
            std::string::npos);
  EXPECT_NE(error_of([] { LameParameters::from_young_poisson(1e6, 0.7, "m"); }).find("got 0.7"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              LameParameters::from_young_poisson(0.0, 0.3, "m");
            }).find("Young's modulus E must be > 0 (got 0 Pa)"),
            std::string::npos);
  EXPECT_NE(error_of([] { LameParameters::from_young_poisson(-5.0, 0.3, "m"); }).find("got -5"),
            std::string::npos);
  EXPECT_NE(
      error_of([] { LameParameters::from_lame(-1.0, 1.0, "m"); }).find("shear modulus must be > 0"),
      std::string::npos);
  EXPECT_NE(error_of([] { LameParameters::from_lame(1.0, -1.0, "m"); }).find("bulk modulus"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              LameParameters::from_shear_bulk(1.0, 0.0, "m");
            }).find("bulk modulus K must be > 0"),
            std::string::npos);
}

TEST(SolidMaterial, VonMisesOfUniaxialAndShearStress) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  s(0, 0) = 3.0;
  EXPECT_NEAR(von_mises(s), 3.0, 1e-15);  // uniaxial: sigma_vm = |sigma|
  s.setZero();
  s(0, 1) = s(1, 0) = 2.0;
  EXPECT_NEAR(von_mises(s), 2.0 * std::sqrt(3.0), 1e-14);                 // pure shear: sqrt(3) tau
  EXPECT_NEAR(von_mises(7.0 * Eigen::Matrix3d::Identity()), 0.0, 1e-14);  // hydrostatic
}

}  // namespace
}  // namespace fsi::solid
