// Facet neighbours of simplices (face_neighbours.hpp).
#include "transfer/face_neighbours.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace fsi::coupler::detail {

std::vector<std::int32_t> face_neighbours(const common::Mesh& mesh, std::int32_t num_cells) {
  const int nv = mesh.dim + 1;
  // Each facet as its sorted vertex triple (third entry -1 in 2D), with the cell and local facet;
  // sorting brings the two sides of an interior facet next to each other.
  struct Facet {
    std::array<std::int32_t, 3> key;
    std::int32_t cell;
    int local;
  };
  std::vector<Facet> facets;
  facets.reserve(static_cast<std::size_t>(num_cells) * nv);
  for (std::int32_t c = 0; c < num_cells; ++c) {
    const std::int32_t* v = mesh.cell(c);
    for (int i = 0; i < nv; ++i) {
      std::array<std::int32_t, 3> key{-1, -1, -1};
      int n = 0;
      for (int j = 0; j < nv; ++j) {
        if (j != i)
          key[n++] = v[j];
      }
      // Sort the n (2 or 3) entries in place; the third stays -1 in 2D.
      if (key[0] > key[1])
        std::swap(key[0], key[1]);
      if (n == 3) {
        if (key[1] > key[2])
          std::swap(key[1], key[2]);
        if (key[0] > key[1])
          std::swap(key[0], key[1]);
      }
      facets.push_back({key, c, i});
    }
  }
  std::sort(facets.begin(), facets.end(),
            [](const Facet& a, const Facet& b) { return a.key < b.key; });
  std::vector<std::int32_t> neighbour(static_cast<std::size_t>(num_cells) * nv, -1);
  for (std::size_t k = 0; k + 1 < facets.size(); ++k) {
    if (facets[k].key != facets[k + 1].key)
      continue;
    const Facet& a = facets[k];
    const Facet& b = facets[k + 1];
    neighbour[static_cast<std::size_t>(a.cell) * nv + a.local] = b.cell;
    neighbour[static_cast<std::size_t>(b.cell) * nv + b.local] = a.cell;
    ++k;
  }
  return neighbour;
}

}  // namespace fsi::coupler::detail
