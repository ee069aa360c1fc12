// Key<T>: typed, validated reading of one key (read mode) or its documentation (document mode).
#include <cmath>
#include <string>
#include <vector>

#include "fsi/common/config_block.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/suggest.hpp"
#include "scalar_text.hpp"
#include "session.hpp"

namespace fsi::common::config {
namespace {

using detail::BlockState;
using detail::KeySpec;
using detail::Session;

[[noreturn]] void raise(const std::string& message) {
  throw Error(message);
}

// ---- per element type: name, parsing, canonical text -------------------------------------------

template <class E>
struct Element;

template <>
struct Element<bool> {
  static constexpr const char* name = "bool";
  static constexpr const char* plural = "bools";
  static constexpr const char* expected = "true or false";
  static std::optional<bool> parse(const std::string& text) { return detail::parse_bool(text); }
  static std::string text(bool value) { return value ? "true" : "false"; }
};

template <>
struct Element<int> {
  static constexpr const char* name = "integer";
  static constexpr const char* plural = "integers";
  static constexpr const char* expected = "an integer";
  static std::optional<int> parse(const std::string& text) { return detail::parse_int(text); }
  static std::string text(int value) { return std::to_string(value); }
};

template <>
struct Element<double> {
  static constexpr const char* name = "number";
  static constexpr const char* plural = "numbers";
  static constexpr const char* expected = "a number";
  static std::optional<double> parse(const std::string& text) { return detail::parse_double(text); }
  static std::string text(double value) { return detail::format_double(value); }
};

template <>
struct Element<std::string> {
  static constexpr const char* name = "string";
  static constexpr const char* plural = "strings";
  static constexpr const char* expected = "a string";
  static std::optional<std::string> parse(const std::string& text) { return text; }
  static std::string text(const std::string& value) { return value; }
};

// ---- per value type: scalar or list of elements ------------------------------------------------

template <class T>
struct Shape {
  using element = T;
  static constexpr bool is_list = false;
};

template <class E>
struct Shape<std::vector<E>> {
  using element = E;
  static constexpr bool is_list = true;
};

template <class E>
constexpr bool is_number_v = std::is_same_v<E, int> || std::is_same_v<E, double>;

template <class T>
std::string type_name() {
  using E = typename Shape<T>::element;
  if constexpr (Shape<T>::is_list) {
    return std::string("list of ") + Element<E>::plural;
  } else {
    return Element<E>::name;
  }
}

// A constraint the type cannot have is a bug in the reader, not a user error.
template <class T>
void assert_spec_fits(const KeySpec& spec, const std::string& path) {
  using E = typename Shape<T>::element;
  FSI_ASSERT(is_number_v<E> || (!spec.lower && !spec.upper),
             "key '" << path << "': numeric bounds on a " << type_name<T>());
  FSI_ASSERT((std::is_same_v<E, std::string> || spec.choices.empty()),
             "key '" << path << "': one_of() on a " << type_name<T>());
  FSI_ASSERT(Shape<T>::is_list || !spec.size,
             "key '" << path << "': size() on a " << type_name<T>());
}

std::string bounds_text(const KeySpec& spec) {
  std::string text;
  if (spec.lower) {
    text += (spec.lower_strict ? "> " : ">= ") + detail::format_double(*spec.lower);
  }
  if (spec.upper) {
    text += text.empty() ? "" : " and ";
    text += (spec.upper_strict ? "< " : "<= ") + detail::format_double(*spec.upper);
  }
  return text;
}

std::string choices_text(const std::vector<std::string>& choices) {
  std::string text;
  for (const std::string& choice : choices) {
    text += (text.empty() ? "'" : ", '") + choice + "'";
  }
  return text;
}

template <class T>
std::string constraint_text(const KeySpec& spec) {
  const bool list = Shape<T>::is_list;
  std::vector<std::string> parts;
  if (spec.size)
    parts.push_back(std::to_string(*spec.size) + " entries");
  if (spec.non_empty)
    parts.push_back(list ? "at least one entry" : "not empty");
  if (spec.lower || spec.upper)
    parts.push_back((list ? "each " : "") + bounds_text(spec));
  if (!spec.choices.empty()) {
    parts.push_back((list ? "each one of: " : "one of: ") + choices_text(spec.choices));
  }
  std::string text;
  for (const std::string& part : parts) {
    text += (text.empty() ? "" : "; ") + part;
  }
  return text;
}

// Why `value` breaks the element constraints ("must be > 0"), or "" when it satisfies them.
template <class E>
std::string element_violation(const KeySpec& spec, const E& value) {
  if constexpr (is_number_v<E>) {
    const double v = static_cast<double>(value);
    const bool low_ok = !spec.lower || (spec.lower_strict ? v > *spec.lower : v >= *spec.lower);
    const bool high_ok = !spec.upper || (spec.upper_strict ? v < *spec.upper : v <= *spec.upper);
    if (!low_ok || !high_ok)
      return "must be " + bounds_text(spec);
  }
  if constexpr (std::is_same_v<E, std::string>) {
    if (!spec.choices.empty()) {
      bool found = false;
      for (const std::string& choice : spec.choices) found = found || choice == value;
      if (!found)
        return "must be one of " + choices_text(spec.choices);
    }
  }
  return "";
}

template <class E>
void check_element(const KeySpec& spec, const E& value, const std::string& location,
                   const std::string& path, const std::string& raw) {
  const std::string violation = element_violation(spec, value);
  if (violation.empty())
    return;
  if constexpr (std::is_same_v<E, std::string>) {
    std::string got = "(got '" + raw + "'";
    if (auto match = common::closest_match(raw, spec.choices))
      got += "; did you mean '" + *match + "'?";
    raise(location + ": " + path + " " + violation + " " + got + ")");
  } else {
    raise(location + ": " + path + " " + violation + " (got " + raw + ")");
  }
}

// Parse one scalar node as E, or throw naming what was found.
template <class E>
E parse_element(const std::string& location, const std::string& path, const YAML::Node& node) {
  if (!node.IsScalar()) {
    raise(location + ": " + path + " must be " + Element<E>::expected + " (got " +
          detail::describe_node(node) + ")");
  }
  const std::optional<E> value = Element<E>::parse(node.Scalar());
  if (!value) {
    raise(location + ": " + path + " must be " + Element<E>::expected + " (got '" + node.Scalar() +
          "')");
  }
  if constexpr (std::is_same_v<E, double>) {
    if (!std::isfinite(*value)) {
      raise(location + ": " + path + " must be a finite number (got " + node.Scalar() + ")");
    }
  }
  return *value;
}

template <class T>
std::vector<std::string> element_texts(const T& value) {
  using E = typename Shape<T>::element;
  std::vector<std::string> texts;
  if constexpr (Shape<T>::is_list) {
    for (const E& element : value) texts.push_back(Element<E>::text(element));
  } else {
    texts.push_back(Element<E>::text(value));
  }
  return texts;
}

// The value as YAML text for the reference's default column.
template <class T>
std::string yaml_text(const T& value) {
  constexpr bool strings = std::is_same_v<typename Shape<T>::element, std::string>;
  auto quoted = [](const std::string& text) {
    return strings && detail::reads_as_non_string(text) ? "\"" + text + "\"" : text;
  };
  const std::vector<std::string> texts = element_texts(value);
  if constexpr (!Shape<T>::is_list) {
    return quoted(texts.front());
  } else {
    std::string text = "[";
    for (std::size_t i = 0; i < texts.size(); ++i) text += (i ? ", " : "") + quoted(texts[i]);
    return text + "]";
  }
}

template <class T>
void record_resolved(BlockState& block, const std::string& key, const T& value) {
  if (block.resolved == nullptr)
    return;
  constexpr bool strings = std::is_same_v<typename Shape<T>::element, std::string>;
  detail::ResolvedNode& node = block.resolved->entry(key);
  if constexpr (Shape<T>::is_list) {
    node.set_sequence_of_scalars(element_texts(value), strings);
  } else {
    node.set_scalar(element_texts(value).front(), strings);
  }
}

// The constraint violation of a whole value (elements, size, emptiness), or "".
template <class T>
std::string value_violation(const KeySpec& spec, const T& value) {
  if constexpr (Shape<T>::is_list) {
    if (spec.size && value.size() != *spec.size) {
      return "must have " + std::to_string(*spec.size) + " entries (got " +
             std::to_string(value.size()) + ")";
    }
    if (spec.non_empty && value.empty())
      return "must have at least one entry";
    for (const auto& element : value) {
      if (auto v = element_violation(spec, element); !v.empty())
        return v;
    }
  } else {
    if constexpr (std::is_same_v<T, std::string>) {
      if (spec.non_empty && value.empty())
        return "must not be empty";
    }
    return element_violation(spec, value);
  }
  return "";
}

// Read and validate the value of `key` if it is written; record it in the resolved tree.
template <class T>
std::optional<T> read_value(BlockState& block, const std::string& key, const KeySpec& spec) {
  using E = typename Shape<T>::element;
  Session& session = *block.session;
  const std::string path = detail::join_path(block.path, key);
  const YAML::Node node = detail::lookup(block, key);
  if (!node.IsDefined())
    return std::nullopt;
  const std::string location = session.where(path, detail::value_mark(block, key, node));
  T value{};
  if constexpr (Shape<T>::is_list) {
    if (!node.IsSequence()) {
      raise(location + ": " + path + " must be a list of " + Element<E>::plural + " (got " +
            detail::describe_node(node) + ")");
    }
    const YAML::Node& list = node;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node item = list[i];
      const std::string item_path = path + "." + std::to_string(i);
      const std::string item_location = session.where(item_path, item.Mark());
      E element = parse_element<E>(item_location, item_path, item);
      check_element(spec, element, item_location, item_path, item.Scalar());
      value.push_back(std::move(element));
    }
    if (auto violation = value_violation(spec, value); !violation.empty()) {
      raise(location + ": " + path + " " + violation);
    }
  } else {
    value = parse_element<E>(location, path, node);
    check_element(spec, value, location, path, node.Scalar());
    if (auto violation = value_violation(spec, value); !violation.empty()) {
      raise(location + ": " + path + " " + violation + " (got '" + node.Scalar() + "')");
    }
  }
  record_resolved(block, key, value);
  return value;
}

// A value satisfying the declared constraints, returned for required keys in document mode.
template <class E>
E placeholder_element(const KeySpec& spec, const std::string& key) {
  if constexpr (std::is_same_v<E, bool>) {
    return false;
  } else if constexpr (std::is_same_v<E, std::string>) {
    return spec.choices.empty() ? "<" + key + ">" : spec.choices.front();
  } else {
    double v = 1.0;
    if (spec.lower && spec.upper) {
      v = 0.5 * (*spec.lower + *spec.upper);
    } else if (spec.lower) {
      v = *spec.lower + (spec.lower_strict ? 1.0 : 0.0);
    } else if (spec.upper) {
      v = *spec.upper - (spec.upper_strict ? 1.0 : 0.0);
    }
    return static_cast<E>(v);
  }
}

template <class T>
T placeholder(const KeySpec& spec, const std::string& key) {
  using E = typename Shape<T>::element;
  if constexpr (Shape<T>::is_list) {
    const std::size_t n = spec.size ? *spec.size : (spec.non_empty ? 1 : 0);
    return T(n, placeholder_element<E>(spec, key));
  } else {
    return placeholder_element<E>(spec, key);
  }
}

template <class T>
void record_reference(const Block& block, const std::string& key, const KeySpec& spec,
                      std::string requirement) {
  BlockState& state = *block.state();
  detail::record_reference(
      *state.session, {detail::join_path(state.path, key), type_name<T>(), std::move(requirement),
                       constraint_text<T>(spec), spec.unit, spec.doc, block.condition()});
}

}  // namespace

template <class T>
T Key<T>::required() {
  BlockState& state = *block_.state();
  const std::string path = detail::join_path(state.path, key_);
  assert_spec_fits<T>(spec_, path);
  if (state.session->documenting) {
    record_reference<T>(block_, key_, spec_, "required");
    T value = placeholder<T>(spec_, key_);
    FSI_ASSERT(value_violation(spec_, value).empty(),
               "no placeholder satisfies the constraints of '" << path << "'");
    return value;
  }
  state.read_keys.insert(key_);
  if (std::optional<T> value = read_value<T>(state, key_, spec_)) {
    return std::move(*value);
  }
  raise(
      detail::missing_required_message(state, key_, detail::required_hint(spec_.doc, spec_.unit)));
}

template <class T>
T Key<T>::or_default(T fallback) {
  BlockState& state = *block_.state();
  const std::string path = detail::join_path(state.path, key_);
  assert_spec_fits<T>(spec_, path);
  const std::string violation = value_violation(spec_, fallback);
  FSI_ASSERT(violation.empty(),
             "the default " << yaml_text(fallback) << " of '" << path << "' " << violation);
  if (state.session->documenting) {
    record_reference<T>(block_, key_, spec_, yaml_text(fallback));
    return fallback;
  }
  state.read_keys.insert(key_);
  if (std::optional<T> value = read_value<T>(state, key_, spec_)) {
    return std::move(*value);
  }
  record_resolved(state, key_, fallback);
  return fallback;
}

template <class T>
std::optional<T> Key<T>::optional() {
  BlockState& state = *block_.state();
  assert_spec_fits<T>(spec_, detail::join_path(state.path, key_));
  if (state.session->documenting) {
    record_reference<T>(block_, key_, spec_, "optional");
    return std::nullopt;
  }
  state.read_keys.insert(key_);
  return read_value<T>(state, key_, spec_);
}

template class Key<bool>;
template class Key<int>;
template class Key<double>;
template class Key<std::string>;
template class Key<std::vector<double>>;
template class Key<std::vector<int>>;
template class Key<std::vector<std::string>>;

}  // namespace fsi::common::config
