#pragma once
// A time-series CSV read back: the qoi.csv files the programs write (common's QoiWriter), and
// stored references. The one reader of these files; solid-qoi.csv, the solid's series of a coupled
// run, is read through solid_series.hpp, which names its columns.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace fsi::postprocess {

/// @brief A qoi.csv read back: a header row of names and one row of numbers per sample.
struct QoiTable {
  std::filesystem::path file;
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  ///< columns[j][i]: column j at row i

  /// Column by name; throws fsi::common::Error naming the file and the columns it has.
  const std::vector<double>& column(const std::string& name) const;
  bool has(const std::string& name) const;
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
};

/// @brief Read a CSV written by common's QoiWriter (header row, then numbers; "nan"/"inf"
/// accepted; lines starting with '#' are comments, e.g. in stored references). Throws
/// fsi::common::Error naming file:line for a missing file, a row of the wrong length or a field
/// that is not a number.
QoiTable read_qoi_table(const std::filesystem::path& file);

/// @brief y sampled at t, interpolated linearly onto `at` (values outside [t.front(), t.back()]
/// take the end value). t strictly increasing.
std::vector<double> resample(std::span<const double> t, std::span<const double> y,
                             std::span<const double> at);

}  // namespace fsi::postprocess
