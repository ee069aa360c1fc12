#pragma once
// Meshing a scene's geometry (.geo) with the libgmsh C++ API, and one entry point, load_mesh(),
// that gives a Mesh from either a .msh file or a .geo file plus parameters.
//
// Parameters: the .geo declares each tunable number with DefineConstant and a ONELAB name, e.g.
//     DefineConstant[ h = {0.02, Name "Parameters/h"} ];
// and the mesher sets it before the file is parsed, with gmsh::onelab::setNumber("Parameters/h")
// (caller names without a '/' get the "Parameters/" prefix; names with one are used as they are).
// Checked with Gmsh 4.8.4: gmsh::parser::setNumber does not exist yet in 4.8, and a plain
// assignment "h = 0.02;" in the .geo ignores the ONELAB value. A parameter that the .geo does not
// declare (ONELAB lists no "Gmsh" client for it after parsing) is an error naming the .geo and the
// parameters it declares, so a typo in a config cannot silently mesh at the default size.
//
// Gmsh state is process-global: the library is initialised once per process (on first use, thread-
// safely, and finalised at exit) and every meshing call runs under one mutex, starting from a clear
// model. Output is quiet (General.Terminal = 0, General.Verbosity = 1 by default); meshing is
// deterministic (Mesh.RandomSeed fixed, single-threaded, fixed 2D/3D algorithms).
#include <mpi.h>

#include <filesystem>
#include <map>
#include <string>

#include "fsi/common/mesh.hpp"

namespace fsi::common {

/// @brief What to mesh and how.
struct GmshMeshingOptions {
  std::filesystem::path geo;                 ///< the .geo file
  std::map<std::string, double> parameters;  ///< ONELAB name without "Parameters/" -> value
  /// parameter -> where it was set ("fluid.yaml:5:22: mesh.parameters.h_far"), named in the
  /// error for an undeclared one; a parameter without an entry is named alone
  std::map<std::string, std::string> parameter_origins;
  int order = 1;                 ///< 1 (tri3/tet4) or 2 (tri6/tet10)
  std::filesystem::path output;  ///< the .msh to write (format 4.1)
  bool binary = false;           ///< write binary .msh instead of ASCII
  int verbosity = 1;             ///< Gmsh General.Verbosity (1: errors only)
};

/// @brief Mesh opts.geo and write opts.output (parent directories are created). Throws
/// fsi::common::Error naming the .geo when it is missing, a parameter is unknown, the order is not
/// 1 or 2, or Gmsh reports an error. Not collective: call on one rank (see load_mesh).
void generate_gmsh_mesh(const GmshMeshingOptions& opts);

/// @brief A mesh to load: a .msh file, or a .geo to mesh with parameters and order.
struct MeshSpec {
  std::filesystem::path file;                ///< .msh (read as is) or .geo (meshed first)
  std::map<std::string, double> parameters;  ///< .geo only: see GmshMeshingOptions::parameters
  std::map<std::string, std::string> parameter_origins;  ///< .geo only: see GmshMeshingOptions
  int order = 1;                                         ///< .geo only: geometric order, 1 or 2
  std::filesystem::path output_dir;                      ///< .geo only: where <stem>.msh is written
  bool binary = false;                                   ///< .geo only: write the .msh in binary
};

/// @brief The .msh path that load_mesh reads for spec (spec.file itself, or
/// output_dir/<stem of the .geo>.msh).
std::filesystem::path mesh_file_for(const MeshSpec& spec);

/// @brief Load a mesh in this process alone: read spec.file if it is a .msh; mesh it first if it is
/// a .geo. Throws fsi::common::Error for any other extension.
Mesh load_mesh(const MeshSpec& spec);

/// @brief Collective over comm: rank 0 meshes the .geo (if any), the outcome is broadcast (so a
/// Gmsh error throws the same Error on every rank instead of leaving the others waiting), then
/// every rank reads the whole .msh, and the ranks agree on the outcome of the read before
/// returning. output_dir must be visible to all ranks (one machine, or a shared file system).
Mesh load_mesh(const MeshSpec& spec, MPI_Comm comm);

}  // namespace fsi::common
