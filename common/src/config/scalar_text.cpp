#include "scalar_text.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace fsi::common::config::detail {
namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// from_chars accepts a leading '-' but not '+'; YAML allows both.
std::string_view without_plus(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') {
    text.remove_prefix(1);
  }
  return text;
}

}  // namespace

std::optional<int> parse_int(std::string_view text) {
  text = without_plus(text);
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty()) {
    return std::nullopt;
  }
  return value;
}

std::optional<double> parse_double(std::string_view text) {
  const std::string lower = lowercase(text);
  if (lower == ".inf" || lower == "+.inf")
    return std::numeric_limits<double>::infinity();
  if (lower == "-.inf")
    return -std::numeric_limits<double>::infinity();
  if (lower == ".nan")
    return std::numeric_limits<double>::quiet_NaN();
  text = without_plus(text);
  double value = 0.0;
  const char* end = text.data() + text.size();
  // general format only: no hex floats, which from_chars would otherwise accept with chars_format.
  const auto [ptr, ec] = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (ec != std::errc() || ptr != end || text.empty()) {
    return std::nullopt;
  }
  return value;
}

std::optional<bool> parse_bool(std::string_view text) {
  const std::string lower = lowercase(text);
  if (lower == "true" || lower == "yes" || lower == "on")
    return true;
  if (lower == "false" || lower == "no" || lower == "off")
    return false;
  return std::nullopt;
}

std::string format_double(double value) {
  std::array<char, 64> buffer{};
  const auto [ptr, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc()) {
    return "nan";  // unreachable for 64 chars; keeps the function total
  }
  return std::string(buffer.data(), ptr);
}

bool reads_as_non_string(std::string_view text) {
  const std::string lower = lowercase(text);
  if (lower.empty() || lower == "~" || lower == "null")
    return true;
  if (lower == "y" || lower == "n")
    return true;  // YAML 1.1 booleans some readers still accept
  return parse_bool(text).has_value() || parse_double(text).has_value();
}

}  // namespace fsi::common::config::detail
