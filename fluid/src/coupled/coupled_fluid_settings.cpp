// The fluid.yaml `coupling:` block: each key is documented here, where it is read.
#include "fsi/fluid/coupled_fluid_settings.hpp"

#include "fsi/coupler/coupling_config.hpp"
#include "fsi/fluid/fluid_config.hpp"
#include "fsi/postprocess/statistics_settings.hpp"

namespace fsi::fluid {
namespace {

coupler::LocationSettings read_location(common::config::Block b) {
  coupler::LocationSettings s;
  s.barycentric_tolerance =
      b.get<double>("barycentric_tolerance")
          .doc("a solid node is inside a fluid cell when each barycentric coordinate is >= -tol")
          .non_negative()
          .less_than(0.1)
          .or_default(s.barycentric_tolerance);
  s.relocate_distance = b.get<double>("relocate_distance")
                            .doc(
                                "nodes that moved less than this many cell sizes are found by "
                                "walking from their last cell, the others in the spatial bins")
                            .positive()
                            .or_default(s.relocate_distance);
  const std::string outside =
      b.get<std::string>("outside")
          .doc(
              "a solid node in no fluid cell: stop with an error, or take the nearest cell "
              "within outside_distance")
          .one_of({"error", "nearest"})
          .or_default("error");
  s.outside =
      outside == "nearest" ? coupler::OutsidePolicy::nearest : coupler::OutsidePolicy::error;
  s.outside_distance = b.get<double>("outside_distance")
                           .unit("m")
                           .doc("outside = nearest: the largest distance to the nearest cell")
                           .non_negative()
                           .or_default(0.0);
  b.check(s.outside != coupler::OutsidePolicy::nearest || s.outside_distance > 0.0,
          "outside_distance", "must be > 0 when outside is 'nearest'");
  return s;
}

}  // namespace

std::optional<CoupledFluidSettings> read_coupled_fluid_settings(common::config::Block root) {
  std::optional<common::config::Block> block =
      root.block("coupling")
          .doc(
              "present: the scene is coupled (Oks et al. 2022, Algorithm 1) and this program runs "
              "its "
              "coupled driver with the solid program (launch both with build/bin/fsirun)")
          .optional();
  if (!block)
    return std::nullopt;
  common::config::Block& b = *block;
  CoupledFluidSettings s;
  s.transport = coupler::read_transport_settings(
      b.block("transport").doc("how to reach the solid program").or_empty());
  s.location = read_location(
      b.block("location").doc("how the solid nodes are located in the fluid cells").or_empty());
  s.flow_speed = b.get<double>("flow_speed")
                     .unit("m/s")
                     .doc(
                         "the largest flow speed expected, for the convective limit of the "
                         "time step at start (0: twice the largest boundary speed)")
                     .non_negative()
                     .or_default(0.0);
  s.check_time_step = b.get<bool>("check_time_step")
                          .doc("refuse a prescribed time.dt above either program's stable step")
                          .or_default(true);
  s.stability_check_every =
      b.get<int>("stability_check_every")
          .doc("steps between checks of the current convective limit against dt (0: never)")
          .min(0)
          .or_default(100);
  s.body_boundaries =
      b.get<std::vector<std::string>>("body_boundaries")
          .doc(
              "boundary tags of the rigid part of the immersed body (e.g. the cylinder): their "
              "reaction is added to the flag's force for drag and lift")
          .or_default({});
  s.statistics = postprocess::read_statistics_settings(b);
  return s;
}

common::config::Schema coupled_fluid_config_schema() {
  return {"fluid", "fluid.yaml: the Navier-Stokes solver (fluid program), standalone or coupled",
          [](common::config::Block& root) {
            (void)read_fluid_config(root, "fluid.yaml");
            (void)read_coupled_fluid_settings(root);  // the coupled driver's block
          }};
}

}  // namespace fsi::fluid
