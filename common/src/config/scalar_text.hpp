#pragma once
// Strict parsing and canonical formatting of YAML scalars for the config layer.
//
// Numbers are parsed with std::from_chars (decimal only: "010" is ten, not YAML 1.1 octal eight);
// doubles are printed in the shortest text that reads back to the same value.
#include <optional>
#include <string>
#include <string_view>

namespace fsi::common::config::detail {

/// A decimal integer with optional sign that fits in int; nullopt otherwise.
std::optional<int> parse_int(std::string_view text);

/// A decimal floating-point number with optional sign, or YAML's .inf/-.inf/.nan (returned as the
/// non-finite value so that the caller can say "must be a finite number"); nullopt otherwise.
std::optional<double> parse_double(std::string_view text);

/// true/false (also yes/no, on/off in any case, as yaml-cpp accepts); nullopt otherwise.
std::optional<bool> parse_bool(std::string_view text);

/// Shortest round-trip text of `value` ("0.001", "1e-10", "3").
std::string format_double(double value);

/// True when a plain (unquoted) scalar `text` would read back as something other than a string:
/// empty, null, a bool or a number. Such strings are written quoted.
bool reads_as_non_string(std::string_view text);

}  // namespace fsi::common::config::detail
