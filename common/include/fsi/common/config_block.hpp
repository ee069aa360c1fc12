#pragma once
// The config schema layer: typed, validated reading of one YAML mapping ("block").
//
// Solvers never see YAML nodes. A reader function turns a Block into the solver's own struct, and
// documents every key at the line that reads it:
//
//   FluidTime read_time(config::Block b) {
//     FluidTime t;
//     t.dt = b.get<double>("dt").unit("s").doc("time step").positive().required();
//     t.output_every = b.get<int>("every").doc("output interval in steps").min(1).or_default(10);
//     return t;
//   }
//   Block t = root.block("time").doc("time stepping").required();
//   for (Block& bc : root.list("boundary_conditions").doc("one per boundary tag").required()) {
//     bc.variant("type").doc("kind of condition")
//         .branch("velocity", "prescribed inflow", [&](Block& v) { ... v.get<double>("value") ...
//         }) .branch("wall", "no-slip wall", [](Block&) {}) .required();
//   }
//   root.finish();   // unknown keys anywhere below root -> Error with "did you mean"
//
// Every user error throws fsi::common::Error whose message starts with `file:line:column: `
// (1-based) of the offending value (or of the enclosing block for a missing key), names the key
// path
// ("time.dt", "boundary_conditions.0.type"), the value found and what was expected. Values that
// came from a `--set` override are located as `--set time.dt=-1: ...` instead.
//
// The same reader runs in *document mode* (Document::for_reference): nothing is read, every key is
// recorded with its type, default, range, unit and doc, required keys return a placeholder that
// satisfies the declared constraints, lists yield one item and every variant branch is visited. A
// reader must therefore not act on values (open files, allocate) while documenting; cross-key
// checks go through Block::check, which is skipped in document mode.
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace fsi::common::config {

namespace detail {
struct BlockState;

/// What a key declares besides its type: documentation and constraints.
struct KeySpec {
  std::string doc;
  std::string unit;
  std::optional<double> lower;
  std::optional<double> upper;
  bool lower_strict = false;
  bool upper_strict = false;
  std::vector<std::string> choices;
  std::optional<std::size_t> size;
  bool non_empty = false;
};
}  // namespace detail

template <class T>
class Key;
class BlockKey;
class ListKey;
class VariantKey;

/// The value types a Key can read. Lists of mappings are read with Block::list.
template <class T>
inline constexpr bool is_config_value_v =
    std::is_same_v<T, bool> || std::is_same_v<T, int> || std::is_same_v<T, double> ||
    std::is_same_v<T, std::string> || std::is_same_v<T, std::vector<double>> ||
    std::is_same_v<T, std::vector<int>> || std::is_same_v<T, std::vector<std::string>>;

/// @brief One YAML mapping of a config file, with its file, key path and the record of keys read.
///
/// Cheap to copy: copies share the same state (keys read through any copy count for finish()).
class Block {
 public:
  /// @brief Start reading scalar or list-of-scalars key `key`; finish with required()/or_default().
  template <class T>
  Key<T> get(std::string_view key) const {
    static_assert(is_config_value_v<T>,
                  "config keys are bool, int, double, std::string or std::vector of int, double, "
                  "std::string; read mappings with block() and lists of mappings with list()");
    return Key<T>(*this, std::string(key));
  }

  /// @brief Start reading the nested mapping `key` (finish with required()/optional()/or_empty()).
  BlockKey block(std::string_view key) const;

  /// @brief Start reading the list of mappings `key` (finish with required()/or_empty()).
  ListKey list(std::string_view key) const;

  /// @brief Start reading a selector key whose value decides which further keys this block has.
  VariantKey variant(std::string_view key) const;

  /// @brief True when `key` is written in this block (or set by --set). Does not count as reading
  /// it.
  [[nodiscard]] bool contains(std::string_view key) const;

  /// @brief The keys written in this block (in the file or by --set), in file order; none in
  ///        document mode or when the block is absent. For blocks whose keys are names chosen by
  ///        the user (a .geo's parameters): read each one with get(), and finish() still checks.
  [[nodiscard]] std::vector<std::string> keys() const;

  /// @brief Throw an Error located at `key` (or at the block if the key is absent) unless `ok`.
  ///        Skipped in document mode, where values are placeholders. For cross-key rules:
  ///        b.check(t_end > t_start, "t_end", "must be > t_start");  ->  "...: t_end must be > ..."
  void check(bool ok, std::string_view key, std::string_view message) const;

  /// @brief Throw an Error located at `key` (or at the block): "<loc>: <path.key> <message>".
  [[noreturn]] void fail(std::string_view key, std::string_view message) const;

  /// @brief Check that every key written in this block and in the blocks read beneath it was read;
  ///        otherwise throw an Error naming each unknown key with a "did you mean" suggestion.
  ///        Call once on the root after the whole reader ran (or on one block, to check only the
  ///        keys beneath it, as fsi-statistics does). No-op in document mode.
  void finish() const;

  /// @brief True while a reader runs in document mode (values are placeholders).
  [[nodiscard]] bool documenting() const;

  /// @brief Key path of this block from the root ("" for the root, "time",
  /// "boundary_conditions.0").
  [[nodiscard]] const std::string& path() const;

  /// @brief "file:line:column" of this block (or just "file" when the block is absent/empty).
  [[nodiscard]] std::string location() const;

  /// @brief Where `key` of this block was written: "file:line:column" of its value, the
  ///        "--set a.b=v" that wrote it, or this block's location when it is absent.
  [[nodiscard]] std::string key_location(std::string_view key) const;

  /// @brief Internal: blocks are made by Document and by BlockKey/ListKey/VariantKey.
  explicit Block(std::shared_ptr<detail::BlockState> state, std::string condition = {});
  /// @brief Internal: the shared state (used by the key readers in common/src/config).
  [[nodiscard]] const std::shared_ptr<detail::BlockState>& state() const { return state_; }
  /// @brief Internal: the variant condition under which this block is documented ("type = wall").
  [[nodiscard]] const std::string& condition() const { return condition_; }

 private:
  std::shared_ptr<detail::BlockState> state_;
  std::string condition_;
};

/// @brief Builder for one typed key: declare doc/unit/constraints, then required()/or_default().
///
/// Numeric constraints apply to every element of a list. Constraints are checked on the value read
/// from the file and on the default (a default violating its own constraints is a bug:
/// InternalError).
template <class T>
class Key {
 public:
  Key(Block block, std::string key) : block_(std::move(block)), key_(std::move(key)) {}

  Key& doc(std::string text) {
    spec_.doc = std::move(text);
    return *this;
  }
  Key& unit(std::string unit) {
    spec_.unit = std::move(unit);
    return *this;
  }
  /// Numbers: value > 0.
  Key& positive() { return greater_than(0.0); }
  /// Numbers: value >= 0.
  Key& non_negative() { return min(0.0); }
  /// Numbers: value >= bound (inclusive).
  Key& min(double bound) {
    spec_.lower = bound;
    spec_.lower_strict = false;
    return *this;
  }
  /// Numbers: value <= bound (inclusive).
  Key& max(double bound) {
    spec_.upper = bound;
    spec_.upper_strict = false;
    return *this;
  }
  /// Numbers: value > bound (exclusive).
  Key& greater_than(double bound) {
    spec_.lower = bound;
    spec_.lower_strict = true;
    return *this;
  }
  /// Numbers: value < bound (exclusive).
  Key& less_than(double bound) {
    spec_.upper = bound;
    spec_.upper_strict = true;
    return *this;
  }
  /// Strings (and lists of strings): the value must be one of `choices`.
  Key& one_of(std::vector<std::string> choices) {
    spec_.choices = std::move(choices);
    return *this;
  }
  /// Lists: exactly n entries.
  Key& size(std::size_t n) {
    spec_.size = n;
    return *this;
  }
  /// Lists: at least one entry; strings: not empty.
  Key& non_empty() {
    spec_.non_empty = true;
    return *this;
  }

  /// @brief The value; absent key is an Error "<loc of block>: <path> is required (<doc>, <unit>)".
  T required();
  /// @brief The value, or `fallback` when the key is absent.
  T or_default(T fallback);
  /// @brief The value, or std::nullopt when the key is absent (always nullopt in document mode).
  std::optional<T> optional();

 private:
  Block block_;
  std::string key_;
  detail::KeySpec spec_;
};

extern template class Key<bool>;
extern template class Key<int>;
extern template class Key<double>;
extern template class Key<std::string>;
extern template class Key<std::vector<double>>;
extern template class Key<std::vector<int>>;
extern template class Key<std::vector<std::string>>;

/// @brief Builder for a nested mapping key.
class BlockKey {
 public:
  BlockKey(Block parent, std::string key) : parent_(std::move(parent)), key_(std::move(key)) {}
  BlockKey& doc(std::string text) {
    doc_ = std::move(text);
    return *this;
  }
  /// @brief The nested block; absent is an Error naming the enclosing block's location.
  Block required();
  /// @brief The nested block, or std::nullopt when absent (a Block in document mode).
  std::optional<Block> optional();
  /// @brief The nested block; when absent, an empty block whose keys all take their defaults.
  Block or_empty();

 private:
  Block parent_;
  std::string key_;
  std::string doc_;
  Block make(const char* requirement, bool allow_absent);
};

/// @brief Builder for a list-of-mappings key: each item is a Block with path "key.<index>".
class ListKey {
 public:
  ListKey(Block parent, std::string key) : parent_(std::move(parent)), key_(std::move(key)) {}
  ListKey& doc(std::string text) {
    doc_ = std::move(text);
    return *this;
  }
  /// At least one item.
  ListKey& non_empty() {
    non_empty_ = true;
    return *this;
  }
  /// @brief The items; absent is an Error. Document mode: one item with path "key[]".
  std::vector<Block> required();
  /// @brief The items, or none when the key is absent.
  std::vector<Block> or_empty();

 private:
  Block parent_;
  std::string key_;
  std::string doc_;
  bool non_empty_ = false;
  std::vector<Block> make(const char* requirement, bool allow_absent);
};

/// @brief Builder for a selector key (e.g. `type`) whose value picks the branch that reads the
///        remaining keys of the same block. Document mode visits every branch, documenting its keys
///        under the condition "<key> = <branch>".
class VariantKey {
 public:
  using Reader = std::function<void(Block&)>;

  VariantKey(Block block, std::string key) : block_(std::move(block)), key_(std::move(key)) {}
  VariantKey& doc(std::string text) {
    doc_ = std::move(text);
    return *this;
  }
  /// @brief Add a branch: when the selector equals `name`, `reader` reads this block's other keys.
  VariantKey& branch(std::string name, std::string doc, Reader reader);
  VariantKey& branch(std::string name, Reader reader) {
    return branch(std::move(name), std::string(), std::move(reader));
  }
  /// @brief Read the selector (absent is an Error), run its branch, return the selector value.
  ///        Document mode runs every branch and returns the first branch's name.
  std::string required();
  /// @brief As required(), with `fallback` (a branch name) when the selector is absent.
  std::string or_default(std::string fallback);

 private:
  struct Branch {
    std::string name;
    std::string doc;
    Reader reader;
  };
  Block block_;
  std::string key_;
  std::string doc_;
  std::vector<Branch> branches_;
  std::string select(const std::optional<std::string>& fallback);
};

}  // namespace fsi::common::config
