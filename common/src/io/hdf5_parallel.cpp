#include "hdf5_parallel.hpp"

#include <array>
#include <cerrno>
#include <cstring>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/write_failure.hpp"

namespace fsi::common::hdf5 {
namespace {

/// The operating system's word on the last failed call ("File too large") when it is still
/// there; "" otherwise (MPI-IO rarely leaves it).
std::string os_error() {
  const int code = errno;
  return code == 0 ? std::string() : std::strerror(code);
}

/// The file an HDF5 object belongs to, for messages.
std::string file_name(hid_t object) {
  const ssize_t length = H5Fget_name(object, nullptr, 0);
  if (length <= 0)
    return "(unnamed HDF5 file)";
  std::string name(static_cast<std::size_t>(length) + 1, '\0');
  H5Fget_name(object, name.data(), name.size());
  name.resize(static_cast<std::size_t>(length));
  return name;
}

/// Throw OutputFailed on every rank when a write failed on any rank: the output cannot be kept
/// (OutputFailed in error.hpp), with the file, what failed and why.
void check(MPI_Comm comm, bool ok, const std::string& what) {
  collective_output_check(comm, ok, what);
}

template <class T>
void write_rows_impl(MPI_Comm comm, hid_t file, const std::string& name, std::int64_t num_rows,
                     int num_columns, std::int64_t first_row, std::span<const T> rows,
                     hid_t file_type, hid_t memory_type) {
  const std::array<hsize_t, 2> dims{static_cast<hsize_t>(num_rows),
                                    static_cast<hsize_t>(num_columns)};
  const Handle file_space(H5Screate_simple(2, dims.data(), nullptr), H5Sclose);
  const Handle link_props(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(link_props.get(), 1);
  errno = 0;
  const Handle dataset(H5Dcreate2(file, name.c_str(), file_type, file_space.get(), link_props.get(),
                                  H5P_DEFAULT, H5P_DEFAULT),
                       H5Dclose);
  check(comm, dataset.valid(),
        dataset.valid() ? std::string()
                        : file_name(file) + ": HDF5 cannot create dataset " + name + " (" +
                              write_failure_cause(file_name(file), os_error()) + ")");

  const Handle memory_space =
      select_rows(file_space.get(), first_row, static_cast<std::int64_t>(rows.size()) / num_columns,
                  num_columns);
  const Handle transfer = collective_transfer();
  const T dummy{};  // HDF5 wants a valid pointer even when this rank writes nothing
  errno = 0;
  const herr_t status = H5Dwrite(dataset.get(), memory_type, memory_space.get(), file_space.get(),
                                 transfer.get(), rows.empty() ? &dummy : rows.data());
  check(comm, status >= 0,
        status >= 0 ? std::string()
                    : file_name(file) + ": HDF5 cannot write dataset " + name + " (" +
                          write_failure_cause(file_name(file), os_error()) + ")");
}

}  // namespace

Handle select_rows(hid_t file_space, std::int64_t first_row, std::int64_t num_local_rows,
                   int num_columns) {
  const std::array<hsize_t, 2> local_dims{static_cast<hsize_t>(num_local_rows),
                                          static_cast<hsize_t>(num_columns)};
  Handle memory_space(H5Screate_simple(2, local_dims.data(), nullptr), H5Sclose);
  if (num_local_rows == 0) {
    H5Sselect_none(file_space);
    H5Sselect_none(memory_space.get());
  } else {
    const std::array<hsize_t, 2> start{static_cast<hsize_t>(first_row), 0};
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, local_dims.data(),
                        nullptr);
  }
  return memory_space;
}

Handle collective_transfer() {
  Handle transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE);
  return transfer;
}

hid_t create_file(MPI_Comm comm, const std::filesystem::path& path) {
  const Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_mpio(access.get(), comm, MPI_INFO_NULL);
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get());
  if (!all_ranks_true(comm, file >= 0)) {
    if (file >= 0) {
      H5Fclose(file);
    }
    check(comm, false, path.string() + ": cannot create the HDF5 file");
  }
  return file;
}

void write_rows(MPI_Comm comm, hid_t file, const std::string& name, std::int64_t num_rows,
                int num_columns, std::int64_t first_row, std::span<const double> rows) {
  write_rows_impl(comm, file, name, num_rows, num_columns, first_row, rows, H5T_IEEE_F64LE,
                  H5T_NATIVE_DOUBLE);
}

void write_rows(MPI_Comm comm, hid_t file, const std::string& name, std::int64_t num_rows,
                int num_columns, std::int64_t first_row, std::span<const std::int64_t> rows) {
  write_rows_impl(comm, file, name, num_rows, num_columns, first_row, rows, H5T_STD_I64LE,
                  H5T_NATIVE_INT64);
}

void flush(MPI_Comm comm, hid_t file, const std::filesystem::path& path) {
  errno = 0;
  const bool flushed = H5Fflush(file, H5F_SCOPE_GLOBAL) >= 0;
  check(comm, flushed,
        flushed ? std::string()
                : path.string() + ": HDF5 flush failed (" + write_failure_cause(path, os_error()) +
                      ")");
}

}  // namespace fsi::common::hdf5
