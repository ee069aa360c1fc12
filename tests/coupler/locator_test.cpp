// Point location and the ownership rule without any transport: every rank locates every point,
// and each point inside the mesh must be claimed by exactly one rank (1-4 ranks).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <limits>

#include "fsi/common/box_mesh.hpp"
#include "fsi/common/distributed_mesh.hpp"
#include "transfer/ghost_cells.hpp"
#include "transfer/point_locator.hpp"

namespace fsi::coupler::detail {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// Lattice points at spacing 1/(6n): every vertex, edge midpoint and facet centroid of the box mesh
// with n cells per direction, plus points strictly inside cells.
std::vector<double> lattice(int dim, int n) {
  std::vector<double> x;
  const int m = 6 * n;
  for (int k = 0; k <= (dim == 3 ? m : 0); ++k) {
    for (int j = 0; j <= m; ++j) {
      for (int i = 0; i <= m; ++i) {
        x.push_back(static_cast<double>(i) / m);
        x.push_back(static_cast<double>(j) / m);
        if (dim == 3)
          x.push_back(static_cast<double>(k) / m);
      }
    }
  }
  return x;
}

struct Located {
  std::vector<int> owners;       ///< per point, summed over ranks
  std::vector<double> residual;  ///< per point: |sum_i N_i v_i - x| on the owning rank
  LocatorCounters counters;
};

Located locate_everywhere(int dim, int n, const std::vector<double>& x, int passes = 1,
                          double shift = 0.0) {
  const common::Mesh global = fsi::common::box_mesh({.dim = dim, .cells = {n, n, n}});
  const common::DistributedMesh mesh = common::distribute(global, MPI_COMM_WORLD);
  const GhostCells ghosts = exchange_ghost_cells(mesh, MPI_COMM_WORLD);
  const std::size_t count = x.size() / dim;
  PointLocator locator(mesh, ghosts, LocationSettings{}, static_cast<std::int64_t>(count));
  Located r;
  r.owners.assign(count, 0);
  r.residual.assign(count, 0.0);
  std::vector<double> p = x;
  for (int pass = 0; pass < passes; ++pass) {
    std::fill(r.owners.begin(), r.owners.end(), 0);
    for (std::size_t a = 0; a < count; ++a) {
      const NodeLocation loc =
          locator.locate(static_cast<std::int64_t>(a), &p[a * dim], r.counters);
      if (loc.cell < 0)
        continue;
      ++r.owners[a];
      double back[3] = {0, 0, 0};
      for (int i = 0; i <= dim; ++i) {
        const double* v = mesh.local.node(mesh.local.cell(loc.cell)[i]);
        for (int k = 0; k < dim; ++k) back[k] += loc.weights[i] * v[k];
      }
      double d2 = 0;
      for (int k = 0; k < dim; ++k) d2 += (back[k] - p[a * dim + k]) * (back[k] - p[a * dim + k]);
      r.residual[a] = std::sqrt(d2);
    }
    // Move every point a little, staying inside: the next pass walks from the cached cells.
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = std::min(1.0, p[i] + shift);
  }
  MPI_Allreduce(MPI_IN_PLACE, r.owners.data(), static_cast<int>(count), MPI_INT, MPI_SUM,
                MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, r.residual.data(), static_cast<int>(count), MPI_DOUBLE, MPI_SUM,
                MPI_COMM_WORLD);
  return r;
}

TEST(Locator, EveryPointOnVerticesEdgesAndFacetsHasExactlyOneOwner2D) {
  const auto x = lattice(2, 4);
  const Located r = locate_everywhere(2, 4, x);
  for (std::size_t a = 0; a < r.owners.size(); ++a) {
    ASSERT_EQ(r.owners[a], 1) << "point (" << x[2 * a] << ", " << x[2 * a + 1] << ")";
    EXPECT_LE(r.residual[a], 4 * eps);
  }
}

TEST(Locator, EveryPointOnVerticesEdgesAndFacetsHasExactlyOneOwner3D) {
  const auto x = lattice(3, 2);
  const Located r = locate_everywhere(3, 2, x);
  for (std::size_t a = 0; a < r.owners.size(); ++a) {
    ASSERT_EQ(r.owners[a], 1) << "point (" << x[3 * a] << ", " << x[3 * a + 1] << ", "
                              << x[3 * a + 2] << ")";
    EXPECT_LE(r.residual[a], 4 * eps);
  }
}

TEST(Locator, SmallMovesAreFoundByWalkingFromTheCachedCell) {
  const auto x = lattice(2, 4);
  const Located r = locate_everywhere(2, 4, x, 3, 0.01);
  for (std::size_t a = 0; a < r.owners.size(); ++a) ASSERT_EQ(r.owners[a], 1) << "point " << a;
  long long walks = r.counters.walks;
  MPI_Allreduce(MPI_IN_PLACE, &walks, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  // Passes 2 and 3 start from the cache: at least one walk per point and pass somewhere.
  EXPECT_GE(walks, static_cast<long long>(2 * r.owners.size()));
}

TEST(Locator, NearestCellOfAPointJustOutside) {
  const common::Mesh global = fsi::common::box_mesh({.dim = 2, .cells = {4, 4, 1}});
  const common::DistributedMesh mesh = common::distribute(global, MPI_COMM_WORLD);
  const GhostCells ghosts = exchange_ghost_cells(mesh, MPI_COMM_WORLD);
  PointLocator locator(mesh, ghosts, LocationSettings{}, /*num_points=*/0);
  const double x[2] = {1.0 + 1e-3, 0.3};
  const NearestCell near = locator.nearest(x, 1e-2);
  double best = near.location.cell >= 0 ? near.distance : 1e300;
  MPI_Allreduce(MPI_IN_PLACE, &best, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  EXPECT_NEAR(best, 1e-3, 1e-15);
  EXPECT_LT(locator.nearest(x, 1e-4).location.cell, 0);  // farther than allowed
}

}  // namespace
}  // namespace fsi::coupler::detail
