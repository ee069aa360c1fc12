#pragma once
// Choices of the weak forms of the momentum operators (Oks et al. 2022, eqs. 6, 7, 13).

namespace fsi::fluid {

/// @brief Viscous term: nu (grad u, grad v) (Oks et al. 2022, eq. 6: the natural outlet condition
/// is the DFG benchmark's do-nothing (nu grad u - p I) n = 0) or 2 nu (eps(u), eps(v)) (eqs. 1 and
/// 13: the natural condition is the traction (2 nu eps(u) - p I) n = 0). Equal in the interior for
/// divergence-free flow.
enum class ViscousForm { laplacian, symmetric };

/// @brief Convective term: EMAC (Oks et al. 2022, eq. 7), or none (Stokes flow: low Reynolds
/// numbers, and the tests that isolate the Runge–Kutta stage loop from the projection).
enum class ConvectionForm { emac, none };

}  // namespace fsi::fluid
