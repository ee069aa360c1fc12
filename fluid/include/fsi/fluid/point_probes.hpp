#pragma once
// Values of P1 nodal fields at fixed points (pressure probes for the DFG pressure difference).
// Each point is located once, in the owned cells; the lowest rank whose cell contains it evaluates
// it, and the value is broadcast by a sum reduction.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fsi/common/distributed_mesh.hpp"
#include "fsi/fluid/fluid_config.hpp"

namespace fsi::fluid {

class PointProbes {
 public:
  /// @brief Locate each probe. Throws fsi::common::Error on every rank for a point outside the mesh
  /// or with the wrong number of coordinates (naming the probe and the point). @note Collective.
  PointProbes(const common::DistributedMesh& mesh, std::span<const ProbeSettings> probes);

  /// @brief Value of a scalar nodal field (one value per local node) at every probe, in probe
  /// order.
  /// @note Collective.
  std::vector<double> evaluate(std::span<const double> field) const;

  /// @brief Index of a probe by name, or -1.
  int index(const std::string& name) const;
  std::size_t size() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }

 private:
  const common::DistributedMesh& mesh_;
  std::vector<std::string> names_;
  std::vector<std::int32_t> cell_;  ///< local cell on the evaluating rank, -1 elsewhere
  std::vector<double> weights_;     ///< (d+1) barycentric weights per probe
};

}  // namespace fsi::fluid
