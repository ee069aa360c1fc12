#include "fsi/common/qoi_writer.hpp"

#include <cerrno>
#include <cstring>
#include <set>

#include "fsi/common/atomic_file.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/write_failure.hpp"

namespace fsi::common {
namespace {

/// Message naming the first bad column, or empty.
std::string check_columns(const std::filesystem::path& file,
                          const std::vector<std::string>& columns) {
  if (columns.empty()) {
    return file.string() + ": a qoi.csv needs at least one column";
  }
  std::set<std::string> seen;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const std::string& name = columns[i];
    if (name.empty() || name.find_first_of(",\"\r\n") != std::string::npos) {
      return file.string() + ": column " + std::to_string(i) + " '" + name +
             "' must be non-empty and contain no comma, quote or line break";
    }
    if (!seen.insert(name).second) {
      return file.string() + ": column '" + name + "' is declared twice";
    }
  }
  return {};
}

}  // namespace

void QoiWriter::FileCloser::operator()(std::FILE* f) const {
  std::fclose(f);
}

QoiWriter::QoiWriter(MPI_Comm comm, std::filesystem::path file, std::vector<std::string> columns)
    : file_(std::move(file)), columns_(std::move(columns)) {
  std::string problem = check_columns(file_, columns_);
  if (problem.empty() && comm_rank(comm) == 0) {
    out_.reset(std::fopen(file_.c_str(), "w"));
    if (!out_) {
      problem = file_.string() + ": cannot create file (" + std::strerror(errno) + ")";
    } else {
      std::string header;
      for (std::size_t i = 0; i < columns_.size(); ++i) {
        header += (i > 0 ? "," : "") + columns_[i];
      }
      header += '\n';
      if (std::fputs(header.c_str(), out_.get()) < 0 || std::fflush(out_.get()) != 0) {
        problem = file_.string() + ": cannot write the header (" + std::strerror(errno) + ")";
      }
    }
  }
  collective_output_check(comm, problem.empty(), problem);
}

void QoiWriter::write_row(std::span<const double> values) {
  FSI_CHECK(values.size() == columns_.size(), file_.string() << ": row of " << values.size()
                                                             << " values, expected one per column ("
                                                             << columns_.size() << ")");
  if (!out_) {
    return;
  }
  std::string row;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) {
      row += ',';
    }
    row += format_double_exact(values[i]);
  }
  row += '\n';
  // Rank 0 alone writes this file: its failure is raised there alone (OutputFailed, error.hpp).
  if (std::fputs(row.c_str(), out_.get()) < 0 || std::fflush(out_.get()) != 0) {
    const std::string os = std::strerror(errno);
    throw OutputFailed(
        file_.string() + ": cannot write a row (" + write_failure_cause(file_, os) + ")", false);
  }
}

}  // namespace fsi::common
