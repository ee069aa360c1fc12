#pragma once
// Hyperelastic materials of the solid (Oks et al. 2022, §2.2.1, eqs. 32-35), written in the
// reference configuration: given the deformation gradient F they return the second Piola-Kirchhoff
// stress S (eq. 32), the material tangent D = dS/dE (E = (C - I)/2) and the strain-energy density
// psi.
//
// Two laws:
//  * St Venant-Kirchhoff (the Turek-Hron solid):  psi = lambda/2 (tr E)^2 + mu E:E,
//    S = lambda tr(E) I + 2 mu E,  D = lambda I(x)I + 2 mu II (constant).
//  * compressible Neo-Hookean (Oks et al. 2022, eq. 34):  psi = lambda/2 (ln J)^2 - mu ln J + mu/2
//  (tr C - 3),
//    S = lambda ln J C^-1 + mu (I - C^-1)  (Oks et al. 2022, eq. 35),
//    D_IJKL = lambda C^-1_IJ C^-1_KL + (mu - lambda ln J)(C^-1_IK C^-1_JL + C^-1_IL C^-1_JK).
//
// 2D is plane strain: F = diag(F_2x2, 1), so C_33 = 1, E_33 = 0 and every in-plane formula above is
// the 3D one restricted to the plane; the out-of-plane stress S_33 (needed by von Mises, Oks et al.
// 2022, eq. 56) is returned separately.
//
// Voigt order (engineering shear strains, tensor shear stresses):
//   2D: (11, 22, 12)            3D: (11, 22, 33, 23, 13, 12)
#include <Eigen/Core>
#include <string>

namespace fsi::solid {

enum class MaterialLaw { st_venant_kirchhoff, neo_hookean };

/// "st_venant_kirchhoff" / "neo_hookean".
const char* material_law_name(MaterialLaw law);

/// @brief Lame parameters (mu = shear modulus, lambda) of an isotropic material, in Pa.
///
/// Built once from whichever pair the user gave; every constructor checks the pair describes a
/// stable compressible solid (mu > 0, bulk modulus K = lambda + 2 mu / 3 > 0, Poisson ratio < 1/2)
/// and throws fsi::common::Error naming `where` (e.g. "solid.yaml: material") otherwise.
struct LameParameters {
  double mu = 0.0;
  double lambda = 0.0;

  /// From Young's modulus E > 0 and Poisson ratio -1 < nu < 1/2.
  static LameParameters from_young_poisson(double young, double poisson, const std::string& where);
  /// From the Lame pair itself (checked).
  static LameParameters from_lame(double mu, double lambda, const std::string& where);
  /// From shear modulus G > 0 and (3D) bulk modulus K > 0: lambda = K - 2G/3.
  static LameParameters from_shear_bulk(double shear, double bulk, const std::string& where);

  double young() const { return mu * (3.0 * lambda + 2.0 * mu) / (lambda + mu); }
  double poisson() const { return lambda / (2.0 * (lambda + mu)); }
  double bulk() const { return lambda + 2.0 * mu / 3.0; }
};

/// Number of Voigt components of a symmetric Dim x Dim tensor: 3 in 2D, 6 in 3D.
template <int Dim>
inline constexpr int voigt_size = Dim == 2 ? 3 : 6;

/// @brief What a material returns at one point.
template <int Dim>
struct MaterialResponse {
  using Tensor = Eigen::Matrix<double, Dim, Dim>;
  using Tangent = Eigen::Matrix<double, voigt_size<Dim>, voigt_size<Dim>>;
  Tensor S;                     ///< second Piola-Kirchhoff stress (eq. 32 / 35)
  Tangent D;                    ///< dS/dE in Voigt form (filled only when asked for)
  double psi = 0.0;             ///< strain-energy density per unit reference volume (eq. 34)
  double S_out_of_plane = 0.0;  ///< S_33 in plane strain (2D); 0 in 3D
};

/// @brief An isotropic hyperelastic law with its parameters.
class Material {
 public:
  Material(MaterialLaw law, LameParameters lame) : law_(law), lame_(lame) {}

  MaterialLaw law() const { return law_; }
  const LameParameters& lame() const { return lame_; }

  /// @brief Stress, (optionally) tangent and energy density for the deformation gradient F.
  /// @pre det F > 0 (the element kernel checks it and names the element otherwise).
  template <int Dim>
  void evaluate(const Eigen::Matrix<double, Dim, Dim>& F, bool with_tangent,
                MaterialResponse<Dim>& out) const;

 private:
  MaterialLaw law_;
  LameParameters lame_;
};

/// @brief Cauchy stress sigma = J^-1 F S F^T as a full 3x3 tensor (plane strain adds sigma_33).
template <int Dim>
Eigen::Matrix3d cauchy_stress(const Eigen::Matrix<double, Dim, Dim>& F,
                              const MaterialResponse<Dim>& response);

/// @brief von Mises stress sqrt(3/2 s:s) of a Cauchy stress, s its deviator (Oks et al. 2022, eq.
/// 56).
double von_mises(const Eigen::Matrix3d& sigma);

}  // namespace fsi::solid
