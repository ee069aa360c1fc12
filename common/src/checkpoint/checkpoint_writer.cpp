// CheckpointWriter: arrays written collectively into "<path>.tmp" while the run goes on; the
// attributes, the fsync and the rename happen at commit() (see checkpoint.hpp for the layout).
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <sstream>
#include <type_traits>

#include "checkpoint_names.hpp"
#include "fsi/common/block_redistribution.hpp"
#include "fsi/common/checkpoint.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "hdf5_checkpoint.hpp"

namespace fsi::common {
namespace {

static_assert(std::is_same_v<hid_t, std::int64_t>, "the writer stores the HDF5 file id as int64");

std::filesystem::path tmp_path_of(const std::filesystem::path& path) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  return tmp;
}

/// fsync a file or a directory by path: "" on success, else the reason.
std::string sync_path(const std::filesystem::path& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) {
    return path.string() + ": cannot open for fsync (" + std::strerror(errno) + ")";
  }
  const bool ok = ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  return ok ? "" : path.string() + ": fsync failed (" + std::strerror(error) + ")";
}

}  // namespace

CheckpointWriter::CheckpointWriter(MPI_Comm comm, std::filesystem::path path,
                                   CheckpointIdentity identity, std::int64_t step, double time)
    : comm_(comm),
      path_(std::move(path)),
      tmp_path_(tmp_path_of(path_)),
      identity_(std::move(identity)),
      step_(step),
      time_(time),
      uncaught_at_construction_(std::uncaught_exceptions()) {
  collective_check(comm_, !identity_.program.empty(),
                   path_.string() + ": a checkpoint needs the name of the program writing it");
  file_ = hdf5::create_file(comm_, tmp_path_);
}

CheckpointWriter::CheckpointWriter(CheckpointWriter&& other) noexcept
    : comm_(other.comm_),
      path_(std::move(other.path_)),
      tmp_path_(std::move(other.tmp_path_)),
      identity_(std::move(other.identity_)),
      step_(other.step_),
      time_(other.time_),
      file_(other.file_),
      array_names_(std::move(other.array_names_)),
      double_scalars_(std::move(other.double_scalars_)),
      int_scalars_(std::move(other.int_scalars_)),
      strings_(std::move(other.strings_)),
      uncaught_at_construction_(other.uncaught_at_construction_) {
  other.file_ = -1;
}

CheckpointWriter::~CheckpointWriter() {
  // Closing is collective; while unwinding, other ranks may not be here: leave the .tmp, which
  // every reader ignores and the next CheckpointSeries removes.
  if (file_ < 0 || std::uncaught_exceptions() > uncaught_at_construction_) {
    return;
  }
  H5Fclose(file_);
  if (comm_rank(comm_) == 0) {
    std::error_code ignored;
    std::filesystem::remove(tmp_path_, ignored);
  }
}

template <class T>
void CheckpointWriter::write_array(std::string_view name, const CheckpointLayout& layout,
                                   std::span<const T> values, int components) {
  std::ostringstream problem;
  const std::size_t needed = layout.owned_global.size() * static_cast<std::size_t>(components);
  if (file_ < 0) {
    problem << path_.string() << ": array '" << name << "' written after commit()";
  } else if (!checkpoint_names::is_plain(name)) {
    problem << path_.string() << ": array name '" << name
            << "' must be letters, digits, '_', '-', '.'";
  } else if (std::find(array_names_.begin(), array_names_.end(), name) != array_names_.end()) {
    problem << path_.string() << ": array '" << name << "' written twice";
  } else if (components < 1 || values.size() < needed) {
    problem << path_.string() << ": array '" << name << "': " << values.size() << " values for "
            << layout.owned_global.size() << " owned entries x " << components << " components";
  }
  collective_check(comm_, problem.str().empty(), problem.str());
  if (layout.num_global == 0) {
    hdf5::create_empty_dataset(comm_, file_, checkpoint_names::array_path(name), components,
                               std::is_same_v<T, std::int64_t>);
    array_names_.emplace_back(name);
    return;
  }
  const BlockRedistribution blocks(comm_, layout.owned_global, layout.num_global,
                                   BlockLayout::balanced);
  std::vector<T> block(static_cast<std::size_t>(blocks.num_block_entries()) * components);
  blocks.to_blocks(values, components, std::span<T>(block));
  hdf5::write_rows(comm_, file_, checkpoint_names::array_path(name), layout.num_global, components,
                   blocks.block_begin(), std::span<const T>(block));
  array_names_.emplace_back(name);
}

void CheckpointWriter::write(std::string_view name, const CheckpointLayout& layout,
                             std::span<const double> values, int components) {
  write_array(name, layout, values, components);
}

void CheckpointWriter::write(std::string_view name, const CheckpointLayout& layout,
                             std::span<const std::int64_t> values, int components) {
  write_array(name, layout, values, components);
}

void CheckpointWriter::set_scalar(std::string_view name, double value) {
  double_scalars_.insert_or_assign(std::string(name), value);
}

void CheckpointWriter::set_scalar(std::string_view name, std::int64_t value) {
  int_scalars_.insert_or_assign(std::string(name), value);
}

void CheckpointWriter::set_string(std::string_view name, std::string_view value) {
  strings_.insert_or_assign(std::string(name), std::string(value));
}

void CheckpointWriter::write_attributes() {
  // Rank 0 alone, on the closed file reopened serially: attributes then need no collective
  // metadata writes, and the format attribute written last marks a fully written file.
  const hdf5::QuietErrors quiet;
  const hdf5::Handle file(H5Fopen(tmp_path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
  FSI_CHECK(file.valid(), tmp_path_.string() << ": cannot reopen the checkpoint to finish it");
  bool ok = hdf5::write_attribute(file.get(), "program", identity_.program) &&
            hdf5::write_attribute(file.get(), "config_hash", identity_.config_hash) &&
            hdf5::write_attribute(file.get(), "protocol_version", identity_.protocol_version) &&
            hdf5::write_attribute(file.get(), "step", step_) &&
            hdf5::write_attribute(file.get(), "time", time_);
  const hdf5::Handle scalars(
      H5Gcreate2(file.get(), "/scalars", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  const hdf5::Handle strings(
      H5Gcreate2(file.get(), "/strings", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  ok = ok && scalars.valid() && strings.valid();
  for (const auto& [name, value] : double_scalars_) {
    ok = ok && hdf5::write_attribute(scalars.get(), name, value);
  }
  for (const auto& [name, value] : int_scalars_) {
    // A name set both as double and as int64 cannot be stored twice in one group.
    ok = ok && !double_scalars_.contains(name) && hdf5::write_attribute(scalars.get(), name, value);
  }
  for (const auto& [name, value] : strings_) {
    ok = ok && hdf5::write_attribute(strings.get(), name, value);
  }
  ok = ok && hdf5::write_attribute(file.get(), "fsi_checkpoint_format", kCheckpointFormatVersion);
  FSI_CHECK(ok, tmp_path_.string() << ": cannot write the checkpoint's attributes (a scalar name "
                                   << "used twice, or the disk is full)");
}

const std::filesystem::path& CheckpointWriter::commit() {
  collective_check(comm_, file_ >= 0, path_.string() + ": checkpoint committed twice");
  const herr_t closed = H5Fclose(file_);
  file_ = -1;
  collective_output_check(comm_, closed >= 0,
                          tmp_path_.string() + ": closing the checkpoint failed");
  std::string problem;
  if (comm_rank(comm_) == 0) {
    try {
      write_attributes();
      problem = sync_path(tmp_path_, false);
      if (problem.empty()) {
        std::error_code ec;
        std::filesystem::rename(tmp_path_, path_, ec);
        problem = ec ? tmp_path_.string() + ": cannot rename to " + path_.string() + " (" +
                           ec.message() + ")"
                     : sync_path(path_.parent_path().empty() ? "." : path_.parent_path(), true);
      }
    } catch (const Error& e) {
      problem = e.what();
    }
  }
  collective_output_check(comm_, problem.empty(), problem);
  return path_;
}

}  // namespace fsi::common
