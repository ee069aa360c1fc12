// Smallest altitudes of simplex cells (mesh.hpp).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fsi/common/mesh.hpp"

namespace fsi::common {

double smallest_altitude(const Mesh& mesh, std::int32_t c) {
  const std::int32_t* nodes = mesh.cell(c);
  if (mesh.dim == 2) {
    const Eigen::Vector2d a(mesh.node(nodes[0])), b(mesh.node(nodes[1])), d(mesh.node(nodes[2]));
    const Eigen::Vector2d e1 = b - a, e2 = d - a;
    const double area = 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
    const double longest = std::max({e1.norm(), e2.norm(), (d - b).norm()});
    return 2.0 * area / longest;
  }
  Eigen::Vector3d v[4];
  for (int k = 0; k < 4; ++k) v[k] = Eigen::Vector3d(mesh.node(nodes[k]));
  const double volume = std::abs((v[1] - v[0]).dot((v[2] - v[0]).cross(v[3] - v[0]))) / 6.0;
  double largest_face = 0.0;
  for (int skip = 0; skip < 4; ++skip) {
    int f[3], n = 0;
    for (int k = 0; k < 4; ++k) {
      if (k != skip)
        f[n++] = k;
    }
    largest_face =
        std::max(largest_face, 0.5 * (v[f[1]] - v[f[0]]).cross(v[f[2]] - v[f[0]]).norm());
  }
  return 3.0 * volume / largest_face;
}

double smallest_altitude(const Mesh& mesh) {
  double h = std::numeric_limits<double>::infinity();
  for (std::int32_t c = 0; c < mesh.num_cells(); ++c) h = std::min(h, smallest_altitude(mesh, c));
  return h;
}

}  // namespace fsi::common
