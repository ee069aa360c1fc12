// The solid's critical step h_min / c in the explicit coupling (see the header for why).
#include "fsi/solid/coupled_critical_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fsi/common/error.hpp"

namespace fsi::solid {

CriticalStep critical_step(const SolidModel& model, double effective_density) {
  FSI_CHECK(effective_density > 0.0,
            "critical step: the effective density must be > 0 (got " << effective_density << ")");
  const common::Mesh& mesh = model.mesh();
  FSI_CHECK(mesh.num_cells() > 0, mesh.source << ": the solid mesh has no cells");
  const LameParameters& lame = model.material().lame();
  CriticalStep out;
  out.wave_speed = std::sqrt(lame.mu / effective_density);
  out.min_size = std::numeric_limits<double>::infinity();
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) {
    const double h = common::smallest_altitude(mesh, c);
    if (h < out.min_size) {
      out.min_size = h;
      out.cell = c;
    }
  }
  const int vertices = common::vertices_per_cell(mesh.cell_type);
  for (int k = 0; k < vertices; ++k) {
    for (int i = 0; i < mesh.dim; ++i) out.centroid[i] += mesh.node(mesh.cell(out.cell)[k])[i];
  }
  for (int i = 0; i < mesh.dim; ++i) out.centroid[i] /= vertices;
  out.dt = out.min_size / out.wave_speed;
  return out;
}

}  // namespace fsi::solid
