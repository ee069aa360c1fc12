#pragma once
// Private: boundary facets of a tag, oriented outward, and the surface loads integrated on them
// (dead traction on the reference surface; follower pressure on the current surface with its load
// stiffness). Facets are line3 (2D) or tri6 (3D), in mesh.hpp's P2 facet order.
//
// Quadrature: 3-point Gauss on lines (degree 5) and the degree-4 triangle rule: the follower force
// N^A (t_1 x t_2) is a polynomial of degree 4 on a tri6 facet (degree 3 on a line3), so both are
// integrated exactly; a dead traction on a curved facet is integrated to degree 4-5.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fsi/common/mesh.hpp"
#include "fsi/solid/linear_solver.hpp"
#include "node_block_pattern.hpp"

namespace fsi::solid::detail {

/// The facets of one boundary tag, each with the cell it bounds and its nodes listed so that the
/// normal of the parametrisation points out of the cell.
struct OrientedFacets {
  int nodes_per_facet = 0;
  std::vector<std::int32_t> cell;        ///< per facet
  std::vector<std::int8_t> local_index;  ///< per facet node: its index in the cell's node list
  std::int32_t size() const { return static_cast<std::int32_t>(cell.size()); }
};

/// Facets of `tag`; throws fsi::common::Error naming `where`, the tag and the mesh's tags.
OrientedFacets oriented_facets(const fsi::common::Mesh& mesh, const std::string& tag,
                               const std::string& where);

/// Area (length in 2D) of the facets in the reference configuration.
double reference_area(const fsi::common::Mesh& mesh, const OrientedFacets& facets);

/// f += int N^A t_0 dA over the reference facets (dead traction, Pa per reference area).
void add_dead_traction(const fsi::common::Mesh& mesh, const OrientedFacets& facets,
                       const std::array<double, 3>& traction, std::span<double> f);

struct PressureSurface {
  OrientedFacets facets;
  double pressure = 0.0;
};

/// f += -factor p int N^A n da on the current surface x = X + d; when K is given, adds the load
/// stiffness -d(f)/d(d) (unsymmetric in general) to K, skipping prescribed rows and columns.
void add_follower_pressure(const fsi::common::Mesh& mesh, const NodeBlockPattern& pattern,
                           const PressureSurface& surface, double factor, std::span<const double> d,
                           const std::vector<char>& prescribed, std::span<double> f,
                           SparseMatrix* K);

}  // namespace fsi::solid::detail
