// Meshing a .geo through the libgmsh API (gmsh_mesher.hpp). Gmsh keeps one global model and one
// global option table per process: all access goes through one mutex, and the options a .geo may
// change are put back to Gmsh's defaults before every meshing so that runs do not leak into
// each other.
#include "fsi/common/gmsh_mesher.hpp"

#include <gmsh.h>

#include <cstdlib>
#include <mutex>
#include <utility>
#include <vector>

#include "fsi/common/error.hpp"

namespace fsi::common {
namespace {

// Options a .geo commonly sets, restored to the values they had when Gmsh was initialised.
constexpr const char* restored_options[] = {
    "Mesh.MeshSizeFactor",     "Mesh.MeshSizeMin",           "Mesh.MeshSizeMax",
    "Mesh.MeshSizeFromPoints", "Mesh.MeshSizeFromCurvature", "Mesh.MeshSizeExtendFromBoundary",
    "Mesh.Algorithm",          "Mesh.Algorithm3D",           "Mesh.RecombineAll",
    "Mesh.ElementOrder",       "Mesh.SecondOrderLinear",     "Mesh.HighOrderOptimize",
    "Mesh.Optimize",           "Mesh.OptimizeNetgen",        "Mesh.Smoothing",
    "Mesh.RandomFactor",
};

struct GmshSession {
  std::mutex mutex;
  std::vector<std::pair<const char*, double>> defaults;
};

// Initialised on first use (thread-safe static), finalised at exit.
GmshSession& session() {
  static GmshSession* s = [] {
    gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.AbortOnError", 0);  // see gmsh_step
    std::atexit([] { gmsh::finalize(); });
    auto* created = new GmshSession;  // lives until exit, after gmsh::finalize
    for (const char* name : restored_options) {
      double value = 0;
      gmsh::option::getNumber(name, value);
      created->defaults.emplace_back(name, value);
    }
    return created;
  }();
  return *s;
}

void reset_options(const GmshSession& s, int verbosity) {
  for (const auto& [name, value] : s.defaults) gmsh::option::setNumber(name, value);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.AbortOnError", 0);
  gmsh::option::setNumber("General.Verbosity", verbosity);
  // Determinism: fixed seed, one thread, the default 2D (Frontal-Delaunay) and 3D (Delaunay)
  // algorithms unless the .geo chooses others.
  gmsh::option::setNumber("Mesh.RandomSeed", 1);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads1D", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads3D", 1);
}

std::string onelab_name(const std::string& parameter) {
  return parameter.find('/') == std::string::npos ? "Parameters/" + parameter : parameter;
}

// ONELAB parameters the parsed .geo declared (DefineConstant registers the "Gmsh" client).
bool declared_by_geo(const std::string& name) {
  std::string json;
  gmsh::onelab::get(json, name);
  return json.find("\"clients\"") != std::string::npos &&
         json.find("\"Gmsh\"") != std::string::npos;
}

std::string declared_parameters() {
  std::vector<std::string> names;
  gmsh::onelab::getNames(names, "Parameters/.*");
  std::string out;
  for (const std::string& n : names) {
    if (declared_by_geo(n))
      out += (out.empty() ? "" : ", ") + n;
  }
  return out.empty() ? "none" : out;
}

// The first error Gmsh logged since the logger was (re)started, or "" when there is none.
std::string first_logged_error() {
  std::vector<std::string> messages;
  gmsh::logger::get(messages);
  for (const std::string& m : messages) {
    if (m.rfind("Error: ", 0) == 0)
      return m.substr(7);
    if (m.rfind("Error", 0) == 0)
      return m;
  }
  return "";
}

// Run one libgmsh step and refuse its result if Gmsh logged an error. Gmsh runs with
// General.AbortOnError = 0: with the default (throw), an error thrown out of the .geo parser
// leaves the parser broken for every later file of the process (seen with Gmsh 4.8.4: the next
// valid .geo opens as an empty model).
template <class Step>
void gmsh_step(const GmshMeshingOptions& opts, const char* what, Step&& step) {
  gmsh::logger::stop();
  gmsh::logger::start();  // clears the messages of the previous step
  std::string error;
  try {
    step();
  } catch (...) {
    error = "exception from libgmsh";
  }
  const std::string logged = first_logged_error();
  if (!logged.empty())
    error = logged;
  FSI_CHECK(error.empty(), opts.geo.string() << ": Gmsh failed while " << what << ": " << error);
}

std::string origin_of(const GmshMeshingOptions& opts, const std::string& parameter) {
  const auto it = opts.parameter_origins.find(parameter);
  return it == opts.parameter_origins.end() ? std::string() : "; it was set by " + it->second;
}

void check_parameters(const GmshMeshingOptions& opts) {
  for (const auto& [parameter, value] : opts.parameters) {
    FSI_CHECK(declared_by_geo(onelab_name(parameter)),
              opts.geo.string() << ": parameter '" << parameter << "' (ONELAB name '"
                                << onelab_name(parameter)
                                << "') is not declared by the .geo with DefineConstant "
                                   "(it declares: "
                                << declared_parameters() << ")" << origin_of(opts, parameter));
  }
}

void mesh_locked(const GmshSession& s, const GmshMeshingOptions& opts) {
  gmsh::clear();
  gmsh::onelab::clear();
  reset_options(s, opts.verbosity);
  for (const auto& [parameter, value] : opts.parameters) {
    gmsh::onelab::setNumber(onelab_name(parameter), {value});
  }
  gmsh_step(opts, "reading the .geo", [&] { gmsh::open(opts.geo.string()); });
  check_parameters(opts);
  const int dim = gmsh::model::getDimension();
  FSI_CHECK(dim == 2 || dim == 3,
            opts.geo.string() << ": the model has dimension " << dim << " (expected 2 or 3)");
  gmsh_step(opts, "meshing", [&] {
    gmsh::model::mesh::generate(dim);
    gmsh::model::mesh::setOrder(opts.order);  // also undoes a Mesh.ElementOrder set in the .geo
  });
  // SaveAll: keep cells of entities outside every physical group (region 0) instead of dropping
  // them silently, which is what Gmsh does by default once any physical group exists.
  gmsh::option::setNumber("Mesh.SaveAll", 1);
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::option::setNumber("Mesh.Binary", opts.binary ? 1 : 0);
  gmsh_step(opts, "writing the .msh", [&] { gmsh::write(opts.output.string()); });
  gmsh::clear();
}

}  // namespace

void generate_gmsh_mesh(const GmshMeshingOptions& opts) {
  FSI_CHECK(opts.order == 1 || opts.order == 2,
            opts.geo.string() << ": mesh order " << opts.order << " (expected 1 or 2)");
  FSI_CHECK(std::filesystem::is_regular_file(opts.geo),
            opts.geo.string() << ": geometry file not found (expected a readable .geo)");
  FSI_CHECK(!opts.output.empty(), opts.geo.string() << ": no output .msh path given");
  if (opts.output.has_parent_path())
    std::filesystem::create_directories(opts.output.parent_path());
  GmshSession& s = session();
  const std::lock_guard<std::mutex> lock(s.mutex);
  gmsh::logger::start();
  try {
    mesh_locked(s, opts);
  } catch (...) {
    gmsh::logger::stop();
    gmsh::clear();
    throw;
  }
  gmsh::logger::stop();
}

}  // namespace fsi::common
