#pragma once
// `--set a.b.c=value` overrides, applied to the parsed YAML tree before any reader runs.
#include <string>

#include "session.hpp"

namespace fsi::common::config::detail {

/// Apply one override "path=value" to `session.tree`: the value is parsed as YAML (a scalar, or a
/// flow list/mapping such as [0.2, 0.2]); mappings on the way are created when missing; list
/// indices must exist. Records the origin of every node it writes so that messages about them say
/// "--set path=value". Throws Error naming the argument when it cannot be applied.
void apply_override(Session& session, const std::string& argument);

}  // namespace fsi::common::config::detail
