// The names of solid.yaml's coupling.points (coupling_point_kind.hpp).
#include "fsi/solid/coupling_point_kind.hpp"

#include "fsi/common/error.hpp"

namespace fsi::solid {

const char* coupling_point_kind_name(CouplingPointKind kind) {
  return kind == CouplingPointKind::nodes ? "nodes" : "quadrature";
}

CouplingPointKind parse_coupling_point_kind(const std::string& name, const std::string& where) {
  for (const CouplingPointKind kind : {CouplingPointKind::nodes, CouplingPointKind::quadrature}) {
    if (name == coupling_point_kind_name(kind))
      return kind;
  }
  FSI_FAIL(where << ": unknown coupling points '" << name
                 << "' (expected one of: nodes, quadrature)");
}

}  // namespace fsi::solid
