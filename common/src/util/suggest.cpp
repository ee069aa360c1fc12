// "Did you mean" suggestions (suggest.hpp).
#include "fsi/common/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace fsi::common {
namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Full (|a|+1) x (|b|+1) table: keys and options are short, clarity beats the two-row trick.
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t substitution = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates) {
  const std::string needle = lowercase(word);
  const std::size_t threshold = 1 + needle.size() / 4;
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const std::string& candidate : candidates) {
    const std::string hay = lowercase(candidate);
    // A word of three or more characters that begins the candidate is an abbreviation of it
    // ("warn" -> "warning"): as close as one typo.
    const bool abbreviation = needle.size() >= 3 && hay.size() > needle.size() &&
                              hay.compare(0, needle.size(), needle) == 0;
    const std::size_t distance = abbreviation ? 1 : edit_distance(needle, hay);
    if (distance > threshold || distance >= needle.size()) {
      continue;
    }
    if (!best || distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  if (auto match = closest_match(word, candidates)) {
    return " (did you mean '" + *match + "'?)";
  }
  return "";
}

}  // namespace fsi::common
