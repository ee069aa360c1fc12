#include "fsi/common/xdmf_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>
#include <type_traits>

#include "fsi/common/atomic_file.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "hdf5_parallel.hpp"

namespace fsi::common {
namespace {

static_assert(std::is_same_v<hid_t, std::int64_t>, "XdmfWriter stores the HDF5 file id as int64");

/// Geometry, vectors and tensors are padded to 3D for ParaView.
constexpr int kPaddedDim = 3;

const char* xdmf_topology_type(CellType type) {
  switch (type) {
    case CellType::tri3: return "Triangle";
    case CellType::tri6: return "Triangle_6";
    case CellType::tet4: return "Tetrahedron";
    case CellType::tet10: return "Tetrahedron_10";
  }
  return "";
}

/// xdmf_node[j] = the Gmsh local node written at position j. Only tet10 differs: XDMF (VTK) lists
/// the mid-edge nodes 01 12 20 03 13 23, Gmsh 01 12 20 03 23 13.
int gmsh_node_at_xdmf_position(CellType type, int j) {
  if (type == CellType::tet10 && (j == 8 || j == 9)) {
    return 17 - j;
  }
  return j;
}

/// Names of series and fields become file, HDF5 and XML names: keep them plain.
bool is_plain_name(std::string_view name) {
  if (name.empty() || name == "." || name == "..") {
    return false;
  }
  for (const char c : name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) {
      return false;
    }
  }
  return true;
}

std::string step_group(int step) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "/steps/%06d", step);
  return buffer;
}

std::string data_item(std::int64_t rows, int columns, const char* number_type, int precision,
                      const std::string& h5_file, const std::string& dataset) {
  std::ostringstream os;
  os << "<DataItem Dimensions=\"" << rows << " " << columns << "\" NumberType=\"" << number_type
     << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << h5_file << ":" << dataset
     << "</DataItem>";
  return os.str();
}

/// XDMF attribute type and the padded width of a field of `components` values in `dim` dimensions,
/// or an empty type when the shape is not supported.
std::pair<std::string, int> attribute_shape(int components, int dim) {
  if (components == 1) {
    return {"Scalar", 1};
  }
  if (components == dim) {
    return {"Vector", kPaddedDim};
  }
  if (components == dim * dim) {
    return {"Tensor", kPaddedDim * kPaddedDim};
  }
  return {"", 0};
}

/// Copy `count` entries of `components` values into rows of `width`, zero-padded: a vector (width
/// 3) keeps its components, a dim x dim tensor (width 9) keeps its row-major layout in a 3x3 block.
std::vector<double> pad(std::span<const double> values, std::int32_t count, int components, int dim,
                        int width) {
  std::vector<double> padded(static_cast<std::size_t>(count) * width, 0.0);
  const bool tensor = width == kPaddedDim * kPaddedDim && components == dim * dim;
  for (std::int32_t i = 0; i < count; ++i) {
    const double* in = values.data() + static_cast<std::size_t>(i) * components;
    double* out = padded.data() + static_cast<std::size_t>(i) * width;
    for (int c = 0; c < components; ++c) {
      out[tensor ? (c / dim) * kPaddedDim + c % dim : c] = in[c];
    }
  }
  return padded;
}

}  // namespace

XdmfWriter::XdmfWriter(MPI_Comm comm, const std::filesystem::path& output_dir, std::string series,
                       const Mesh& local, std::int32_t num_owned_nodes,
                       std::span<const std::int64_t> global_node,
                       std::span<const std::int64_t> global_cell, std::int64_t num_global_nodes,
                       std::int64_t num_global_cells)
    : comm_(comm),
      series_(std::move(series)),
      xdmf_path_(output_dir / (series_ + ".xdmf")),
      h5_path_(output_dir / (series_ + ".h5")),
      dim_(local.dim),
      cell_type_(local.cell_type),
      num_local_nodes_(local.num_nodes()),
      num_owned_nodes_(num_owned_nodes),
      num_local_cells_(local.num_cells()),
      num_owned_cells_(static_cast<std::int32_t>(global_cell.size())),
      num_global_nodes_(num_global_nodes),
      num_global_cells_(num_global_cells),
      uncaught_at_construction_(std::uncaught_exceptions()) {
  std::ostringstream problem;
  if (!is_plain_name(series_)) {
    problem << output_dir.string() << ": series name '" << series_
            << "' must be a plain file name of letters, digits, '_', '-', '.'";
  } else if (global_node.size() != static_cast<std::size_t>(num_local_nodes_) ||
             num_owned_nodes < 0 || num_owned_nodes > num_local_nodes_ ||
             num_owned_cells_ > num_local_cells_) {
    problem << xdmf_path_.string() << ": mesh layout mismatch: " << num_local_nodes_
            << " local nodes, " << global_node.size() << " global node ids, " << num_owned_nodes
            << " owned; " << num_local_cells_ << " local cells, " << global_cell.size()
            << " written";
  }
  collective_check(comm_, problem.str().empty(), problem.str());

  owned_global_node_.assign(global_node.begin(), global_node.begin() + num_owned_nodes_);
  owned_global_cell_.assign(global_cell.begin(), global_cell.end());
  owned_x_.assign(local.x.begin(),
                  local.x.begin() + static_cast<std::size_t>(num_owned_nodes_) * dim_);
  node_blocks_ = std::make_unique<BlockRedistribution>(comm_, owned_global_node_, num_global_nodes_,
                                                       BlockLayout::balanced);
  cell_blocks_ = std::make_unique<BlockRedistribution>(comm_, owned_global_cell_, num_global_cells_,
                                                       BlockLayout::balanced);

  // A stale .xdmf from an earlier run would point into the .h5 about to be truncated.
  std::string setup_problem;
  if (comm_rank(comm_) == 0) {
    std::error_code ec;
    std::filesystem::create_directories(output_dir, ec);
    if (!ec) {
      std::filesystem::remove(xdmf_path_, ec);
    }
    if (ec) {
      setup_problem =
          output_dir.string() + ": cannot prepare the output directory (" + ec.message() + ")";
    }
  }
  collective_output_check(comm_, setup_problem.empty(), setup_problem);
  file_ = hdf5::create_file(comm_, h5_path_);
  write_mesh(local, global_node, global_cell);
}

XdmfWriter::XdmfWriter(const DistributedMesh& mesh, const std::filesystem::path& output_dir,
                       std::string series)
    : XdmfWriter(mesh.comm, output_dir, std::move(series), mesh.local, mesh.num_owned_nodes,
                 mesh.global_node, mesh.owned_global_cells(), mesh.num_global_nodes,
                 mesh.num_global_cells) {}

namespace {
std::vector<std::int64_t> iota64(std::int32_t n) {
  std::vector<std::int64_t> v(static_cast<std::size_t>(n));
  for (std::int32_t i = 0; i < n; ++i) {
    v[i] = i;
  }
  return v;
}
MPI_Comm check_single_rank(MPI_Comm comm, const std::string& series) {
  FSI_CHECK(comm_size(comm) == 1, "XDMF series '" << series << "': the serial-mesh writer needs a "
                                                  << "communicator of one rank (got "
                                                  << comm_size(comm) << ")");
  return comm;
}
}  // namespace

XdmfWriter::XdmfWriter(MPI_Comm comm, const std::filesystem::path& output_dir, std::string series,
                       const Mesh& serial)
    : XdmfWriter(check_single_rank(comm, series), output_dir, series, serial, serial.num_nodes(),
                 iota64(serial.num_nodes()), iota64(serial.num_cells()), serial.num_nodes(),
                 serial.num_cells()) {}

XdmfWriter::~XdmfWriter() {
  // Closing is collective. While unwinding from an error (which collective_check raised on every
  // rank, or which may be on this rank alone) a collective could hang, so the file is left to the
  // operating system: everything up to the last end_step() has been flushed already.
  if (std::uncaught_exceptions() > uncaught_at_construction_) {
    return;
  }
  if (file_ >= 0) {
    H5Fclose(file_);
  }
}

void XdmfWriter::close() {
  FSI_CHECK(!step_open_, xdmf_path_.string() << ": close() while step " << steps_.size()
                                             << " is open (call end_step() first)");
  if (file_ >= 0) {
    H5Fclose(file_);
    file_ = -1;
  }
}

void XdmfWriter::write_mesh(const Mesh& local, std::span<const std::int64_t> global_node,
                            std::span<const std::int64_t> global_cell) {
  const std::vector<double> x = pad(local.x, num_owned_nodes_, dim_, dim_, kPaddedDim);
  std::vector<double> x_blocks(static_cast<std::size_t>(node_blocks_->num_block_entries()) *
                               kPaddedDim);
  node_blocks_->to_blocks(x, kPaddedDim, x_blocks);
  hdf5::write_rows(comm_, file_, "/mesh/geometry", num_global_nodes_, kPaddedDim,
                   node_blocks_->block_begin(), std::span<const double>(x_blocks));

  const int npc = nodes_per_cell(cell_type_);
  std::vector<std::int64_t> topology(global_cell.size() * npc);
  for (std::int32_t c = 0; c < num_owned_cells_; ++c) {
    for (int j = 0; j < npc; ++j) {
      topology[static_cast<std::size_t>(c) * npc + j] =
          global_node[local.cell(c)[gmsh_node_at_xdmf_position(cell_type_, j)]];
    }
  }
  std::vector<std::int64_t> topology_blocks(
      static_cast<std::size_t>(cell_blocks_->num_block_entries()) * npc);
  cell_blocks_->to_blocks(std::span<const std::int64_t>(topology), npc, topology_blocks);
  hdf5::write_rows(comm_, file_, "/mesh/topology", num_global_cells_, npc,
                   cell_blocks_->block_begin(), std::span<const std::int64_t>(topology_blocks));

  has_regions_ =
      all_ranks_true(comm_, local.cell_region.size() == static_cast<std::size_t>(num_local_cells_));
  if (has_regions_) {
    const std::vector<std::int64_t> region(local.cell_region.begin(),
                                           local.cell_region.begin() + num_owned_cells_);
    std::vector<std::int64_t> region_blocks(
        static_cast<std::size_t>(cell_blocks_->num_block_entries()));
    cell_blocks_->to_blocks(std::span<const std::int64_t>(region), 1, region_blocks);
    hdf5::write_rows(comm_, file_, "/mesh/cell_region", num_global_cells_, 1,
                     cell_blocks_->block_begin(), std::span<const std::int64_t>(region_blocks));
  }
  hdf5::flush(comm_, file_, h5_path_);
}

void XdmfWriter::begin_step(double time) {
  FSI_CHECK(!step_open_, xdmf_path_.string() << ": begin_step(" << time << ") while step "
                                             << steps_.size() << " is still open");
  FSI_CHECK(file_ >= 0, xdmf_path_.string() << ": begin_step after close()");
  FSI_CHECK(std::isfinite(time) && (steps_.empty() || time > steps_.back().time),
            xdmf_path_.string() << ": output time " << time
                                << " must be finite and greater than the previous one ("
                                << (steps_.empty() ? std::string("none")
                                                   : format_double_exact(steps_.back().time))
                                << ")");
  step_open_ = true;
  current_ = Step{time, {}};
  current_names_.clear();
}

void XdmfWriter::write_node_field(std::string_view name, std::span<const double> values,
                                  int components) {
  write_field(Centre::node, name, values, components);
}

void XdmfWriter::write_cell_field(std::string_view name, std::span<const double> values,
                                  int components) {
  write_field(Centre::cell, name, values, components);
}

void XdmfWriter::write_field(Centre centre, std::string_view name, std::span<const double> values,
                             int components) {
  const bool node = centre == Centre::node;
  const std::int32_t num_local = node ? num_local_nodes_ : num_local_cells_;
  const auto [attribute_type, width] = attribute_shape(components, dim_);
  std::ostringstream problem;
  if (!step_open_) {
    problem << xdmf_path_.string() << ": field '" << name << "' written outside a step";
  } else if (!is_plain_name(name) || name == "cell_region") {
    problem << xdmf_path_.string() << ": field name '" << name
            << "' must be letters, digits, '_', '-', '.' (and not 'cell_region')";
  } else if (std::find(current_names_.begin(), current_names_.end(), name) !=
             current_names_.end()) {
    problem << xdmf_path_.string() << ": field '" << name << "' written twice in step "
            << steps_.size();
  } else if (width == 0) {
    problem << xdmf_path_.string() << ": field '" << name << "' has " << components
            << " components; expected 1 (scalar), " << dim_ << " (vector) or " << dim_ * dim_
            << " (tensor)";
  } else if (values.size() != static_cast<std::size_t>(num_local) * components) {
    problem << xdmf_path_.string() << ": field '" << name << "' has " << values.size()
            << " values, expected " << num_local << (node ? " local nodes" : " local cells")
            << " x " << components;
  }
  collective_check(comm_, problem.str().empty(), problem.str());
  check_finite(centre, name, values, components);

  const std::int32_t num_owned = node ? num_owned_nodes_ : num_owned_cells_;
  const BlockRedistribution& blocks = node ? *node_blocks_ : *cell_blocks_;
  const std::vector<double> padded = pad(values, num_owned, components, dim_, width);
  std::vector<double> block_values(static_cast<std::size_t>(blocks.num_block_entries()) * width);
  blocks.to_blocks(padded, width, block_values);
  const std::string dataset = step_group(num_steps()) + "/" + std::string(name);
  hdf5::write_rows(comm_, file_, dataset, blocks.num_global(), width, blocks.block_begin(),
                   std::span<const double>(block_values));

  std::ostringstream xml;
  xml << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << attribute_type
      << "\" Center=\"" << (node ? "Node" : "Cell") << "\">\n          "
      << data_item(blocks.num_global(), width, "Float", 8, h5_path_.filename().string(), dataset)
      << "\n        </Attribute>\n";
  current_.attributes_xml += xml.str();
  current_names_.emplace_back(name);
}

void XdmfWriter::check_finite(Centre centre, std::string_view name, std::span<const double> values,
                              int components) const {
  const bool node = centre == Centre::node;
  const std::int32_t num_owned = node ? num_owned_nodes_ : num_owned_cells_;
  std::ostringstream problem;
  for (std::size_t k = 0; k < static_cast<std::size_t>(num_owned) * components; ++k) {
    if (std::isfinite(values[k])) {
      continue;
    }
    const std::size_t i = k / components;
    problem << xdmf_path_.string() << ": refusing to write field '" << name << "' at step "
            << steps_.size() << " (time " << format_double_exact(current_.time) << "): value "
            << values[k] << " (component " << k % components << ") at global "
            << (node ? "node " : "cell ") << (node ? owned_global_node_[i] : owned_global_cell_[i]);
    if (node) {
      problem << " (x =";
      for (int d = 0; d < dim_; ++d) {
        problem << " " << owned_x_[i * dim_ + d];
      }
      problem << ")";
    }
    break;
  }
  collective_check(comm_, problem.str().empty(), problem.str());
}

void XdmfWriter::end_step() {
  FSI_CHECK(step_open_, xdmf_path_.string() << ": end_step() without begin_step()");
  step_open_ = false;
  steps_.push_back(std::move(current_));
  // Data first, index second: the .xdmf never names a dataset that is not on disk yet.
  hdf5::flush(comm_, file_, h5_path_);
  std::string problem;
  if (comm_rank(comm_) == 0) {
    try {
      write_file_atomically(xdmf_path_, xdmf_text());
    } catch (const Error& e) {
      problem = e.what();
    }
  }
  collective_output_check(comm_, problem.empty(), problem);
}

std::string XdmfWriter::xdmf_text() const {
  // Each step's grid repeats the (small) mesh references instead of using XInclude, which some
  // readers (meshio, older VisIt) do not follow. Indentation: collection 4, step 6, items 8.
  const std::string h5 = h5_path_.filename().string();
  const int npc = nodes_per_cell(cell_type_);
  std::ostringstream mesh;
  mesh << "        <Topology TopologyType=\"" << xdmf_topology_type(cell_type_)
       << "\" NumberOfElements=\"" << num_global_cells_ << "\" NodesPerElement=\"" << npc
       << "\">\n          " << data_item(num_global_cells_, npc, "Int", 8, h5, "/mesh/topology")
       << "\n        </Topology>\n"
       << "        <Geometry GeometryType=\"XYZ\">\n          "
       << data_item(num_global_nodes_, kPaddedDim, "Float", 8, h5, "/mesh/geometry")
       << "\n        </Geometry>\n";
  if (has_regions_) {
    mesh << "        <Attribute Name=\"cell_region\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
         << "          " << data_item(num_global_cells_, 1, "Int", 8, h5, "/mesh/cell_region")
         << "\n        </Attribute>\n";
  }

  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<Xdmf Version=\"3.0\">\n  <Domain>\n"
     << "    <Grid Name=\"" << series_
     << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    os << "      <Grid Name=\"" << series_ << "_" << k << "\" GridType=\"Uniform\">\n"
       << "        <Time Value=\"" << format_double_exact(steps_[k].time) << "\"/>\n"
       << mesh.str() << steps_[k].attributes_xml << "      </Grid>\n";
  }
  os << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return os.str();
}

}  // namespace fsi::common
