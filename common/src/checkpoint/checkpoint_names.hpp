#pragma once
// Internal to the checkpoint area: the names that become file and HDF5 link names.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace fsi::common::checkpoint_names {

/// @brief Letters, digits, '_', '-', '.' only, and not "." or "..": safe as a file or link name.
bool is_plain(std::string_view name);

/// @brief "<prefix>_<step, at least 8 digits>.h5".
std::string file_name(std::string_view prefix, std::int64_t step);

/// @brief The step of a complete checkpoint's file name "<prefix>_<digits>.h5", or std::nullopt
/// for anything else (another prefix, a ".h5.tmp", a name with a non-digit step).
std::optional<std::int64_t> step_of(std::string_view file_name, std::string_view prefix);

/// @brief HDF5 path of array `name`: "/arrays/<name>".
std::string array_path(std::string_view name);

}  // namespace fsi::common::checkpoint_names
