// One entry point for programs: a Mesh from a .msh, or from a .geo meshed on the fly.
#include <mpi.h>

#include <string>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/common/gmsh_mesher.hpp"
#include "fsi/common/gmsh_reader.hpp"
#include "fsi/common/log.hpp"

namespace fsi::common {
namespace {

bool is_geo(const MeshSpec& spec) {
  return spec.file.extension() == ".geo";
}

void check_extension(const MeshSpec& spec) {
  const auto ext = spec.file.extension();
  FSI_CHECK(ext == ".msh" || ext == ".geo", spec.file.string()
                                                << ": unknown mesh file type '" << ext.string()
                                                << "' (expected a .msh mesh or a .geo geometry)");
}

GmshMeshingOptions meshing_options(const MeshSpec& spec) {
  GmshMeshingOptions opts;
  opts.geo = spec.file;
  opts.parameters = spec.parameters;
  opts.parameter_origins = spec.parameter_origins;
  opts.order = spec.order;
  opts.output = mesh_file_for(spec);
  opts.binary = spec.binary;
  return opts;
}

void mesh_geo(const MeshSpec& spec) {
  const GmshMeshingOptions opts = meshing_options(spec);
  log::info("meshing ", spec.file.string(), " (order ", spec.order, ") -> ", opts.output.string());
  generate_gmsh_mesh(opts);
}

}  // namespace

std::filesystem::path mesh_file_for(const MeshSpec& spec) {
  if (!is_geo(spec))
    return spec.file;
  return spec.output_dir / (spec.file.stem().string() + ".msh");
}

Mesh load_mesh(const MeshSpec& spec) {
  check_extension(spec);
  if (is_geo(spec))
    mesh_geo(spec);
  return read_gmsh(mesh_file_for(spec));
}

Mesh load_mesh(const MeshSpec& spec, MPI_Comm comm) {
  check_extension(spec);  // same answer on every rank: no collective needed yet
  if (is_geo(spec)) {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    std::string error;
    if (rank == 0) {
      try {
        mesh_geo(spec);
      } catch (const Error& e) {
        error = e.what();
      }
    }
    // Broadcast the outcome so every rank throws the same error rather than waiting for a file.
    int length = static_cast<int>(error.size());
    MPI_Bcast(&length, 1, MPI_INT, 0, comm);
    error.resize(static_cast<std::size_t>(length));
    MPI_Bcast(error.data(), length, MPI_CHAR, 0, comm);
    if (!error.empty())
      throw Error(error);
  }
  // Every rank reads; agree on the outcome so that no rank goes on to a collective alone.
  Mesh mesh;
  std::string read_error;
  try {
    mesh = read_gmsh(mesh_file_for(spec));
  } catch (const Error& e) {
    read_error = e.what();
  }
  int failed = read_error.empty() ? 0 : 1;
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, comm);
  if (!read_error.empty())
    throw Error(read_error);
  FSI_CHECK(failed == 0, mesh_file_for(spec).string()
                             << ": reading the mesh failed on another rank");
  return mesh;
}

}  // namespace fsi::common
