#pragma once
// "Did you mean" suggestions for unknown config keys, command-line options and choices (the config
// layer and the command line name a near miss the same way).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fsi::common {

/// Optimal-string-alignment distance: insertions, deletions, substitutions and swaps of two
/// adjacent characters each cost 1 ("tme" -> "time": 1, "outptu" -> "output": 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to `word` (compared case-insensitively) if it is close enough to be a
/// plausible typo: distance <= 1 + |word|/4 and below |word|, or `word` (3+ characters) begins the
/// candidate. Ties go to the first candidate.
std::optional<std::string> closest_match(std::string_view word,
                                         const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" or "".
std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace fsi::common
