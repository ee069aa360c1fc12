// The solid.yaml `coupling:` block: each key is documented here, where it is read.
#include "fsi/solid/coupled_solid_settings.hpp"

#include "fsi/coupler/coupling_config.hpp"

namespace fsi::solid {
std::optional<CoupledSolidSettings> read_coupled_solid_settings(common::config::Block root) {
  std::optional<common::config::Block> block =
      root.block("coupling")
          .doc(
              "present: the scene is coupled (Oks et al. 2022, Algorithm 1) and this program runs "
              "in FSI "
              "mode with the fluid program (launch both with build/bin/fsirun)")
          .optional();
  if (!block)
    return std::nullopt;
  common::config::Block& b = *block;
  CoupledSolidSettings s;
  s.transport = coupler::read_transport_settings(
      b.block("transport").doc("how to reach the fluid program").or_empty());
  s.fluid_density = b.get<double>("fluid_density")
                        .unit("kg/m^3")
                        .doc(
                            "the fluid's density rho_f, for the extra inertia rho_s - rho_f and "
                            "the flag force; must equal fluid.yaml fluid.density (the handshake "
                            "compares them)")
                        .positive()
                        .required();
  s.safety = b.get<double>("safety")
                 .doc("automatic dt = safety * the critical step h_min / c")
                 .positive()
                 .max(1.0)
                 .or_default(s.safety);
  s.check_time_step = b.get<bool>("check_time_step")
                          .doc("refuse a prescribed time.dt above the critical step")
                          .or_default(true);
  s.extra_inertia = b.get<bool>("extra_inertia")
                        .doc(
                            "carry the excess inertia (rho_s - rho_f) on the solid side (off: "
                            "the solid moves with the fluid's inertia only, as if rho_s = rho_f)")
                        .or_default(true);
  s.max_speed = b.get<double>("max_speed")
                    .unit("m/s")
                    .doc(
                        "stop when a solid node moves faster than this (0: the solid's "
                        "dilatational wave speed, beyond which strains would exceed 1)")
                    .non_negative()
                    .or_default(0.0);
  const std::string points =
      b.get<std::string>("points")
          .doc(
              "where the solid meets the fluid: nodes (Oks et al. 2022, eqs. 49-52: velocity "
              "interpolated at the nodes, nodal forces spread from them) or quadrature "
              "(Griffith & Luo's immersed FE coupling: velocity at the cells' quadrature "
              "points, L2-projected onto the nodes; forces spread from the same points by "
              "the transpose)")
          .one_of({coupling_point_kind_name(CouplingPointKind::nodes),
                   coupling_point_kind_name(CouplingPointKind::quadrature)})
          .or_default(coupling_point_kind_name(s.points));
  s.points = parse_coupling_point_kind(points, "coupling.points");  // one_of has checked it
  s.quadrature_degree = b.get<int>("quadrature_degree")
                            .doc(
                                "points: quadrature: degree of the cell rule whose points couple "
                                "(4: 6 points per triangle, 14 per tetrahedron; >= 4 reproduces a "
                                "P2 velocity field exactly; tabulated to 6 on triangles, to 5 "
                                "on tetrahedra)")
                            .min(1)
                            .max(6)
                            .or_default(s.quadrature_degree);
  return s;
}

}  // namespace fsi::solid
