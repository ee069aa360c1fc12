#pragma once
// Point location of solid nodes in this fluid rank's owned cells (seed sec. 2.3.2: J_Ab = N_b(x_A)
// needs the fluid cell containing each solid node x_A).
//
// Search: a node seen before that moved less than relocate_distance cell sizes is found by
// walking from its cached cell across the facet with the most negative barycentric coordinate;
// otherwise, or when the walk leaves the owned cells, the spatial bins are searched.
//
// Ownership (deterministic, no communication): a node inside several cells (within the
// barycentric tolerance: on a shared facet, edge or vertex) belongs to the containing cell with
// the smallest global index. Candidates are the owned and ghost cells around the vertices of the
// cell found; every rank computes every candidate's barycentric coordinates with one function on
// bit-identical coordinates, so exactly one rank claims each node inside the mesh.
#include <array>
#include <cstdint>
#include <vector>

#include "fsi/common/distributed_mesh.hpp"
#include "fsi/coupler/settings.hpp"
#include "transfer/cell_bins.hpp"
#include "transfer/ghost_cells.hpp"

namespace fsi::coupler::detail {

/// @brief Where a solid node sits: an owned local cell and the P1 shape-function values there.
struct NodeLocation {
  std::int32_t cell = -1;           ///< owned local cell; -1 when this rank does not own the node
  std::array<double, 4> weights{};  ///< N_i(x) of the cell's vertices (dim + 1 used), sum 1
};

/// @brief Candidate for a node outside the mesh (LocationSettings::outside = nearest).
struct NearestCell {
  double distance = 0;  ///< |x - q|, q the point of the cell closest to x
  std::int64_t global_cell = -1;
  NodeLocation location;  ///< cell -1 when no owned cell is within the distance
};

/// @brief Counts of the two search paths (for the timings report).
struct LocatorCounters {
  std::int64_t walks = 0;
  std::int64_t bin_searches = 0;
};

/// @brief Barycentric coordinates of x in the simplex with vertex coordinates v[0..dim].
/// One out-of-line function for every evaluation, so that equal inputs give equal bits on every
/// rank (the ownership rule relies on it).
std::array<double, 4> barycentric_in_simplex(int dim, const double* const* v, const double* x);

/// @brief The point q of a simplex closest to x: its distance and barycentric weights (>= 0).
struct ClosestPoint {
  double distance = 0;
  std::array<double, 4> weights{};
};
ClosestPoint closest_point_in_simplex(int dim, const double* const* v, const double* x);

class PointLocator {
 public:
  /// mesh and ghosts must outlive the locator. `num_points`: how many points will be located, by
  /// global index 0 .. num_points - 1 (the solid's node count from the handshake).
  PointLocator(const common::DistributedMesh& mesh, const GhostCells& ghosts,
               const LocationSettings& settings, std::int64_t num_points);

  /// @brief Locate the node with global index id (0 <= id < num_points) at x; the cell is -1
  /// unless this rank owns it.
  NodeLocation locate(std::int64_t id, const double* x, LocatorCounters& counters);

  /// @brief The owned cell nearest to x within max_distance (see LocationSettings::outside).
  NearestCell nearest(const double* x, double max_distance) const;

  /// Largest owned cell diameter (0 without cells).
  double max_cell_diameter() const { return max_diameter_; }
  const CellBins& bins() const { return bins_; }

 private:
  std::array<double, 4> owned_barycentric(std::int32_t c, const double* x) const;
  std::array<double, 4> ghost_barycentric(std::int32_t g, const double* x) const;
  bool inside(const std::array<double, 4>& l) const;
  double min_coordinate(const std::array<double, 4>& l) const;
  // The searches return the containing owned cell with its barycentric coordinates (computed
  // once: the ownership rule reuses them), or cell -1.
  NodeLocation walk(std::int32_t start, const double* x) const;
  NodeLocation search_bins(const double* x) const;
  NodeLocation apply_ownership_rule(const NodeLocation& found, const double* x) const;

  struct Cached {
    std::int32_t cell = -1;
    std::array<double, 3> x{};
  };

  const common::DistributedMesh& mesh_;
  const GhostCells& ghosts_;
  LocationSettings settings_;
  int dim_;
  std::int32_t num_cells_;  ///< owned cells
  double tie_margin_;
  CellBins bins_;
  std::vector<std::int32_t> neighbours_;  ///< face_neighbours of the owned cells
  common::Adjacency node_cells_;          ///< local node -> local cells
  std::vector<double> diameter_;          ///< per owned cell
  double max_diameter_ = 0;
  // Indexed by the node's global index, sized once: FluidCoupling has checked 0 <= id < the
  // solid's count.
  std::vector<Cached> cache_;
};

}  // namespace fsi::coupler::detail
