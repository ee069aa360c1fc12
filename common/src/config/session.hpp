#pragma once
// Internal state behind Document and Block (not installed; only common/src/config includes it).
//
// One Session per Document owns every BlockState (keyed by block path), the record of where
// --set overrides put values, the resolved tree and, in document mode, the key reference.
// A Block handle is a shared_ptr aliasing the Session's ownership, so no handle dangles and there
// are no ownership cycles.
#include <yaml-cpp/yaml.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fsi/common/config_block.hpp"
#include "fsi/common/config_reference.hpp"

namespace fsi::common::config::detail {

/// The resolved config as it is read: an ordered tree of scalars, mappings and sequences.
/// Children are never removed, so pointers to nodes stay valid while the Session lives.
struct ResolvedNode {
  enum class Kind { empty, scalar, map, sequence };
  Kind kind = Kind::empty;
  std::string text;        // scalar: canonical YAML text of the value
  bool is_string = false;  // scalar holds a string (quoted on output when it reads as non-string)
  std::vector<std::pair<std::string, std::unique_ptr<ResolvedNode>>> entries;  // map
  std::vector<std::unique_ptr<ResolvedNode>> items;                            // sequence

  /// Map entry `key` (created at the end if new); turns an empty node into a map.
  ResolvedNode& entry(const std::string& key);
  /// Sequence item `index` (created if new); turns an empty node into a sequence.
  ResolvedNode& item(std::size_t index);
  void set_scalar(std::string value, bool string);
  void set_sequence_of_scalars(const std::vector<std::string>& values, bool strings);
};

struct Session;

struct BlockState {
  Session* session = nullptr;
  std::string path;      // "" (root), "time", "boundary_conditions.0", doc mode "bcs[]"
  YAML::Node node;       // the mapping; undefined when absent
  bool present = false;  // written in the file (or by --set)
  YAML::Mark mark = YAML::Mark::null_mark();  // where the block is (parent's mark when absent)
  std::set<std::string> read_keys;
  ResolvedNode* resolved = nullptr;  // where values read here are recorded (null: not recorded)
};

struct Session {
  std::string file;       // name used in messages
  std::string root_name;  // "fluid"
  bool documenting = false;
  YAML::Node tree;                                     // the parsed document, overrides applied
  std::map<std::string, std::string> override_origin;  // value path -> "--set a.b=v"
  std::map<std::string, std::unique_ptr<BlockState>> blocks;
  ResolvedNode resolved;
  std::vector<KeyReference> reference;

  /// The state of the block at `path`, created (absent, no resolved node) on first use.
  BlockState& block(const std::string& path);
  /// "file:line:col" of `mark`, or the --set argument that wrote `path`, or just the file.
  [[nodiscard]] std::string where(const std::string& path, const YAML::Mark& mark) const;
  /// How a block is named in messages: the root name for the root, else its path.
  [[nodiscard]] std::string display_name(const BlockState& block) const;
};

/// Path of `key` inside the block at `block_path` ("time" + "dt" -> "time.dt").
std::string join_path(const std::string& block_path, const std::string& key);

/// The value of `key` in `block` (undefined Node when absent). Never modifies the tree.
YAML::Node lookup(const BlockState& block, const std::string& key);

/// Where `key`'s value is: its own mark, or the key's mark when the value is empty ("dt:" has no
/// value token; yaml-cpp would point at whatever follows).
YAML::Mark value_mark(const BlockState& block, const std::string& key, const YAML::Node& value);

/// Location of `key`'s value, or of the block when the key is absent.
std::string key_location(const BlockState& block, const std::string& key);

/// Location of the block itself.
std::string block_location(const BlockState& block);

/// "a list", "a mapping", "an empty value" or "'text'": what a node holds, for messages.
std::string describe_node(const YAML::Node& node);

/// Record a reference entry (document mode), skipping exact duplicates.
void record_reference(Session& session, KeyReference entry);

/// Shared handle to `state` that keeps its Session alive.
std::shared_ptr<BlockState> share(const std::shared_ptr<BlockState>& owner_of_session,
                                  BlockState& state);

/// " (doc, unit)" / " (doc)" / "" for "is required" messages.
std::string required_hint(const std::string& doc, const std::string& unit);

/// The message for a required `key` absent from `block`. A misspelt key hides the required one it
/// stands for, and its "unknown key" error would come only when the block is finished, after this
/// one: so the keys of the block that no reader has taken yet and that are a plausible typo of
/// `key` come first, each with its file:line:col, then "<path> is required<hint>".
std::string missing_required_message(const BlockState& block, const std::string& key,
                                     const std::string& hint);

}  // namespace fsi::common::config::detail
