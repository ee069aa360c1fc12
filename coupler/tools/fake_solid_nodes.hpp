#pragma once
// The fake solid's nodes and forces, shared by fakesolid and nompi-solid so that both produce the
// same numbers: N nodes on a circle (2D) or a Fibonacci sphere (3D) of radius 0.25 around the
// centre of [0,1]^dim, and a spring force towards the centre plus a node-dependent part.
#include <cmath>
#include <cstdint>
#include <vector>

namespace fsi::coupler::tools {

inline std::vector<double> fake_solid_positions(int dim, std::int64_t n) {
  std::vector<double> x;
  const double pi = std::acos(-1.0);
  for (std::int64_t i = 0; i < n; ++i) {
    if (dim == 2) {
      const double t = 2 * pi * static_cast<double>(i) / static_cast<double>(n);
      x.push_back(0.5 + 0.25 * std::cos(t));
      x.push_back(0.5 + 0.25 * std::sin(t));
    } else {
      const double z = 1 - 2 * (static_cast<double>(i) + 0.5) / static_cast<double>(n);
      const double r = std::sqrt(1 - z * z);
      const double phi = pi * (3 - std::sqrt(5.0)) * static_cast<double>(i);
      x.push_back(0.5 + 0.25 * r * std::cos(phi));
      x.push_back(0.5 + 0.25 * r * std::sin(phi));
      x.push_back(0.5 + 0.25 * z);
    }
  }
  return x;
}

inline void fake_solid_force(int dim, std::int64_t id, const double* x, double* f) {
  for (int k = 0; k < dim; ++k) {
    f[k] = -2.0 * (x[k] - 0.5) + 0.1 * std::sin(static_cast<double>(id) + k);
  }
}

}  // namespace fsi::coupler::tools
