#pragma once
// A small reader shaped like a solver's: nested blocks, a list of mappings with a variant,
// numeric ranges, a fixed-size vector. Shared by the config tests and the reference example
// program.
#include <string>
#include <vector>

#include "fsi/common/config.hpp"

namespace fsi::test {

struct ExampleBoundary {
  std::string tag;
  std::string type;
  double value = 0.0;   // velocity only
  std::string profile;  // velocity only
};

struct ExampleConfig {
  std::string mesh_file;
  double dt = 0.0;
  double t_end = 0.0;
  int every = 0;
  bool verbose = false;
  double density = 0.0;
  std::vector<double> probe_center;
  std::vector<std::string> fields;
  std::vector<ExampleBoundary> boundaries;
};

inline ExampleConfig read_example(fsi::common::config::Block& root) {
  ExampleConfig c;
  c.mesh_file = root.block("mesh")
                    .doc("the mesh")
                    .required()
                    .get<std::string>("file")
                    .doc("Gmsh .msh or .geo file")
                    .non_empty()
                    .required();

  const auto time = root.block("time").doc("time stepping").required();
  c.dt = time.get<double>("dt").unit("s").doc("time step").positive().required();
  c.t_end = time.get<double>("t_end").unit("s").doc("end time").positive().required();
  c.every = time.get<int>("every").doc("output interval in steps").min(1).max(1000).or_default(10);
  time.check(c.t_end >= c.dt, "t_end", "must be >= time.dt");

  const auto output = root.block("output").doc("what is written").or_empty();
  c.verbose = output.get<bool>("verbose").doc("log every step").or_default(false);
  c.fields = output.get<std::vector<std::string>>("fields")
                 .doc("fields to write")
                 .one_of({"velocity", "pressure", "vorticity"})
                 .or_default({"velocity", "pressure"});

  c.density = root.block("fluid")
                  .doc("material")
                  .required()
                  .get<double>("density")
                  .unit("kg/m^3")
                  .doc("density")
                  .positive()
                  .required();
  c.probe_center = root.get<std::vector<double>>("probe")
                       .unit("m")
                       .doc("probe point")
                       .size(2)
                       .or_default({0.2, 0.2});

  for (auto& item :
       root.list("boundary_conditions").doc("one per boundary tag").non_empty().required()) {
    ExampleBoundary bc;
    bc.tag = item.get<std::string>("tag").doc("boundary tag").required();
    bc.type = item.variant("type")
                  .doc("kind of condition")
                  .branch("velocity", "prescribed inflow",
                          [&](fsi::common::config::Block& b) {
                            bc.value =
                                b.get<double>("value").unit("m/s").doc("peak speed").required();
                            bc.profile = b.get<std::string>("profile")
                                             .doc("inflow shape")
                                             .one_of({"uniform", "parabolic"})
                                             .or_default("parabolic");
                          })
                  .branch("wall", "no-slip wall", [](fsi::common::config::Block&) {})
                  .branch("outlet", "zero traction", [](fsi::common::config::Block&) {})
                  .required();
    c.boundaries.push_back(bc);
  }
  return c;
}

inline const char* example_yaml() {
  return "mesh:\n"                 // 1
         "  file: channel.geo\n"   // 2
         "time:\n"                 // 3
         "  dt: 1e-3\n"            // 4
         "  t_end: 0.5\n"          // 5
         "fluid:\n"                // 6
         "  density: 1000\n"       // 7
         "boundary_conditions:\n"  // 8
         "  - tag: inlet\n"        // 9
         "    type: velocity\n"    // 10
         "    value: 2\n"          // 11
         "  - tag: walls\n"        // 12
         "    type: wall\n";       // 13
}

}  // namespace fsi::test
