#pragma once
// Boundary conditions and loads of the solid, on named mesh tags (Gmsh physical groups).
//
//  * Dirichlet (Oks et al. 2022, eq. 28): the nodes of a boundary tag (or a named point) have
//  prescribed
//    displacement components; "fixed" is the special case value = 0 for every component.
//  * Body force b per unit mass (gravity), integrated as (N^A, rho_0 b_i) (Oks et al. 2022, eq. 40,
//  first term).
//  * Surface traction t_0 per unit *reference* area on a boundary tag: a dead load
//    (Oks et al. 2022, eq. 40, second term).
//  * Follower pressure p per unit *current* area on a boundary tag: the force -p n da acts along
//  the
//    current normal, so it depends on the displacement and contributes a (generally unsymmetric)
//    load stiffness. Positive p pushes against the outward normal (into the solid).
//
// In statics every load and every prescribed displacement is multiplied by the load factor of the
// current load step; in dynamics and in FSI mode they are applied in full from t = 0.
#include <array>
#include <string>
#include <vector>

namespace fsi::solid {

/// @brief Prescribed displacement on the nodes of a boundary tag (or a named point).
struct DirichletCondition {
  std::string tag;                                   ///< boundary tag or point name
  std::array<bool, 3> components{true, true, true};  ///< which components are prescribed
  std::array<double, 3> value{0.0, 0.0, 0.0};        ///< prescribed displacement (m)
  std::string where;                                 ///< config location, for error messages
};

/// @brief Dead surface traction t_0 (Pa, per unit reference area) on a boundary tag.
struct TractionLoad {
  std::string tag;
  std::array<double, 3> traction{0.0, 0.0, 0.0};
  std::string where;
};

/// @brief Follower pressure p (Pa, per unit current area, positive into the solid) on a tag.
struct PressureLoad {
  std::string tag;
  double pressure = 0.0;
  std::string where;
};

/// @brief Everything applied to the solid besides its inertia and internal stress.
struct BoundaryConditions {
  std::vector<DirichletCondition> dirichlet;
  std::array<double, 3> body_force{0.0, 0.0, 0.0};  ///< per unit mass (m/s^2), e.g. gravity
  std::vector<TractionLoad> tractions;
  std::vector<PressureLoad> pressures;
};

}  // namespace fsi::solid
