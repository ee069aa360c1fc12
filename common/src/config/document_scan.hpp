// Document scan: find where each YAML document of a text begins, without building any nodes.
#pragma once

#include <yaml-cpp/mark.h>

#include <string>
#include <vector>

namespace fsi::common::config::detail {

// Marks of the first event of up to `limit` documents. yaml-cpp 0.7's YAML::LoadAll never returns
// on a ',' outside a flow list (e.g. a file holding only "{a: 1},"): every call to the parser
// yields one more empty document at the comma and loops allocating forever (found by fuzz_config,
// tests/badinput/cases/config_fuzz_yaml_hang.yaml). A config has one document, so scanning at most
// two and refusing the second is both the guard and the multi-document check.
std::vector<YAML::Mark> scan_document_starts(const std::string& yaml, std::size_t limit);

// Nodes the text would have with every alias replaced by a copy of its anchor's node, counted
// without building any. yaml-cpp shares an aliased node instead of copying it, but every walk over
// the tree (the duplicate-key check, the schema, the resolved copy) visits it once per alias, so
// nine nested anchors of ten aliases each cost 10^9 visits: a config "billion laughs" that looked
// like a hang. `over_limit` is the mark of the alias at which the count first passes `limit`.
struct AliasExpansion {
  std::size_t nodes = 0;
  bool over_limit = false;
  YAML::Mark where;
};
AliasExpansion count_expanded_nodes(const std::string& yaml, std::size_t limit);

}  // namespace fsi::common::config::detail
