#include "hdf5_checkpoint.hpp"

#include <array>
#include <type_traits>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"

namespace fsi::common::hdf5 {
namespace {

template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>) {
    return H5T_NATIVE_DOUBLE;
  } else {
    static_assert(std::is_same_v<T, std::int64_t>);
    return H5T_NATIVE_INT64;
  }
}

template <class T>
void read_rows_impl(MPI_Comm comm, hid_t file, const std::string& name, int num_columns,
                    std::int64_t first_row, std::span<T> rows) {
  const Handle dataset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  collective_check(comm, dataset.valid(), "HDF5: cannot open dataset " + name);
  const Handle file_space(H5Dget_space(dataset.get()), H5Sclose);
  const Handle memory_space =
      select_rows(file_space.get(), first_row, static_cast<std::int64_t>(rows.size()) / num_columns,
                  num_columns);
  const Handle transfer = collective_transfer();
  T dummy{};  // HDF5 wants a valid pointer even when this rank reads nothing
  const herr_t status =
      H5Dread(dataset.get(), native_type<T>(), memory_space.get(), file_space.get(), transfer.get(),
              rows.empty() ? &dummy : rows.data());
  collective_check(comm, status >= 0, "HDF5: cannot read dataset " + name);
}

template <class T>
bool write_scalar_attribute(hid_t object, const std::string& name, const T& value, hid_t file_type,
                            hid_t memory_type) {
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const Handle attribute(
      H5Acreate2(object, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  return attribute.valid() && H5Awrite(attribute.get(), memory_type, &value) >= 0;
}

/// The attribute, open, when it exists and its type is of class `type_class`; else invalid.
hid_t open_attribute_of_class(hid_t object, const std::string& name, H5T_class_t type_class) {
  if (H5Aexists(object, name.c_str()) <= 0) {
    return -1;
  }
  const hid_t attribute = H5Aopen(object, name.c_str(), H5P_DEFAULT);
  if (attribute < 0) {
    return -1;
  }
  const Handle type(H5Aget_type(attribute), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != type_class) {
    H5Aclose(attribute);
    return -1;
  }
  return attribute;
}

template <class T>
std::optional<T> read_scalar_attribute(hid_t object, const std::string& name,
                                       H5T_class_t type_class) {
  const Handle attribute(open_attribute_of_class(object, name, type_class), H5Aclose);
  T value{};
  if (!attribute.valid() || H5Aread(attribute.get(), native_type<T>(), &value) < 0) {
    return std::nullopt;
  }
  return value;
}

herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

}  // namespace

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &saved_function_, &saved_data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() {
  H5Eset_auto2(H5E_DEFAULT, saved_function_, saved_data_);
}

hid_t open_file_for_reading(MPI_Comm comm, const std::filesystem::path& path) {
  const Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_mpio(access.get(), comm, MPI_INFO_NULL);
  return H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.get());
}

std::optional<std::pair<std::int64_t, int>> dataset_shape(hid_t file, const std::string& name) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) {
    return std::nullopt;
  }
  const Handle dataset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!dataset.valid()) {
    return std::nullopt;
  }
  const Handle space(H5Dget_space(dataset.get()), H5Sclose);
  std::array<hsize_t, 2> dims{0, 0};
  if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) != 2 ||
      H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr) != 2) {
    return std::nullopt;
  }
  return std::pair{static_cast<std::int64_t>(dims[0]), static_cast<int>(dims[1])};
}

void read_rows(MPI_Comm comm, hid_t file, const std::string& name, int num_columns,
               std::int64_t first_row, std::span<double> rows) {
  read_rows_impl(comm, file, name, num_columns, first_row, rows);
}

void read_rows(MPI_Comm comm, hid_t file, const std::string& name, int num_columns,
               std::int64_t first_row, std::span<std::int64_t> rows) {
  read_rows_impl(comm, file, name, num_columns, first_row, rows);
}

void create_empty_dataset(MPI_Comm comm, hid_t file, const std::string& name, int num_columns,
                          bool integer) {
  const std::array<hsize_t, 2> dims{0, static_cast<hsize_t>(num_columns)};
  const Handle space(H5Screate_simple(2, dims.data(), nullptr), H5Sclose);
  const Handle link_props(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(link_props.get(), 1);
  const Handle dataset(H5Dcreate2(file, name.c_str(), integer ? H5T_STD_I64LE : H5T_IEEE_F64LE,
                                  space.get(), link_props.get(), H5P_DEFAULT, H5P_DEFAULT),
                       H5Dclose);
  collective_output_check(comm, dataset.valid(), "HDF5: cannot create dataset " + name);
}

std::vector<std::string> group_members(hid_t file, const std::string& group) {
  std::vector<std::string> names;
  if (H5Lexists(file, group.c_str(), H5P_DEFAULT) <= 0) {
    return names;
  }
  const Handle id(H5Gopen2(file, group.c_str(), H5P_DEFAULT), H5Gclose);
  if (id.valid()) {
    hsize_t position = 0;
    H5Literate(id.get(), H5_INDEX_NAME, H5_ITER_INC, &position, collect_name, &names);
  }
  return names;
}

bool write_attribute(hid_t object, const std::string& name, double value) {
  return write_scalar_attribute(object, name, value, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}

bool write_attribute(hid_t object, const std::string& name, std::int64_t value) {
  return write_scalar_attribute(object, name, value, H5T_STD_I64LE, H5T_NATIVE_INT64);
}

bool write_attribute(hid_t object, const std::string& name, const std::string& value) {
  // Fixed-length, NUL-padded; an empty string is stored as one NUL (HDF5 refuses size 0).
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const Handle attribute(
      H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  const std::string stored = value.empty() ? std::string(1, '\0') : value;
  return attribute.valid() && H5Awrite(attribute.get(), type.get(), stored.data()) >= 0;
}

std::optional<double> read_double_attribute(hid_t object, const std::string& name) {
  return read_scalar_attribute<double>(object, name, H5T_FLOAT);
}

std::optional<std::int64_t> read_int_attribute(hid_t object, const std::string& name) {
  return read_scalar_attribute<std::int64_t>(object, name, H5T_INTEGER);
}

std::optional<std::string> read_string_attribute(hid_t object, const std::string& name) {
  const Handle attribute(open_attribute_of_class(object, name, H5T_STRING), H5Aclose);
  if (!attribute.valid()) {
    return std::nullopt;
  }
  const Handle type(H5Aget_type(attribute.get()), H5Tclose);
  if (H5Tis_variable_str(type.get()) != 0) {
    return std::nullopt;  // only the fixed-length strings written above are read
  }
  std::string value(H5Tget_size(type.get()), '\0');
  if (H5Aread(attribute.get(), type.get(), value.data()) < 0) {
    return std::nullopt;
  }
  value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
  return value;
}

}  // namespace fsi::common::hdf5
