#include "resolved_yaml.hpp"

#include <algorithm>

#include "scalar_text.hpp"

namespace fsi::common::config::detail {
namespace {

bool is_scalar(const std::unique_ptr<ResolvedNode>& node) {
  return node->kind == ResolvedNode::Kind::scalar;
}

void emit(YAML::Emitter& out, const ResolvedNode& node) {
  switch (node.kind) {
    case ResolvedNode::Kind::empty:
      out << YAML::Flow << YAML::BeginMap << YAML::EndMap;  // a block read with no keys: "{}"
      return;
    case ResolvedNode::Kind::scalar:
      if (node.is_string && reads_as_non_string(node.text)) {
        out << YAML::DoubleQuoted << node.text;
      } else {
        out << node.text;
      }
      return;
    case ResolvedNode::Kind::map:
      out << YAML::BeginMap;
      for (const auto& [key, child] : node.entries) {
        out << YAML::Key << key << YAML::Value;
        emit(out, *child);
      }
      out << YAML::EndMap;
      return;
    case ResolvedNode::Kind::sequence:
      if (std::all_of(node.items.begin(), node.items.end(), is_scalar)) {
        out << YAML::Flow;
      }
      out << YAML::BeginSeq;
      for (const auto& item : node.items) emit(out, *item);
      out << YAML::EndSeq;
      return;
  }
}

}  // namespace

std::string emit_resolved(const ResolvedNode& root) {
  YAML::Emitter out;
  emit(out, root);
  return std::string(out.c_str()) + "\n";
}

}  // namespace fsi::common::config::detail
