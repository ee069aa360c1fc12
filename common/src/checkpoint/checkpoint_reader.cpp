// CheckpointReader: a complete checkpoint read back into any rank count's local numbering.
#include <algorithm>
#include <exception>
#include <sstream>

#include "checkpoint_names.hpp"
#include "fsi/common/checkpoint.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "hdf5_checkpoint.hpp"
#include "row_fetch.hpp"

namespace fsi::common {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) {
    out += (out.empty() ? "" : ", ") + name;
  }
  return out.empty() ? "none" : out;
}

}  // namespace

CheckpointReader::CheckpointReader(MPI_Comm comm, const std::filesystem::path& path,
                                   std::string_view expected_program)
    : comm_(comm), path_(path), uncaught_at_construction_(std::uncaught_exceptions()) {
  std::error_code ec;
  collective_check(comm_, std::filesystem::is_regular_file(path_, ec),
                   path_.string() + ": no such checkpoint file");
  const hdf5::QuietErrors quiet;
  file_ = hdf5::open_file_for_reading(comm_, path_);
  collective_check(comm_, file_ >= 0,
                   path_.string() + ": not a readable HDF5 file (truncated, or not a checkpoint)");

  std::ostringstream problem;
  const auto format = hdf5::read_int_attribute(file_, "fsi_checkpoint_format");
  const auto program = hdf5::read_string_attribute(file_, "program");
  const auto step = hdf5::read_int_attribute(file_, "step");
  const auto time = hdf5::read_double_attribute(file_, "time");
  if (!format) {
    problem << path_.string() << ": not a complete checkpoint (no fsi_checkpoint_format attribute)";
  } else if (*format != kCheckpointFormatVersion) {
    problem << path_.string() << ": checkpoint format version " << *format
            << ", this build reads version " << kCheckpointFormatVersion;
  } else if (!program || !step || !time) {
    problem << path_.string() << ": checkpoint lacks its program, step or time attribute";
  } else if (*program != expected_program) {
    problem << path_.string() << ": checkpoint written by program '" << *program << "', expected '"
            << expected_program << "' (restart each program from its own)";
  }
  if (!problem.str().empty()) {
    H5Fclose(file_);  // every rank reads the same file, so every rank takes this branch
    file_ = -1;
    collective_check(comm_, false, problem.str());
  }
  identity_.program = *program;
  identity_.config_hash = hdf5::read_string_attribute(file_, "config_hash").value_or("");
  identity_.protocol_version = hdf5::read_string_attribute(file_, "protocol_version").value_or("");
  step_ = *step;
  time_ = *time;
  array_names_ = hdf5::group_members(file_, "/arrays");
}

CheckpointReader::~CheckpointReader() {
  // H5Fclose ends in MPI_File_close, a collective: skipped while unwinding, when the other ranks
  // may be elsewhere (the process is about to report an error and end anyway).
  if (file_ >= 0 && std::uncaught_exceptions() <= uncaught_at_construction_) {
    H5Fclose(file_);
  }
}

bool CheckpointReader::has_array(std::string_view name) const {
  return std::find(array_names_.begin(), array_names_.end(), name) != array_names_.end();
}

template <class T>
void CheckpointReader::read_array(std::string_view name, const CheckpointLayout& layout,
                                  std::span<T> values, int components) const {
  const std::string dataset = checkpoint_names::array_path(name);
  const auto shape = has_array(name) ? hdf5::dataset_shape(file_, dataset) : std::nullopt;
  // Unpacked once (GCC's -Wmaybe-uninitialized misreads repeated access to the optional pair).
  const std::int64_t rows = shape ? shape->first : -1;
  const int columns = shape ? shape->second : -1;
  std::ostringstream problem;
  if (!shape) {
    problem << path_.string() << ": checkpoint has no array '" << name
            << "' (it has: " << join(array_names_) << ")";
  } else if (rows != layout.num_global) {
    problem << path_.string() << ": array '" << name << "' has " << rows << " rows, this run has "
            << layout.num_global << " (a checkpoint of another mesh or resolution?)";
  } else if (columns != components) {
    problem << path_.string() << ": array '" << name << "' has " << columns
            << " components, expected " << components;
  } else if (values.size() != layout.local_global.size() * static_cast<std::size_t>(components)) {
    problem << path_.string() << ": array '" << name << "': room for " << values.size()
            << " values, the layout has " << layout.local_global.size() << " local entries x "
            << components;
  }
  collective_check(comm_, problem.str().empty(), problem.str());
  if (layout.num_global == 0) {
    return;  // nothing to read (and HDF5 refuses to read a dataset without elements)
  }
  const int size = comm_size(comm_);
  const int rank = comm_rank(comm_);
  const std::int64_t begin = balanced_block_begin(layout.num_global, rank, size);
  const std::int64_t end = balanced_block_begin(layout.num_global, rank + 1, size);
  std::vector<T> block(static_cast<std::size_t>(end - begin) * components);
  {
    const hdf5::QuietErrors quiet;
    hdf5::read_rows(comm_, file_, dataset, components, begin, std::span<T>(block));
  }
  fetch_rows(comm_, layout.num_global, components, std::span<const T>(block), layout.local_global,
             values);
}

void CheckpointReader::read(std::string_view name, const CheckpointLayout& layout,
                            std::span<double> values, int components) const {
  read_array(name, layout, values, components);
}

void CheckpointReader::read(std::string_view name, const CheckpointLayout& layout,
                            std::span<std::int64_t> values, int components) const {
  read_array(name, layout, values, components);
}

double CheckpointReader::scalar_double(std::string_view name) const {
  const hdf5::QuietErrors quiet;
  const hdf5::Handle group(H5Gopen2(file_, "/scalars", H5P_DEFAULT), H5Gclose);
  const auto value =
      group.valid() ? hdf5::read_double_attribute(group.get(), std::string(name)) : std::nullopt;
  FSI_CHECK(value, path_.string() << ": checkpoint has no floating-point scalar '" << name << "'");
  return *value;
}

std::int64_t CheckpointReader::scalar_int(std::string_view name) const {
  const hdf5::QuietErrors quiet;
  const hdf5::Handle group(H5Gopen2(file_, "/scalars", H5P_DEFAULT), H5Gclose);
  const auto value =
      group.valid() ? hdf5::read_int_attribute(group.get(), std::string(name)) : std::nullopt;
  FSI_CHECK(value, path_.string() << ": checkpoint has no integer scalar '" << name << "'");
  return *value;
}

std::string CheckpointReader::text(std::string_view name) const {
  const hdf5::QuietErrors quiet;
  const hdf5::Handle group(H5Gopen2(file_, "/strings", H5P_DEFAULT), H5Gclose);
  const auto value =
      group.valid() ? hdf5::read_string_attribute(group.get(), std::string(name)) : std::nullopt;
  FSI_CHECK(value, path_.string() << ": checkpoint has no string '" << name << "'");
  return *value;
}

void CheckpointReader::require_int(std::string_view name, std::int64_t expected,
                                   std::string_view what) const {
  const std::int64_t stored = scalar_int(name);
  FSI_CHECK(stored == expected, path_.string() << ": checkpoint has " << what << " = " << stored
                                               << ", this run has " << expected
                                               << " (restart needs the same " << what << ")");
}

}  // namespace fsi::common
