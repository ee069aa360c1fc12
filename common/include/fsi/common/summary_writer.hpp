#pragma once
// summary.yaml: flat top-level "key: value" scalars describing a finished run (final QoIs, errors
// against the reference, step counts, timings, the config file used).
//
//   SummaryWriter summary;
//   summary.set("drag_max", 5.57953);          // doubles: shortest exact text
//   (format_double_exact) summary.set("steps", std::int64_t{8000}); summary.set("scene",
//   "dfg-2d-2");          // strings are double-quoted and escaped summary.write(comm, out_dir /
//   "summary.yaml");
//
// Keys keep the order of their first set(); setting a key again replaces its value in place.
// Doubles always read back as floats, in YAML 1.1 (PyYAML) and 1.2 readers alike: 1 is written
// "1.0", 1e+20 "1.0e+20", infinities ".inf"/"-.inf", NaN ".nan".
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fsi::common {

class SummaryWriter {
 public:
  /// @brief Set a key to a value. Keys match [A-Za-z_][A-Za-z0-9_.]*; throws fsi::common::Error
  /// naming the key otherwise.
  void set(std::string_view key, double value);
  void set(std::string_view key, std::int64_t value);
  void set(std::string_view key, int value) { set(key, static_cast<std::int64_t>(value)); }
  void set(std::string_view key, bool value);
  void set(std::string_view key, std::string_view value);
  /// Without this overload a string literal would convert to bool.
  void set(std::string_view key, const char* value) { set(key, std::string_view(value)); }

  /// @brief The YAML text (one "key: value" line per key).
  std::string text() const;

  /// @brief Rank 0 writes text() to file atomically (write_file_atomically); the outcome is
  /// broadcast so that a failure throws fsi::common::Error on every rank.
  /// @note Collective over comm.
  void write(MPI_Comm comm, const std::filesystem::path& file) const;

 private:
  void set_text(std::string_view key, std::string value_text);
  std::vector<std::pair<std::string, std::string>> entries_;  ///< key, value already as YAML text
};

}  // namespace fsi::common
