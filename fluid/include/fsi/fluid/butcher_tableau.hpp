#pragma once
// Explicit Runge–Kutta schemes as Butcher tableaux (Oks et al. 2022, §2.1.3, eqs. 18–23).
//
// The fluid advances M du/dt = B(u) - G p with s explicit stages; each stage is projected onto the
// (approximately) divergence-free space (eqs. 19–20), and so is the final combination (eqs. 21–23).
// Oks et al. 2022 (eq. 18) define c_i = sum_j a_ij; a tableau whose c disagrees is refused, because
// the stage projection divides by c_i and the Dirichlet data of stage i are evaluated at t_n + c_i
// dt.
#include <string>
#include <string_view>
#include <vector>

namespace fsi::fluid {

/// @brief An explicit Butcher tableau: a strictly lower-triangular s x s matrix a, weights b, nodes
/// c.
struct ButcherTableau {
  std::string name;  ///< "forward_euler", "heun", "ssp_rk3", "kutta3", "rk4" or "custom"
  int order = 0;     ///< classical order of accuracy (1..4) as declared; used by tests and docs
  int stages = 0;    ///< s
  std::vector<double> a;  ///< s*s, row-major, a[i*s + j] = a_ij, zero on and above the diagonal
  std::vector<double> b;  ///< s weights, sum 1
  std::vector<double> c;  ///< s nodes, c_i = sum_j a_ij, c_1 = 0

  double a_ij(int i, int j) const { return a[static_cast<std::size_t>(i * stages + j)]; }
};

/// @brief The built-in tableaux: forward_euler (1), heun (2), ssp_rk3 (3, Shu–Osher), kutta3 (3,
/// Kutta's third-order) and rk4 (4, classical). Throws fsi::common::Error listing the names for an
/// unknown name.
ButcherTableau named_tableau(std::string_view name);

/// @brief Names accepted by named_tableau, in increasing order of stages.
std::vector<std::string> tableau_names();

/// @brief Build a tableau from user data (a row-major s x s, b, c); `where` ("file:line:col: time.
/// tableau") prefixes the error. Checks: square a of size s = |b| = |c| >= 1, strictly lower
/// triangular (explicit), c_1 = 0, c_i = sum_j a_ij, sum b = 1 (all to 1e-12), finite entries.
ButcherTableau make_tableau(std::string name, int order, std::vector<double> a,
                            std::vector<double> b, std::vector<double> c, const std::string& where);

/// @brief Stability function R(z) = 1 + z b^T (I - z A)^{-1} 1 of the tableau (a polynomial of
/// degree s for an explicit tableau), evaluated at complex z = (re, im); returns |R(z)|.
double stability_modulus(const ButcherTableau& tableau, double re, double im);

/// @brief Largest r such that |R(r e^{i theta})| <= 1 for all radii in (0, r], for a ray in the
/// left half plane at angle theta from the negative real axis (theta = 0: pure diffusion, theta =
/// pi/2: pure central convection). Zero when the ray leaves the stability region at once (forward
/// Euler and Heun on the imaginary axis).
double stability_radius(const ButcherTableau& tableau, double theta);

}  // namespace fsi::fluid
