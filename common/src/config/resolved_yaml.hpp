#pragma once
// YAML text of the resolved config tree.
#include <string>

#include "session.hpp"

namespace fsi::common::config::detail {

/// Block style for mappings, flow style for lists of scalars; strings that would read back as
/// another type (numbers, bools, null, empty) are double-quoted, so the text reads back the same.
std::string emit_resolved(const ResolvedNode& root);

}  // namespace fsi::common::config::detail
