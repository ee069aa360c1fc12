#pragma once
// Replacing a small text file atomically: readers see the old content or the new one, never a
// half-written file, even when the program crashes mid-write.
#include <filesystem>
#include <string>
#include <string_view>

namespace fsi::common {

/// @brief Write content to "<path>.tmp", flush it to disk (fsync), then rename it over path.
/// Throws fsi::common::Error naming the file and the system error when any step fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// @brief Shortest decimal text that reads back as exactly the same double ("0.1", "1e-300",
/// "inf", "-inf", "nan"), via std::to_chars.
std::string format_double_exact(double value);

}  // namespace fsi::common
