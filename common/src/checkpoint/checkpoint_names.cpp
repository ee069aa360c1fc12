#include "checkpoint_names.hpp"

#include <charconv>
#include <cstdio>

namespace fsi::common::checkpoint_names {

bool is_plain(std::string_view name) {
  if (name.empty() || name == "." || name == "..") {
    return false;
  }
  for (const char c : name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) {
      return false;
    }
  }
  return true;
}

std::string file_name(std::string_view prefix, std::int64_t step) {
  char digits[32];
  std::snprintf(digits, sizeof(digits), "%08lld", static_cast<long long>(step));
  return std::string(prefix) + "_" + digits + ".h5";
}

std::optional<std::int64_t> step_of(std::string_view file_name, std::string_view prefix) {
  constexpr std::string_view suffix = ".h5";
  if (file_name.size() <= prefix.size() + 1 + suffix.size() || !file_name.starts_with(prefix) ||
      file_name[prefix.size()] != '_' || !file_name.ends_with(suffix)) {
    return std::nullopt;
  }
  const std::string_view digits =
      file_name.substr(prefix.size() + 1, file_name.size() - prefix.size() - 1 - suffix.size());
  std::int64_t step = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), step);
  if (ec != std::errc() || end != digits.data() + digits.size() || step < 0 ||
      digits.find_first_not_of("0123456789") != std::string_view::npos) {
    return std::nullopt;
  }
  return step;
}

std::string array_path(std::string_view name) {
  return "/arrays/" + std::string(name);
}

}  // namespace fsi::common::checkpoint_names
