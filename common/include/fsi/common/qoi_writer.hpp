#pragma once
// qoi.csv: one row per output time of quantities of interest (drag, lift, flow rate, ...).
//
//   QoiWriter qoi(comm, out_dir / "qoi.csv", {"time", "drag", "lift"});
//   qoi.write_row({t, drag, lift});            // values already reduced over ranks
//
// Rank 0 writes; the other ranks' write_row calls only check the row size. Each row is flushed so
// that a crashed or still-running job leaves a readable file. Numbers are written with the shortest
// text that reads back to the same double (format_double_exact), so no precision is lost.
#include <mpi.h>

#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace fsi::common {

class QoiWriter {
 public:
  /// @brief Create (truncate) the file on rank 0 and write the header row.
  ///
  /// Column names must be non-empty, unique, and free of commas, quotes and line breaks; throws
  /// fsi::common::Error on every rank naming the file and the bad column, or when rank 0 cannot
  /// open the file. @note Collective over comm.
  QoiWriter(MPI_Comm comm, std::filesystem::path file, std::vector<std::string> columns);

  /// @brief Append one row (one value per column, in declaration order) and flush it.
  /// Not collective. Throws fsi::common::Error when the size differs from the column count, or on
  /// rank 0 when the write fails. Non-finite values are written as "nan"/"inf"/"-inf".
  void write_row(std::span<const double> values);
  void write_row(std::initializer_list<double> values) {
    write_row(std::span<const double>(values.begin(), values.size()));
  }

  const std::vector<std::string>& columns() const { return columns_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const;
  };
  std::filesystem::path file_;
  std::vector<std::string> columns_;
  std::unique_ptr<std::FILE, FileCloser> out_;  ///< open on rank 0 only
};

}  // namespace fsi::common
