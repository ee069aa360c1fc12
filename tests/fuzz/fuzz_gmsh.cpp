// libFuzzer target: the Gmsh .msh 4.1 reader (ASCII and binary), then the checks a program runs on
// a mesh it has read (tag lookups, facet-to-cell search, orientation). fsi::common::Error is the
// expected outcome of a malformed mesh; anything else escaping, a crash or a sanitizer report is a
// bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fsi/common/error.hpp"
#include "fsi/common/gmsh_reader.hpp"
#include "fsi/common/mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view contents(reinterpret_cast<const char*>(data), size);
  try {
    const fsi::common::Mesh mesh = fsi::common::parse_gmsh(contents, "fuzz.msh");
    (void)fsi::common::node_to_cells(mesh);
    (void)fsi::common::facet_to_cell(mesh);
    for (const auto& entry : mesh.boundary_tags) {
      (void)mesh.boundary_nodes(entry.first);
    }
    fsi::common::check_cell_orientation(mesh);
  } catch (const fsi::common::Error&) {
    // A located user error: the intended answer to a malformed mesh.
  }
  return 0;
}
