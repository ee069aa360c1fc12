#pragma once
// The `parameters` block of a config's `mesh` block: the scene .geo's tunable numbers other than
// its mesh size h (which is mesh.size), by the names the .geo declares them with, e.g.
//
//   mesh: {file: fluid.geo, size: 0.005, parameters: {h_far: 0.01}}
//   fsirun turek-hron-fsi3 --set fluid.mesh.parameters.h_far=0.01
//
// so that a user or a sweep can trade the far field, a refinement box or a grading without
// copying the scene. The names are free (the .geo decides them), so they are checked where they
// are used: the mesher refuses a name the .geo does not declare, naming the ones it does and this
// block's place in the config (gmsh_mesher.hpp).
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "fsi/common/config_block.hpp"

namespace fsi::common {

struct MeshSpec;  // gmsh_mesher.hpp: include it to use config_mesh_spec's result

/// @brief A .geo's parameters as a config sets them.
struct GeoParameters {
  std::map<std::string, double> values;  ///< .geo parameter name -> value
  /// name -> where it was set ("fluid.yaml:7:22: mesh.parameters.h_far", or the --set that did),
  /// for the mesher's errors
  std::map<std::string, std::string> origins;
};

/// @brief Read `parameters` from the config block `mesh`. `geo`: whether mesh.file is a .geo (the
/// block is an error otherwise). `h` is refused: it is mesh.size.
GeoParameters read_geo_parameters(const config::Block& mesh, bool geo);

/// @brief The MeshSpec of a program's config `mesh` block: `file`, its .geo `parameters`
/// (mesh.parameters) and h = `size` (mesh.size) when given, meshed at geometric `order` into
/// `output_dir` (the run directory).
MeshSpec config_mesh_spec(const std::filesystem::path& file, std::optional<double> size,
                          const GeoParameters& parameters, int order,
                          const std::filesystem::path& output_dir);

}  // namespace fsi::common
