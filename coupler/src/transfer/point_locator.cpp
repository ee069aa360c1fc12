// Point location with cached walks, bins and a deterministic ownership rule (point_locator.hpp).
#include "transfer/point_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fsi/common/error.hpp"
#include "fsi/common/geometry.hpp"
#include "transfer/face_neighbours.hpp"

namespace fsi::coupler::detail {
namespace {

// Upper bound on walk length before falling back to the bins: a walk this long means the node
// jumped far (or the walk cycles in a non-Delaunay mesh), where the bins are faster anyway.
constexpr int max_walk_steps = 64;

template <int Dim>
std::array<double, 4> barycentric_fixed(const double* const* v, const double* x) {
  common::SimplexVertices<Dim> V;
  for (int i = 0; i <= Dim; ++i) {
    for (int k = 0; k < Dim; ++k) V(k, i) = v[i][k];
  }
  Eigen::Matrix<double, Dim, 1> p;
  for (int k = 0; k < Dim; ++k) p[k] = x[k];
  const common::Barycentric<Dim> l = common::AffineSimplexMap<Dim>(V).barycentric(p);
  std::array<double, 4> out{};
  for (int i = 0; i <= Dim; ++i) out[i] = l[i];
  return out;
}

double distance(int dim, const double* a, const double* b) {
  double d2 = 0;
  for (int k = 0; k < dim; ++k) d2 += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(d2);
}

}  // namespace

[[gnu::noinline]] std::array<double, 4> barycentric_in_simplex(int dim, const double* const* v,
                                                               const double* x) {
  return dim == 2 ? barycentric_fixed<2>(v, x) : barycentric_fixed<3>(v, x);
}

PointLocator::PointLocator(const common::DistributedMesh& mesh, const GhostCells& ghosts,
                           const LocationSettings& settings, std::int64_t num_points)
    : mesh_(mesh),
      ghosts_(ghosts),
      settings_(settings),
      dim_(mesh.local.dim),
      num_cells_(mesh.num_owned_cells),
      // A node deeper inside its cell than this cannot be within the tolerance of another cell
      // unless the cells' sizes differ by a factor ~ tie_margin / tolerance (1e6 and more), so
      // only nodes closer to a facet than this consult the neighbouring cells.
      tie_margin_(1e-6 + 1e3 * settings.barycentric_tolerance),
      bins_(mesh.local, mesh.num_owned_cells),
      neighbours_(face_neighbours(mesh.local, mesh.num_owned_cells)),
      node_cells_(common::node_to_cells(mesh.local)),
      cache_(static_cast<std::size_t>(num_points)) {
  FSI_ASSERT(num_points >= 0, "point locator: " << num_points << " points");
  diameter_.resize(static_cast<std::size_t>(num_cells_));
  for (std::int32_t c = 0; c < num_cells_; ++c) {
    double h = 0;
    const std::int32_t* v = mesh.local.cell(c);
    for (int i = 0; i <= dim_; ++i) {
      for (int j = i + 1; j <= dim_; ++j) {
        h = std::max(h, distance(dim_, mesh.local.node(v[i]), mesh.local.node(v[j])));
      }
    }
    diameter_[c] = h;
    max_diameter_ = std::max(max_diameter_, h);
  }
}

std::array<double, 4> PointLocator::owned_barycentric(std::int32_t c, const double* x) const {
  const std::int32_t* nodes = mesh_.local.cell(c);
  const double* v[4] = {};
  for (int i = 0; i <= dim_; ++i) v[i] = mesh_.local.node(nodes[i]);
  return barycentric_in_simplex(dim_, v, x);
}

std::array<double, 4> PointLocator::ghost_barycentric(std::int32_t g, const double* x) const {
  const double* base = ghosts_.cell_vertices(g);
  const double* v[4] = {};
  for (int i = 0; i <= dim_; ++i) v[i] = base + static_cast<std::ptrdiff_t>(i) * dim_;
  return barycentric_in_simplex(dim_, v, x);
}

double PointLocator::min_coordinate(const std::array<double, 4>& l) const {
  return *std::min_element(l.begin(), l.begin() + dim_ + 1);
}

bool PointLocator::inside(const std::array<double, 4>& l) const {
  // Written so that NaN (a degenerate cell) is outside.
  for (int i = 0; i <= dim_; ++i) {
    if (!(l[i] >= -settings_.barycentric_tolerance))
      return false;
  }
  return true;
}

NodeLocation PointLocator::walk(std::int32_t start, const double* x) const {
  std::int32_t c = start;
  for (int step = 0; step < max_walk_steps; ++step) {
    const auto l = owned_barycentric(c, x);
    if (inside(l))
      return {c, l};
    const int exit =
        static_cast<int>(std::min_element(l.begin(), l.begin() + dim_ + 1) - l.begin());
    c = neighbours_[static_cast<std::size_t>(c) * (dim_ + 1) + exit];
    if (c < 0)
      return {};  // left the owned cells: the bins decide
  }
  return {};
}

NodeLocation PointLocator::search_bins(const double* x) const {
  const auto [begin, end] = bins_.candidates(x);
  for (const std::int32_t* c = begin; c != end; ++c) {
    const auto l = owned_barycentric(*c, x);
    if (inside(l))
      return {*c, l};
  }
  return {};
}

NodeLocation PointLocator::apply_ownership_rule(const NodeLocation& found, const double* x) const {
  NodeLocation best = found;
  if (min_coordinate(best.weights) > tie_margin_)
    return best;
  const std::int32_t c = found.cell;
  std::int64_t best_global = mesh_.global_cell[c];
  bool best_is_ghost = false;
  const std::int32_t* nodes = mesh_.local.cell(c);
  for (int i = 0; i <= dim_; ++i) {
    for (const std::int32_t* o = node_cells_.begin(nodes[i]); o != node_cells_.end(nodes[i]); ++o) {
      if (*o >= num_cells_ || mesh_.global_cell[*o] >= best_global)
        continue;
      const auto l = owned_barycentric(*o, x);
      if (!inside(l))
        continue;
      best = {*o, l};
      best_global = mesh_.global_cell[*o];
      best_is_ghost = false;
    }
    const common::Adjacency& g = ghosts_.node_cells;
    for (const std::int32_t* gc = g.begin(nodes[i]); gc != g.end(nodes[i]); ++gc) {
      if (ghosts_.global_cell[*gc] >= best_global)
        continue;
      if (!inside(ghost_barycentric(*gc, x)))
        continue;
      best_global = ghosts_.global_cell[*gc];
      best_is_ghost = true;
    }
  }
  return best_is_ghost ? NodeLocation{} : best;
}

NodeLocation PointLocator::locate(std::int64_t id, const double* x, LocatorCounters& counters) {
  FSI_ASSERT(id >= 0 && static_cast<std::size_t>(id) < cache_.size(),
             "point locator: node id " << id << " of " << cache_.size());
  Cached& cached = cache_[static_cast<std::size_t>(id)];
  NodeLocation found;
  if (cached.cell >= 0 &&
      distance(dim_, x, cached.x.data()) <= settings_.relocate_distance * diameter_[cached.cell]) {
    ++counters.walks;
    found = walk(cached.cell, x);
  }
  if (found.cell < 0) {
    ++counters.bin_searches;
    found = search_bins(x);
  }
  cached.cell = found.cell;
  std::copy_n(x, dim_, cached.x.begin());
  return found.cell < 0 ? NodeLocation{} : apply_ownership_rule(found, x);
}

NearestCell PointLocator::nearest(const double* x, double max_distance) const {
  NearestCell best;
  best.distance = std::numeric_limits<double>::infinity();
  for (const std::int32_t c : bins_.candidates_within(x, max_distance)) {
    const std::int32_t* nodes = mesh_.local.cell(c);
    const double* v[4] = {};
    for (int i = 0; i <= dim_; ++i) v[i] = mesh_.local.node(nodes[i]);
    const ClosestPoint q = closest_point_in_simplex(dim_, v, x);
    const std::int64_t global = mesh_.global_cell[c];
    if (!(q.distance <= max_distance))
      continue;
    if (q.distance < best.distance || (q.distance == best.distance && global < best.global_cell)) {
      best = {q.distance, global, {c, q.weights}};
    }
  }
  return best;
}

ClosestPoint closest_point_in_simplex(int dim, const double* const* v, const double* x) {
  // The closest point lies in the relative interior of one face (vertex, edge, facet or the cell
  // itself): project onto every face's affine hull and keep the nearest projection that falls
  // inside its face. At most 15 small Gram systems: this runs only for nodes outside the mesh.
  ClosestPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  const int nv = dim + 1;
  for (int mask = 1; mask < (1 << nv); ++mask) {
    int members[4];
    int m = 0;
    for (int i = 0; i < nv; ++i) {
      if (mask & (1 << i))
        members[m++] = i;
    }
    const double* s0 = v[members[0]];
    Eigen::MatrixXd gram(m - 1, m - 1);
    Eigen::VectorXd rhs(m - 1);
    for (int a = 1; a < m; ++a) {
      rhs[a - 1] = 0;
      for (int k = 0; k < dim; ++k) rhs[a - 1] += (x[k] - s0[k]) * (v[members[a]][k] - s0[k]);
      for (int b = 1; b < m; ++b) {
        double g = 0;
        for (int k = 0; k < dim; ++k) g += (v[members[a]][k] - s0[k]) * (v[members[b]][k] - s0[k]);
        gram(a - 1, b - 1) = g;
      }
    }
    const Eigen::VectorXd mu = m > 1 ? Eigen::VectorXd(gram.ldlt().solve(rhs)) : Eigen::VectorXd();
    std::array<double, 4> w{};
    w[members[0]] = 1.0 - mu.sum();
    for (int a = 1; a < m; ++a) w[members[a]] = mu[a - 1];
    bool inside_face = true;
    for (int a = 0; a < m; ++a) inside_face = inside_face && w[members[a]] >= 0.0;
    if (!inside_face)
      continue;
    double q[3] = {0, 0, 0};
    for (int i = 0; i < nv; ++i) {
      for (int k = 0; k < dim; ++k) q[k] += w[i] * v[i][k];
    }
    const double d = distance(dim, x, q);
    if (d < best.distance)
      best = {d, w};
  }
  return best;
}

}  // namespace fsi::coupler::detail
