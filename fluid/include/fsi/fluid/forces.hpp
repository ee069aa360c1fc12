#pragma once
// Forces on named boundaries in the consistent reaction form.
//
// For every node a with a velocity Dirichlet condition the discrete momentum equation is not
// solved; its residual is the nodal force the fluid exerts on the boundary. With the quantities of
// the last step (B-bar = sum_i b_i B^i of eq. 21 and G Phi^{n+1} of eq. 23):
//
//   R_a = B-bar_a - (G Phi^{n+1})_a - M_a (u_a^{n+1} - u_a^n) / dt,
//
// and the force of the fluid on the body is F = rho * sum_{a on the body} R_a. This is the force
// the discrete equations balance exactly (the discrete momentum budget closes once the reactions
// are included), and it converges faster
// than the surface integral of sigma n computed from P1 gradients (see docs/fluid.md).
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fsi/common/distributed_mesh.hpp"
#include "fsi/fluid/boundary_state.hpp"
#include "fsi/fluid/fluid_config.hpp"

namespace fsi::fluid {

struct BodyForce {
  std::string name;
  std::array<double, 3> force{0, 0, 0};  ///< N (N/m in 2D)
  double drag = 0.0;                     ///< force . drag_direction
  double lift = 0.0;                     ///< force . lift_direction
  double drag_coefficient = 0.0;  ///< 2 drag / (rho U^2 L) or (rho U^2 A), when a reference is set
  double lift_coefficient = 0.0;
  bool has_coefficients = false;
};

class ReactionForces {
 public:
  /// @brief Node sets of each force (union of its tags, owned nodes only, each counted once).
  /// Throws fsi::common::Error on every rank for an unknown tag or a tag without a velocity
  /// Dirichlet condition (the reaction form needs one). @note Collective.
  ReactionForces(const common::DistributedMesh& mesh, const BoundaryState& bcs,
                 std::span<const ForceSettings> settings, double density);

  /// @brief Forces from the nodal reaction R (dim per local node, valid at owned nodes).
  /// @note Collective.
  std::vector<BodyForce> compute(std::span<const double> reaction) const;

  bool empty() const { return groups_.empty(); }
  /// 1 for owned nodes that belong to some force (the solver computes R there only).
  const std::vector<char>& mask() const { return mask_; }

 private:
  struct Group {
    ForceSettings settings;
    std::vector<std::int32_t> nodes;
  };
  const common::DistributedMesh& mesh_;
  double density_ = 1.0;
  std::vector<Group> groups_;
  std::vector<char> mask_;
};

}  // namespace fsi::fluid
