#pragma once
// Where the immersed solid meets the fluid (coupling_points.hpp has the two schemes): the choice
// of solid.yaml's coupling.points, kept apart so the settings can hold it without the model.
#include <string>

namespace fsi::solid {

enum class CouplingPointKind { nodes, quadrature };

/// "nodes" / "quadrature".
const char* coupling_point_kind_name(CouplingPointKind kind);
/// Parse a name as above; throws fsi::common::Error naming `where` and the valid names.
CouplingPointKind parse_coupling_point_kind(const std::string& name, const std::string& where);

}  // namespace fsi::solid
