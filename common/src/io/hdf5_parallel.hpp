#pragma once
// Internal to the io area: the few parallel-HDF5 operations the XDMF writer needs, with RAII
// handles and errors turned into fsi::common::Error on every rank. hsize_t appears only here and in
// the .cpp.
#include <hdf5.h>
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace fsi::common::hdf5 {

/// @brief Owns an HDF5 identifier and closes it with the matching H5*close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) {
      closer_(id_);
    }
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  Closer closer_;
};

/// @brief Select this rank's contiguous rows [first_row, first_row + num_local_rows) of a
/// num_columns-wide 2D dataset in `file_space`, and return the matching memory space
/// (num_local_rows x num_columns). A rank without rows selects nothing in either space, as a
/// collective read or write needs every rank to take part.
Handle select_rows(hid_t file_space, std::int64_t first_row, std::int64_t num_local_rows,
                   int num_columns);

/// @brief A dataset transfer property list for collective MPI-IO.
Handle collective_transfer();

/// @brief Create (truncate) a file for collective MPI-IO access on comm. Throws on every rank when
/// creation fails. @note Collective.
hid_t create_file(MPI_Comm comm, const std::filesystem::path& path);

/// @brief Create dataset `name` (intermediate groups created) of num_rows x num_columns and write
/// this rank's contiguous rows [first_row, first_row + rows.size() / num_columns) collectively.
/// An empty `rows` writes nothing from this rank. @note Collective.
void write_rows(MPI_Comm comm, hid_t file, const std::string& name, std::int64_t num_rows,
                int num_columns, std::int64_t first_row, std::span<const double> rows);
void write_rows(MPI_Comm comm, hid_t file, const std::string& name, std::int64_t num_rows,
                int num_columns, std::int64_t first_row, std::span<const std::int64_t> rows);

/// @brief Flush every rank's data and the metadata to disk (H5Fflush, global scope). @note
/// Collective.
void flush(MPI_Comm comm, hid_t file, const std::filesystem::path& path);

}  // namespace fsi::common::hdf5
