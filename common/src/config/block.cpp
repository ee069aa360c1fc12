// Block: the handle readers use, the cross-key checks, and the unknown-key check of finish().
#include <algorithm>
#include <tuple>

#include "fsi/common/config_block.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/suggest.hpp"
#include "session.hpp"

namespace fsi::common::config {
namespace {

bool is_inside(const std::string& path, const std::string& ancestor) {
  return ancestor.empty() || path == ancestor ||
         (path.size() > ancestor.size() && path.compare(0, ancestor.size(), ancestor) == 0 &&
          path[ancestor.size()] == '.');
}

struct UnknownKey {
  int line;  // -1 for keys written by --set: they are reported first
  int column;
  std::string message;
};

std::string known_keys_hint(const std::string& key, const std::set<std::string>& read_keys) {
  const std::vector<std::string> known(read_keys.begin(), read_keys.end());
  const std::string suggestion = common::did_you_mean(key, known);
  if (!suggestion.empty())
    return suggestion;
  if (known.empty())
    return " (this block takes no keys)";
  std::string list;
  for (const std::string& name : known) list += (list.empty() ? "" : ", ") + name;
  return " (expected one of: " + list + ")";
}

void collect_unknown_keys(const detail::BlockState& block, std::vector<UnknownKey>& out) {
  if (!block.present || !block.node.IsMap())
    return;
  const detail::Session& session = *block.session;
  for (auto it = block.node.begin(); it != block.node.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (block.read_keys.count(key) != 0)
      continue;
    const std::string path = detail::join_path(block.path, key);
    const YAML::Mark mark = it->first.Mark();
    const std::string location = session.where(path, mark);
    const bool from_override = location.rfind("--set", 0) == 0;
    out.push_back({from_override ? -1 : mark.line, from_override ? -1 : mark.column,
                   location + ": unknown key '" + key + "' in '" + session.display_name(block) +
                       "'" + known_keys_hint(key, block.read_keys)});
  }
}

}  // namespace

Block::Block(std::shared_ptr<detail::BlockState> state, std::string condition)
    : state_(std::move(state)), condition_(std::move(condition)) {
  FSI_ASSERT(state_ != nullptr, "a config Block needs a state");
}

BlockKey Block::block(std::string_view key) const {
  return BlockKey(*this, std::string(key));
}
ListKey Block::list(std::string_view key) const {
  return ListKey(*this, std::string(key));
}
VariantKey Block::variant(std::string_view key) const {
  return VariantKey(*this, std::string(key));
}

bool Block::contains(std::string_view key) const {
  return !documenting() && detail::lookup(*state_, std::string(key)).IsDefined();
}

std::vector<std::string> Block::keys() const {
  std::vector<std::string> names;
  if (documenting() || !state_->present || !state_->node.IsMap())
    return names;
  for (auto it = state_->node.begin(); it != state_->node.end(); ++it) {
    names.push_back(it->first.Scalar());
  }
  return names;
}

void Block::check(bool ok, std::string_view key, std::string_view message) const {
  if (ok || documenting())
    return;
  fail(key, message);
}

void Block::fail(std::string_view key, std::string_view message) const {
  const std::string name(key);
  throw Error(detail::key_location(*state_, name) + ": " + detail::join_path(state_->path, name) +
              " " + std::string(message));
}

void Block::finish() const {
  if (documenting())
    return;
  std::vector<UnknownKey> unknown;
  for (const auto& [path, block] : state_->session->blocks) {
    if (is_inside(path, state_->path))
      collect_unknown_keys(*block, unknown);
  }
  if (unknown.empty())
    return;
  std::stable_sort(unknown.begin(), unknown.end(), [](const UnknownKey& a, const UnknownKey& b) {
    return std::tie(a.line, a.column) < std::tie(b.line, b.column);
  });
  std::string message;
  for (const UnknownKey& entry : unknown) {
    message += (message.empty() ? "" : "\n") + entry.message;
  }
  throw Error(message);
}

bool Block::documenting() const {
  return state_->session->documenting;
}
const std::string& Block::path() const {
  return state_->path;
}
std::string Block::location() const {
  return detail::block_location(*state_);
}
std::string Block::key_location(std::string_view key) const {
  return detail::key_location(*state_, std::string(key));
}

}  // namespace fsi::common::config
