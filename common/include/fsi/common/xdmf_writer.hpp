#pragma once
// XDMF 3 + HDF5 time series, written collectively by all ranks through parallel HDF5 (MPI-IO).
//
// One series is two files in the output directory: <series>.h5 (all data) and <series>.xdmf (the
// light XML index that ParaView opens). HDF5 layout:
//   /mesh/geometry      N x 3 float64, global node order (2D meshes padded with z = 0)
//   /mesh/topology      C x npc int64 global node ids, global cell order, XDMF node order
//   /mesh/cell_region   C x 1 int64 physical-group id of each cell (cell field "cell_region" in
//                       every step; written when the mesh has regions)
//   /steps/<k>/<name>   step k (000000, 000001, ...): N x c (node field) or C x c (cell field)
// Each owned node and owned cell is written by its owner (values are first moved to contiguous
// balanced blocks so that each rank writes one hyperslab).
//
// Field shapes: 1 component -> Scalar; dim components -> Vector (2D vectors padded to 3 components
// with zero, which is what ParaView needs to show glyphs and "magnitude"); dim*dim components ->
// Tensor (row-major, 2D tensors padded to 3x3 with zeros). Cell types: tri3 -> Triangle, tri6 ->
// Triangle_6, tet4 -> Tetrahedron, tet10 -> Tetrahedron_10 (XDMF follows VTK's quadratic tetra
// order, mid-edges 01 12 20 03 13 23; Gmsh's has 23 before 13, so the last two nodes are swapped).
//
// Crash safety: after each step the .h5 is flushed (H5Fflush, global scope) and only then does rank
// 0 rewrite the .xdmf through a temporary file and a rename, so the .xdmf on disk only ever refers
// to data that has been written.
//
//   XdmfWriter out(mesh, dir, "fluid");          // writes the mesh
//   out.begin_step(t);
//   out.write_node_field("velocity", u, 2);
//   out.write_node_field("pressure", p, 1);
//   out.end_step();                               // flush .h5, rewrite .xdmf
//
// Every member function is collective over the communicator.
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fsi/common/block_redistribution.hpp"
#include "fsi/common/mesh.hpp"

namespace fsi::common {

struct DistributedMesh;

class XdmfWriter {
 public:
  /// @brief Create (truncate) <output_dir>/<series>.h5 and .xdmf and write the mesh.
  ///
  /// local: this rank's mesh in local numbering; nodes [0, num_owned_nodes) are owned;
  /// global_node: global index of every local node; global_cell: global index of each cell this
  /// rank writes, which are the first global_cell.size() local cells (all local cells of a
  /// distributed mesh; DistributedMesh::owned_global_cells() in general). Throws
  /// fsi::common::Error on every rank when the sizes disagree, a global index is missing or owned
  /// twice, the series name is not a plain file name, or the files cannot be created.
  XdmfWriter(MPI_Comm comm, const std::filesystem::path& output_dir, std::string series,
             const Mesh& local, std::int32_t num_owned_nodes,
             std::span<const std::int64_t> global_node, std::span<const std::int64_t> global_cell,
             std::int64_t num_global_nodes, std::int64_t num_global_cells);
  /// @brief Series of a distributed (or replicated) mesh, on mesh.comm.
  XdmfWriter(const DistributedMesh& mesh, const std::filesystem::path& output_dir,
             std::string series);
  /// @brief Series of a whole mesh kept on one rank (the solid program): comm must have one rank.
  XdmfWriter(MPI_Comm comm, const std::filesystem::path& output_dir, std::string series,
             const Mesh& serial);

  XdmfWriter(const XdmfWriter&) = delete;
  XdmfWriter& operator=(const XdmfWriter&) = delete;
  /// Closes the file (collective): call close() explicitly where an error may be pending.
  ~XdmfWriter();

  /// @brief Start output time step `time` (strictly greater than the previous step's time).
  void begin_step(double time);
  /// @brief Write a nodal field: values holds components values per local node (owned and ghosts;
  /// ghosts are not written). Throws fsi::common::Error on every rank when the size or component
  /// count is wrong, the name is empty, repeated in this step, "cell_region" or not a plain name
  /// (letters, digits, '_', '-', '.'), or any owned
  /// value is NaN/Inf (naming the field, the global node, its coordinates and the step).
  void write_node_field(std::string_view name, std::span<const double> values, int components);
  /// @brief Write a cell field: components values per local cell (only the written cells are
  /// read). Same checks as write_node_field, naming the global cell.
  void write_cell_field(std::string_view name, std::span<const double> values, int components);
  /// @brief Finish the step: flush the .h5, then rewrite the .xdmf atomically (rank 0).
  void end_step();
  /// @brief Close the .h5 (also done by the destructor). Refused while a step is open.
  void close();

  const std::filesystem::path& xdmf_path() const { return xdmf_path_; }
  const std::filesystem::path& h5_path() const { return h5_path_; }
  /// @brief Number of completed steps.
  int num_steps() const { return static_cast<int>(steps_.size()); }

 private:
  struct Step {
    double time = 0;
    std::string attributes_xml;  ///< <Attribute> elements of the step's fields
  };
  enum class Centre { node, cell };

  void write_mesh(const Mesh& local, std::span<const std::int64_t> global_node,
                  std::span<const std::int64_t> global_cell);
  void write_field(Centre centre, std::string_view name, std::span<const double> values,
                   int components);
  void check_finite(Centre centre, std::string_view name, std::span<const double> values,
                    int components) const;
  std::string xdmf_text() const;

  MPI_Comm comm_;
  std::string series_;
  std::filesystem::path xdmf_path_, h5_path_;
  int dim_ = 0;
  CellType cell_type_ = CellType::tri3;
  std::int32_t num_local_nodes_ = 0, num_owned_nodes_ = 0;
  std::int32_t num_local_cells_ = 0, num_owned_cells_ = 0;
  std::int64_t num_global_nodes_ = 0, num_global_cells_ = 0;
  std::vector<std::int64_t> owned_global_node_, owned_global_cell_;
  std::vector<double> owned_x_;  ///< owned node coordinates (for error messages)
  std::unique_ptr<BlockRedistribution> node_blocks_, cell_blocks_;
  std::int64_t file_ = -1;    ///< the HDF5 file id (hid_t, kept out of this header)
  bool has_regions_ = false;  ///< the mesh has cell_region on every rank: written as "cell_region"
  int uncaught_at_construction_ = 0;  ///< to tell, in the destructor, whether we are unwinding
  bool step_open_ = false;
  Step current_;
  std::vector<std::string> current_names_;
  std::vector<Step> steps_;
};

}  // namespace fsi::common
