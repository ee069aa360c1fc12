// BlockKey, ListKey, VariantKey: nested mappings, lists of mappings and type-selected branches.
#include <algorithm>

#include "fsi/common/config_block.hpp"
#include "fsi/common/error.hpp"
#include "session.hpp"

namespace fsi::common::config {
namespace {

using detail::BlockState;
using detail::Session;

[[noreturn]] void raise(const std::string& message) {
  throw Error(message);
}

void record(const Block& parent, const std::string& key, std::string type, std::string requirement,
            std::string allowed, std::string doc) {
  BlockState& state = *parent.state();
  detail::record_reference(
      *state.session, {detail::join_path(state.path, key), std::move(type), std::move(requirement),
                       std::move(allowed), "", std::move(doc), parent.condition()});
}

// An empty value ("output:" with nothing below) counts as an empty mapping or list: the user
// wrote the key and meant "all defaults" / "none".
bool is_empty_value(const YAML::Node& node) {
  return node.IsNull();
}

}  // namespace

// ---- BlockKey -----------------------------------------------------------------------------------

Block BlockKey::required() {
  return make("required", false);
}

Block BlockKey::or_empty() {
  return make("optional", true);
}

std::optional<Block> BlockKey::optional() {
  BlockState& parent = *parent_.state();
  if (!parent.session->documenting && !detail::lookup(parent, key_).IsDefined()) {
    parent.read_keys.insert(key_);
    return std::nullopt;
  }
  return make("optional", true);
}

Block BlockKey::make(const char* requirement, bool allow_absent) {
  BlockState& parent = *parent_.state();
  Session& session = *parent.session;
  const std::string path = detail::join_path(parent.path, key_);
  BlockState& child = session.block(path);
  if (session.documenting) {
    record(parent_, key_, "block", requirement, "", doc_);
    return Block(detail::share(parent_.state(), child), parent_.condition());
  }
  parent.read_keys.insert(key_);
  const YAML::Node value = detail::lookup(parent, key_);
  if (!value.IsDefined()) {
    if (!allow_absent) {
      raise(detail::missing_required_message(parent, key_, detail::required_hint(doc_, "")));
    }
    child.present = false;
    child.mark = parent.mark;
  } else if (value.IsMap() || is_empty_value(value)) {
    child.present = true;
    child.node = value;
    child.mark = value.Mark();
  } else {
    raise(session.where(path, detail::value_mark(parent, key_, value)) + ": " + path +
          " must be a mapping of keys (got " + detail::describe_node(value) + ")");
  }
  if (parent.resolved != nullptr) {
    child.resolved = &parent.resolved->entry(key_);
  }
  return Block(detail::share(parent_.state(), child), parent_.condition());
}

// ---- ListKey ------------------------------------------------------------------------------------

std::vector<Block> ListKey::required() {
  return make("required", false);
}

std::vector<Block> ListKey::or_empty() {
  return make("optional", true);
}

std::vector<Block> ListKey::make(const char* requirement, bool allow_absent) {
  BlockState& parent = *parent_.state();
  Session& session = *parent.session;
  const std::string path = detail::join_path(parent.path, key_);
  if (session.documenting) {
    record(parent_, key_, "list of blocks", requirement, non_empty_ ? "at least one item" : "",
           doc_);
    BlockState& item = session.block(path + "[]");
    return {Block(detail::share(parent_.state(), item), parent_.condition())};
  }
  parent.read_keys.insert(key_);
  const YAML::Node value = detail::lookup(parent, key_);
  if (!value.IsDefined() && !allow_absent) {
    raise(detail::missing_required_message(parent, key_, detail::required_hint(doc_, "")));
  }
  if (value.IsDefined() && !value.IsSequence() && !is_empty_value(value)) {
    raise(session.where(path, detail::value_mark(parent, key_, value)) + ": " + path +
          " must be a list of mappings (got " + detail::describe_node(value) + ")");
  }
  // yaml-cpp throws on any query but IsDefined() of an undefined node.
  const std::size_t count = value.IsDefined() && value.IsSequence() ? value.size() : 0;
  if (non_empty_ && count == 0) {
    const std::string location = value.IsDefined()
                                     ? session.where(path, detail::value_mark(parent, key_, value))
                                     : detail::block_location(parent);
    raise(location + ": " + path + " must have at least one item" +
          detail::required_hint(doc_, ""));
  }
  detail::ResolvedNode* resolved = nullptr;
  if (parent.resolved != nullptr) {
    resolved = &parent.resolved->entry(key_);
    resolved->kind = detail::ResolvedNode::Kind::sequence;
  }
  std::vector<Block> items;
  const YAML::Node& list = value;
  for (std::size_t i = 0; i < count; ++i) {
    const YAML::Node item = list[i];
    const std::string item_path = path + "." + std::to_string(i);
    if (!item.IsMap()) {
      raise(session.where(item_path, item.Mark()) + ": " + item_path +
            " must be a mapping of keys (got " + detail::describe_node(item) + ")");
    }
    BlockState& state = session.block(item_path);
    state.present = true;
    state.node = item;
    state.mark = item.Mark();
    state.resolved = resolved != nullptr ? &resolved->item(i) : nullptr;
    items.emplace_back(detail::share(parent_.state(), state), parent_.condition());
  }
  return items;
}

// ---- VariantKey ---------------------------------------------------------------------------------

VariantKey& VariantKey::branch(std::string name, std::string doc, Reader reader) {
  const bool duplicate = std::any_of(branches_.begin(), branches_.end(),
                                     [&](const Branch& b) { return b.name == name; });
  FSI_ASSERT(!duplicate, "variant '" << key_ << "' has two branches named '" << name << "'");
  branches_.push_back({std::move(name), std::move(doc), std::move(reader)});
  return *this;
}

std::string VariantKey::required() {
  return select(std::nullopt);
}

std::string VariantKey::or_default(std::string fallback) {
  return select(fallback);
}

std::string VariantKey::select(const std::optional<std::string>& fallback) {
  FSI_ASSERT(!branches_.empty(), "variant '" << key_ << "' has no branches");
  std::vector<std::string> names;
  for (const Branch& b : branches_) names.push_back(b.name);
  FSI_ASSERT(!fallback || std::find(names.begin(), names.end(), *fallback) != names.end(),
             "the default '" << *fallback << "' of variant '" << key_ << "' is not a branch");
  BlockState& state = *block_.state();
  const std::string path = detail::join_path(state.path, key_);

  if (state.session->documenting) {
    std::string allowed;
    std::string doc = doc_;
    for (const Branch& b : branches_) {
      allowed += (allowed.empty() ? "one of: '" : ", '") + b.name + "'";
      if (!b.doc.empty())
        doc += (doc.empty() ? "" : "; ") + ("'" + b.name + "': " + b.doc);
    }
    record(block_, key_, "string", fallback ? *fallback : "required", allowed, doc);
    for (Branch& b : branches_) {
      const std::string condition = path + " = " + b.name;
      Block inside(block_.state(), block_.condition().empty()
                                       ? condition
                                       : block_.condition() + " and " + condition);
      b.reader(inside);
    }
    return fallback ? *fallback : names.front();
  }

  Key<std::string> selector = block_.get<std::string>(key_).doc(doc_).one_of(names);
  const std::string chosen = fallback ? selector.or_default(*fallback) : selector.required();
  for (Branch& b : branches_) {
    if (b.name == chosen) {
      Block inside = block_;
      b.reader(inside);
    }
  }
  return chosen;
}

}  // namespace fsi::common::config
