#pragma once
// Displacement of named material points (e.g. Turek-Hron point A) for qoi.csv and summary.yaml.
// A probe is given by a reference position X; it is located once in the reference mesh (the cell
// whose reference map contains X, refined by Newton on the quadratic map) and evaluated with the P2
// shape functions, so it follows the material point exactly as the discrete solution does. A
// mesh node at X (within round-off) is used directly.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fsi/common/mesh.hpp"

namespace fsi::solid {

/// @brief One material point: its name, the cell that holds it and its shape-function weights.
struct PointProbe {
  std::string name;
  std::array<double, 3> reference{0.0, 0.0, 0.0};
  std::vector<std::int32_t> nodes;  ///< nodes whose values it interpolates
  std::vector<double> weights;      ///< their shape-function values at the point

  /// Interpolate a node-major field with `components` values per node into out[0..components).
  void evaluate(std::span<const double> field, int components, std::span<double> out) const;
};

/// @brief Locate X in the reference mesh; throws fsi::common::Error naming the point, its
/// coordinates and `where` when no cell contains it (tolerance 1e-8 of the cell size).
PointProbe locate_point(const fsi::common::Mesh& mesh, const std::string& name,
                        std::span<const double> X, const std::string& where);

}  // namespace fsi::solid
