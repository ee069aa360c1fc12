#include "session.hpp"

#include <algorithm>

#include "fsi/common/error.hpp"
#include "fsi/common/suggest.hpp"

namespace fsi::common::config::detail {

ResolvedNode& ResolvedNode::entry(const std::string& key) {
  FSI_ASSERT(kind == Kind::empty || kind == Kind::map,
             "resolved node for '" << key << "' is not a map");
  kind = Kind::map;
  for (auto& [name, child] : entries) {
    if (name == key) {
      return *child;
    }
  }
  entries.emplace_back(key, std::make_unique<ResolvedNode>());
  return *entries.back().second;
}

ResolvedNode& ResolvedNode::item(std::size_t index) {
  FSI_ASSERT(kind == Kind::empty || kind == Kind::sequence, "resolved node is not a sequence");
  kind = Kind::sequence;
  while (items.size() <= index) {
    items.push_back(std::make_unique<ResolvedNode>());
  }
  return *items[index];
}

void ResolvedNode::set_scalar(std::string value, bool string) {
  kind = Kind::scalar;
  text = std::move(value);
  is_string = string;
  entries.clear();
  items.clear();
}

void ResolvedNode::set_sequence_of_scalars(const std::vector<std::string>& values, bool strings) {
  kind = Kind::sequence;
  entries.clear();
  items.clear();
  for (const std::string& value : values) {
    items.push_back(std::make_unique<ResolvedNode>());
    items.back()->set_scalar(value, strings);
  }
}

BlockState& Session::block(const std::string& path) {
  auto& slot = blocks[path];
  if (!slot) {
    slot = std::make_unique<BlockState>();
    slot->session = this;
    slot->path = path;
  }
  return *slot;
}

std::string Session::where(const std::string& path, const YAML::Mark& mark) const {
  // An override replaces a whole subtree: anything at or below an overridden path came from it.
  for (std::string prefix = path; !prefix.empty();) {
    if (auto it = override_origin.find(prefix); it != override_origin.end()) {
      return it->second;
    }
    const std::size_t dot = prefix.rfind('.');
    prefix = dot == std::string::npos ? std::string() : prefix.substr(0, dot);
  }
  if (mark.is_null() || mark.line < 0) {
    return file;
  }
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::string Session::display_name(const BlockState& block) const {
  return block.path.empty() ? root_name : block.path;
}

std::string join_path(const std::string& block_path, const std::string& key) {
  return block_path.empty() ? key : block_path + "." + key;
}

YAML::Node lookup(const BlockState& block, const std::string& key) {
  if (!block.present || !block.node.IsMap()) {
    return YAML::Node(YAML::NodeType::Undefined);
  }
  const YAML::Node& map = block.node;  // const operator[] never inserts
  return map[key];
}

YAML::Mark value_mark(const BlockState& block, const std::string& key, const YAML::Node& value) {
  if (value.IsNull() && block.node.IsMap()) {
    for (auto it = block.node.begin(); it != block.node.end(); ++it) {
      if (it->first.Scalar() == key)
        return it->first.Mark();
    }
  }
  return value.Mark();
}

std::string key_location(const BlockState& block, const std::string& key) {
  const YAML::Node value = lookup(block, key);
  if (value.IsDefined()) {
    return block.session->where(join_path(block.path, key), value_mark(block, key, value));
  }
  return block_location(block);
}

std::string block_location(const BlockState& block) {
  return block.session->where(block.path, block.mark);
}

std::string describe_node(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined: return "nothing";
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
  }
  return "an unknown node";
}

void record_reference(Session& session, KeyReference entry) {
  if (std::find(session.reference.begin(), session.reference.end(), entry) ==
      session.reference.end()) {
    session.reference.push_back(std::move(entry));
  }
}

std::shared_ptr<BlockState> share(const std::shared_ptr<BlockState>& owner_of_session,
                                  BlockState& state) {
  return std::shared_ptr<BlockState>(owner_of_session, &state);
}

std::string required_hint(const std::string& doc, const std::string& unit) {
  if (doc.empty() && unit.empty())
    return "";
  if (unit.empty())
    return " (" + doc + ")";
  if (doc.empty())
    return " (in " + unit + ")";
  return " (" + doc + ", " + unit + ")";
}

std::string missing_required_message(const BlockState& block, const std::string& key,
                                     const std::string& hint) {
  std::string typos;
  if (block.present && block.node.IsMap()) {
    for (auto it = block.node.begin(); it != block.node.end(); ++it) {
      const std::string written = it->first.Scalar();
      if (block.read_keys.count(written) != 0 || !common::closest_match(written, {key}))
        continue;
      typos += block.session->where(join_path(block.path, written), it->first.Mark()) +
               ": unknown key '" + written + "' in '" + block.session->display_name(block) +
               "' (did you mean '" + key + "'?)\n";
    }
  }
  return typos + block_location(block) + ": " + join_path(block.path, key) + " is required" + hint;
}

}  // namespace fsi::common::config::detail
