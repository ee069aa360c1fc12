#pragma once
// Helpers for the I/O tests: a per-test output directory, serial HDF5 reads, XDMF parsing.
#include <hdf5.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xpath.h>
#include <mpi.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "fsi/common/mpi_utils.hpp"

namespace fsi::test {

/// <FSI_BINARY_DIR or cwd>/tests/io_output/np<ranks>/<name>, emptied (rank 0) before the test.
/// The rank count is in the name so that np1/np2/np3 runs of ctest -j never share files.
inline std::filesystem::path fresh_output_dir(const std::string& name) {
  const char* binary = std::getenv("FSI_BINARY_DIR");
  const std::filesystem::path root =
      binary != nullptr ? std::filesystem::path(binary) / "tests" : std::filesystem::current_path();
  const auto dir =
      root / "io_output" / ("np" + std::to_string(common::comm_size(MPI_COMM_WORLD))) / name;
  if (common::comm_rank(MPI_COMM_WORLD) == 0) {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  return dir;
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// A dataset read serially: its dimensions and its values converted to T.
template <class T>
struct Dataset {
  std::vector<hsize_t> dims;
  std::vector<T> values;
};

template <class T>
Dataset<T> read_dataset(const std::filesystem::path& file, const std::string& name) {
  Dataset<T> result;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) {
    return result;
  }
  // Walk the path link by link: H5Lexists on a path whose parent is missing is an error.
  bool exists = true;
  for (std::size_t slash = name.find('/', 1); exists; slash = name.find('/', slash + 1)) {
    const std::string prefix = name.substr(0, slash);
    exists = H5Lexists(f, prefix.c_str(), H5P_DEFAULT) > 0;
    if (slash == std::string::npos) {
      break;
    }
  }
  if (exists) {
    const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    result.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, result.dims.data(), nullptr);
    hsize_t total = 1;
    for (const hsize_t n : result.dims) {
      total *= n;
    }
    result.values.resize(total);
    const hid_t type = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64;
    H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, result.values.data());
    H5Sclose(space);
    H5Dclose(d);
  }
  H5Fclose(f);
  return result;
}

/// One <DataItem> of an XDMF file: its Dimensions attribute and its "file.h5:/path" text.
struct DataItem {
  std::string dimensions;
  std::string file;
  std::string dataset;
};

/// The parsed facts of an XDMF file the tests check. well_formed is false when libxml2 refuses it.
struct XdmfSummary {
  bool well_formed = false;
  std::vector<double> times;  ///< <Time Value> of each uniform grid, in file order
  std::vector<DataItem> items;
  std::vector<std::string> attribute_names;  ///< of all grids, in file order
  std::string topology_type;
};

inline std::vector<xmlNodePtr> xpath(xmlDocPtr doc, const char* expression) {
  std::vector<xmlNodePtr> nodes;
  xmlXPathContextPtr context = xmlXPathNewContext(doc);
  xmlXPathObjectPtr result = xmlXPathEvalExpression(BAD_CAST expression, context);
  if (result != nullptr && result->nodesetval != nullptr) {
    for (int i = 0; i < result->nodesetval->nodeNr; ++i) {
      nodes.push_back(result->nodesetval->nodeTab[i]);
    }
  }
  xmlXPathFreeObject(result);
  xmlXPathFreeContext(context);
  return nodes;
}

inline std::string attribute(xmlNodePtr node, const char* name) {
  xmlChar* value = xmlGetProp(node, BAD_CAST name);
  std::string text = value != nullptr ? reinterpret_cast<const char*>(value) : "";
  xmlFree(value);
  return text;
}

inline XdmfSummary parse_xdmf(const std::filesystem::path& file) {
  XdmfSummary summary;
  xmlDocPtr doc = xmlReadFile(file.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR);
  if (doc == nullptr) {
    return summary;
  }
  summary.well_formed = true;
  for (xmlNodePtr t : xpath(doc, "/Xdmf/Domain/Grid[@CollectionType='Temporal']/Grid/Time")) {
    summary.times.push_back(std::stod(attribute(t, "Value")));
  }
  for (xmlNodePtr item : xpath(doc, "//DataItem")) {
    xmlChar* content = xmlNodeGetContent(item);
    const std::string text = reinterpret_cast<const char*>(content);
    xmlFree(content);
    const auto colon = text.find(':');
    summary.items.push_back({attribute(item, "Dimensions"), text.substr(0, colon),
                             colon == std::string::npos ? "" : text.substr(colon + 1)});
  }
  for (xmlNodePtr a : xpath(doc, "//Grid/Attribute")) {
    summary.attribute_names.push_back(attribute(a, "Name"));
  }
  const auto topology = xpath(doc, "//Topology");
  if (!topology.empty()) {
    summary.topology_type = attribute(topology.front(), "TopologyType");
  }
  xmlFreeDoc(doc);
  return summary;
}

}  // namespace fsi::test
