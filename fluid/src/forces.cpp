// Forces on named boundaries from the consistent nodal reaction (see forces.hpp).
#include "fsi/fluid/forces.hpp"

#include <cmath>

#include "fsi/common/error.hpp"
#include "fsi/common/reductions.hpp"

namespace fsi::fluid {

ReactionForces::ReactionForces(const common::DistributedMesh& mesh, const BoundaryState& bcs,
                               std::span<const ForceSettings> settings, double density)
    : mesh_(mesh), density_(density) {
  const auto n = static_cast<std::size_t>(mesh.num_local_nodes());
  mask_.assign(n, 0);
  for (const auto& s : settings) {
    Group group{s, {}};
    std::vector<char> in(n, 0);
    for (const auto& tag : s.boundaries) {
      const auto tag_mask = bcs.tag_node_mask(tag, "quantities.forces '" + s.name + "'");
      for (std::size_t a = 0; a < n; ++a) in[a] = in[a] || tag_mask[a];
    }
    bool all_dirichlet = true;
    for (std::int32_t a = 0; a < mesh.num_owned_nodes; ++a) {
      if (!in[a])
        continue;
      all_dirichlet = all_dirichlet && bcs.velocity_dirichlet()[a];
      group.nodes.push_back(a);
      mask_[a] = 1;
    }
    FSI_CHECK(common::global_min(mesh.comm, static_cast<std::int64_t>(all_dirichlet)) == 1,
              "quantities.forces '" << s.name << "': every boundary of a force needs a velocity "
                                    << "condition (no_slip or velocity): the force is the reaction "
                                    << "of the Dirichlet nodes");
    groups_.push_back(std::move(group));
  }
}

std::vector<BodyForce> ReactionForces::compute(std::span<const double> reaction) const {
  const int d = mesh_.local.dim;
  std::vector<double> sums(groups_.size() * 3, 0.0);
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    for (std::int32_t a : groups_[g].nodes) {
      for (int k = 0; k < d; ++k) sums[3 * g + k] += reaction[d * a + k];
    }
  }
  common::global_sum_in_place(mesh_.comm, sums);
  std::vector<BodyForce> out;
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const ForceSettings& s = groups_[g].settings;
    BodyForce f;
    f.name = s.name;
    for (int k = 0; k < 3; ++k) f.force[k] = density_ * sums[3 * g + k];
    for (int k = 0; k < d; ++k) {
      f.drag += f.force[k] * s.drag_direction[k];
      f.lift += f.force[k] * s.lift_direction[k];
    }
    // The reference measure: a length for a 2D force (per unit depth), an area in 3D.
    const std::optional<double> measure = s.reference_area ? s.reference_area : s.reference_length;
    if (s.reference_velocity && measure) {
      const double q = 0.5 * density_ * *s.reference_velocity * *s.reference_velocity * *measure;
      f.drag_coefficient = f.drag / q;
      f.lift_coefficient = f.lift / q;
      f.has_coefficients = true;
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace fsi::fluid
