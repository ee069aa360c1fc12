#pragma once
// Boundary conditions bound to a distributed mesh: which local nodes carry which condition, with
// the geometric data they need (parabola extents, flux normalisation, slip normals, outlet
// tractions). See boundary_conditions.hpp for the conditions and the precedence rule at shared
// nodes.
#include <cstdint>
#include <span>
#include <vector>

#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/halo_exchange.hpp"
#include "fsi/fluid/boundary_conditions.hpp"

namespace fsi::fluid {

class BoundaryState {
 public:
  /// @brief Bind the conditions to the mesh. Throws fsi::common::Error on every rank, before any
  /// step, when a tag is not in the mesh (naming the config location, the tag and the mesh's tags),
  /// when a tag has no facets, when a direction has the wrong size, or when a flow-rate tag has
  /// zero flux area. @note Collective over mesh.comm.
  BoundaryState(const common::DistributedMesh& mesh, std::span<const BoundaryConditionSpec> specs,
                common::HaloExchange& halo);

  /// @brief Set u (dim per local node, owned and ghost) to the Dirichlet data at time t (eq. 3).
  void apply_velocity(double t, std::span<double> u) const;
  /// @brief Remove the normal component at slip nodes (not at velocity-Dirichlet nodes).
  void apply_slip(std::span<double> u) const;
  /// @brief b += outlet traction term, -(p_out(t)/rho) int_Gamma N_a n (for pressure outlets with
  /// p_out != 0; traction-free outlets add nothing). rho: the fluid density.
  void add_outlet_traction(double t, double density, std::span<double> b) const;
  /// @brief Phi_D = p_out(t)/rho at the outlet nodes of `phi` (local nodes).
  void apply_pressure(double t, double density, std::span<double> phi) const;

  /// 1 for local nodes with a velocity Dirichlet condition, else 0.
  const std::vector<char>& velocity_dirichlet() const { return velocity_dirichlet_; }
  /// 1 for local nodes with a pressure (outlet) Dirichlet condition, else 0.
  const std::vector<char>& pressure_dirichlet() const { return pressure_dirichlet_; }
  bool has_pressure_outlet() const { return has_outlet_; }
  bool has_slip() const { return !slip_nodes_.empty(); }
  /// @brief Largest |u| the Dirichlet data can reach over the run (time-function bounds).
  double max_boundary_speed() const { return max_boundary_speed_; }
  /// @brief 1 for every local node (owned and ghost) on a facet of `tag` anywhere in the mesh: a
  /// ghost whose tagged facet bounds another rank's cell is found through the halo. Throws
  /// fsi::common::Error (prefixed with `where`) for an unknown tag. @note Collective.
  std::vector<char> tag_node_mask(const std::string& tag, const std::string& where) const;

 private:
  struct VelocityGroup {  ///< nodes that take the data of one velocity condition
    std::vector<std::int32_t> nodes;
    std::vector<double> shape;  ///< dim per node: shape(x) * direction * flux scaling; empty: u = 0
    TimeFunction amplitude = TimeFunction::constant(0.0);
    VelocityFunction function;  ///< when set: u = function(t, x) instead of amplitude * shape
  };
  struct TagGeometry {                 ///< reduced over ranks
    std::vector<double> lower, upper;  ///< bounding box of the tag's nodes
    std::vector<double> area_normal;   ///< sum of outward area-normals of its facets
    std::int64_t facets = 0;
  };
  TagGeometry tag_geometry(int tag) const;
  std::vector<double> facet_normal(std::int32_t f) const;  ///< outward, |n| = facet measure
  struct OutletGroup {
    std::vector<std::int32_t> nodes;
    TimeFunction pressure;  ///< Pa
    std::vector<std::int32_t> traction_nodes;
    std::vector<double> traction_weight;  ///< dim per traction node: int_Gamma N_a n
  };
  // The constructor's steps, in order (each collective over mesh.comm).
  void check_conditions_against_mesh(std::span<const BoundaryConditionSpec> specs) const;
  void bind_velocity_conditions(std::span<const BoundaryConditionSpec> specs);
  void bind_slip_conditions(std::span<const BoundaryConditionSpec> specs);
  void bind_outlets(std::span<const BoundaryConditionSpec> specs);
  // Their parts.
  TagGeometry tag_geometry_with_facets(const BoundaryConditionSpec& spec) const;
  void bind_velocity_function(const BoundaryConditionSpec& spec, VelocityGroup& group);
  /// Per axis, 1 when a node of the tag on the axis' rim is held by no earlier condition: the
  /// parabolic profile then spans only the other axes (next to slip walls).
  std::vector<double> free_rim_axes(const std::vector<char>& mask, const TagGeometry& geo) const;
  void bind_velocity_profile(const BoundaryConditionSpec& spec, const TagGeometry& geo,
                             const std::vector<double>& free_rim, VelocityGroup& group);
  /// Inward flux of the P1 interpolant of shape * d through the tag over the group's nodes.
  template <class Shape>
  double inflow_flux(const BoundaryConditionSpec& spec, const std::vector<double>& d,
                     const Shape& shape, const std::vector<std::int32_t>& group_nodes) const;
  std::vector<double> slip_tag_normals(int tag) const;
  void add_traction_weights(int tag, OutletGroup& group) const;

  const common::DistributedMesh& mesh_;
  common::HaloExchange& halo_;
  int dim_ = 0;
  std::vector<std::int32_t> facet_cell_;  ///< local cell of each local tagged facet
  std::vector<VelocityGroup> velocity_groups_;
  std::vector<OutletGroup> outlets_;
  std::vector<std::int32_t> slip_nodes_;
  std::vector<double>
      slip_frames_;             ///< dim*dim per slip node: orthonormal normals (rows), zero-padded
  std::vector<int> slip_rank_;  ///< number of normals per slip node
  std::vector<char> velocity_dirichlet_;
  std::vector<char> pressure_dirichlet_;
  bool has_outlet_ = false;
  double max_boundary_speed_ = 0.0;
};

}  // namespace fsi::fluid
