#include "fsi/common/mesh_parameters.hpp"

#include "fsi/common/gmsh_mesher.hpp"

namespace fsi::common {

GeoParameters read_geo_parameters(const config::Block& mesh, bool geo) {
  GeoParameters parameters;
  const std::optional<config::Block> block =
      mesh.block("parameters")
          .doc(
              ".geo only: the geometry's other parameters by name, e.g. {h_far: 0.01}: each "
              "number the .geo declares with DefineConstant[NAME = {default, Name "
              "\"Parameters/NAME\"}] (the scene's .geo lists them; the mesh size h is "
              "mesh.size). A name the .geo does not declare stops the run, naming the ones it "
              "does")
          .optional();
  if (!block)
    return parameters;
  const std::vector<std::string> names = block->keys();
  mesh.check(geo || names.empty(), "parameters",
             "only applies to a .geo mesh.file (a .msh is read as it is)");
  for (const std::string& name : names) {
    block->check(name != "h", name, "is the mesh size: set it with mesh.size");
    parameters.values[name] =
        block->get<double>(name).doc("a parameter the .geo declares").required();
    parameters.origins[name] = block->key_location(name) + ": " + block->path() + "." + name;
  }
  return parameters;
}

MeshSpec config_mesh_spec(const std::filesystem::path& file, std::optional<double> size,
                          const GeoParameters& parameters, int order,
                          const std::filesystem::path& output_dir) {
  MeshSpec spec;
  spec.file = file;
  spec.parameters = parameters.values;
  spec.parameter_origins = parameters.origins;
  if (size)
    spec.parameters["h"] = *size;  // read_geo_parameters refuses an `h` of its own
  spec.order = order;
  spec.output_dir = output_dir;
  return spec;
}

}  // namespace fsi::common
