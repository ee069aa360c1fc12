#pragma once
// Internal to the checkpoint area: the HDF5 operations a checkpoint needs beyond those the XDMF
// writer already has (io/hdf5_parallel.hpp: Handle, create_file, write_rows, flush, reused here):
// opening for collective reading, reading a block of rows, attributes, listing a group.
#include <hdf5.h>
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "../io/hdf5_parallel.hpp"

namespace fsi::common::hdf5 {

/// @brief Turns off HDF5's automatic error-stack printing while alive: the checkpoint code checks
/// every return value and raises its own errors naming the file, so HDF5's dump is only noise.
class QuietErrors {
 public:
  QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
  ~QuietErrors();

 private:
  H5E_auto2_t saved_function_ = nullptr;
  void* saved_data_ = nullptr;
};

/// @brief Open an existing file read-only for collective MPI-IO access; -1 on failure (the
/// caller reports collectively). @note Collective.
hid_t open_file_for_reading(MPI_Comm comm, const std::filesystem::path& path);

/// @brief Rows and columns of 2D dataset `name`, or std::nullopt when it is absent or not 2D.
std::optional<std::pair<std::int64_t, int>> dataset_shape(hid_t file, const std::string& name);

/// @brief Read rows [first_row, first_row + rows.size() / num_columns) of 2D dataset `name`
/// collectively (a rank with an empty span reads nothing). Throws on every rank on failure.
/// @note Collective.
void read_rows(MPI_Comm comm, hid_t file, const std::string& name, int num_columns,
               std::int64_t first_row, std::span<double> rows);
void read_rows(MPI_Comm comm, hid_t file, const std::string& name, int num_columns,
               std::int64_t first_row, std::span<std::int64_t> rows);

/// @brief Create 2D dataset `name` of 0 rows x num_columns (float64, or int64 when `integer`),
/// intermediate groups created. hdf5::write_rows cannot do this: HDF5 gives a dataset without
/// elements no file address, and a collective H5Dwrite to it fails even when nothing is selected.
/// @note Collective.
void create_empty_dataset(MPI_Comm comm, hid_t file, const std::string& name, int num_columns,
                          bool integer);

/// @brief Names of the links in group `group` (empty when it is absent), in name order.
std::vector<std::string> group_members(hid_t file, const std::string& group);

/// @brief Scalar attributes of `object` (a file or group id). The writers return false on
/// failure; the readers return std::nullopt when the attribute is absent or of another type.
bool write_attribute(hid_t object, const std::string& name, double value);
bool write_attribute(hid_t object, const std::string& name, std::int64_t value);
bool write_attribute(hid_t object, const std::string& name, const std::string& value);
std::optional<double> read_double_attribute(hid_t object, const std::string& name);
std::optional<std::int64_t> read_int_attribute(hid_t object, const std::string& name);
std::optional<std::string> read_string_attribute(hid_t object, const std::string& name);

}  // namespace fsi::common::hdf5
