// Boundary conditions bound to the distributed mesh (see boundary_conditions.hpp for the rules).
#include "fsi/fluid/boundary_state.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/common/reductions.hpp"

namespace fsi::fluid {
namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

double norm(const std::vector<double>& a) {
  return std::sqrt(dot(a, a));
}

bool is_velocity_type(BoundaryType t) {
  return t == BoundaryType::no_slip || t == BoundaryType::velocity;
}
bool is_outlet_type(BoundaryType t) {
  return t == BoundaryType::traction_free || t == BoundaryType::pressure;
}

void check_tag_exists(const common::Mesh& m, const std::string& tag, const std::string& where) {
  if (m.boundary_tags.count(tag) > 0)
    return;
  std::string names;
  for (const auto& [name, id] : m.boundary_tags) names += (names.empty() ? "" : ", ") + name;
  FSI_FAIL(where << ": boundary tag '" << tag << "' is not in the mesh " << m.source
                 << " (it has: " << (names.empty() ? std::string("none") : names) << ")");
}

// The nodes of `mask` not claimed by an earlier condition, which they now belong to (a node keeps
// the first condition that claims it).
std::vector<std::int32_t> claim_nodes(const std::vector<char>& mask, std::vector<char>& claimed) {
  std::vector<std::int32_t> nodes;
  for (std::size_t a = 0; a < mask.size(); ++a) {
    if (mask[a] && !claimed[a]) {
      claimed[a] = 1;
      nodes.push_back(static_cast<std::int32_t>(a));
    }
  }
  return nodes;
}

// The unit direction of a velocity condition: the configured one, else the tag's inward normal
// (minus its outward area-normal).
std::vector<double> velocity_direction(const BoundaryConditionSpec& spec,
                                       const std::vector<double>& area_normal) {
  std::vector<double> d;
  if (spec.direction) {
    d = *spec.direction;
  } else {
    d = area_normal;
    for (double& x : d) x = -x;
  }
  const double dn = norm(d);
  FSI_CHECK(dn > 0, spec.where << ": the direction of the velocity on '" << spec.tag
                               << "' is zero (give a non-zero 'direction')");
  for (double& x : d) x /= dn;
  return d;
}

// The profile of a velocity condition at x: 1 (uniform), or a parabola 4 xi (1 - xi) on each
// tangential axis of the tag's bounding box (the axes with non-zero extent) whose rim is held at
// zero by an earlier condition (free_rim[k] == 0: BoundaryState::free_rim_axes).
class ProfileShape {
 public:
  ProfileShape(VelocityProfile profile, const std::vector<double>& lower,
               const std::vector<double>& upper, const std::vector<double>& free_rim, int dim)
      : profile_(profile), lower_(lower), upper_(upper), free_rim_(free_rim), dim_(dim) {
    for (int k = 0; k < dim_; ++k) extent_max_ = std::max(extent_max_, upper_[k] - lower_[k]);
  }
  double operator()(const double* x) const {
    if (profile_ == VelocityProfile::uniform)
      return 1.0;
    double s = 1.0;
    for (int k = 0; k < dim_; ++k) {
      const double extent = upper_[k] - lower_[k];
      if (extent <= 1e-9 * extent_max_ || free_rim_[static_cast<std::size_t>(k)] > 0)
        continue;
      const double xi = (x[k] - lower_[k]) / extent;
      s *= 4.0 * xi * (1.0 - xi);
    }
    return s;
  }

 private:
  VelocityProfile profile_;
  const std::vector<double>& lower_;
  const std::vector<double>& upper_;
  const std::vector<double>& free_rim_;
  int dim_;
  double extent_max_ = 0;
};

// An orthonormal frame of the slip normals at node a (Gram-Schmidt over the tags in config order;
// a normal (nearly) parallel to one already in the frame is left out). Empty: no slip normal.
std::vector<std::vector<double>> slip_frame(const std::vector<std::vector<double>>& tag_normals,
                                            std::size_t a, int dim) {
  std::vector<std::vector<double>> frame;
  for (const auto& normals : tag_normals) {
    std::vector<double> v(normals.begin() + static_cast<std::ptrdiff_t>(dim * a),
                          normals.begin() + static_cast<std::ptrdiff_t>(dim * (a + 1)));
    const double len = norm(v);
    if (len == 0)
      continue;
    for (double& x : v) x /= len;
    for (const auto& q : frame) {
      const double p = dot(v, q);
      for (int k = 0; k < dim; ++k) v[k] -= p * q[k];
    }
    const double rest = norm(v);
    if (rest < 0.1)
      continue;  // (nearly) parallel to a normal already in the frame
    for (double& x : v) x /= rest;
    frame.push_back(v);
  }
  return frame;
}

}  // namespace

const char* boundary_type_name(BoundaryType type) {
  switch (type) {
    case BoundaryType::no_slip: return "no_slip";
    case BoundaryType::velocity: return "velocity";
    case BoundaryType::slip: return "slip";
    case BoundaryType::traction_free: return "traction_free";
    case BoundaryType::pressure: return "pressure";
  }
  return "?";
}

std::vector<double> BoundaryState::facet_normal(std::int32_t f) const {
  const common::Mesh& m = mesh_.local;
  const std::int32_t* v = m.facet(f);
  std::vector<double> n(static_cast<std::size_t>(dim_), 0.0);
  if (dim_ == 2) {
    const double* p0 = m.node(v[0]);
    const double* p1 = m.node(v[1]);
    n = {p1[1] - p0[1], -(p1[0] - p0[0])};
  } else {
    const double *p0 = m.node(v[0]), *p1 = m.node(v[1]), *p2 = m.node(v[2]);
    const double a[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    const double b[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    n = {0.5 * (a[1] * b[2] - a[2] * b[1]), 0.5 * (a[2] * b[0] - a[0] * b[2]),
         0.5 * (a[0] * b[1] - a[1] * b[0])};
  }
  // Outward: away from the centroid of the cell the facet bounds.
  const std::int32_t* cell = m.cell(facet_cell_[f]);
  double side = 0;
  for (int k = 0; k < dim_; ++k) {
    double centroid = 0, middle = 0;
    for (int a = 0; a <= dim_; ++a) centroid += m.node(cell[a])[k] / (dim_ + 1);
    for (int a = 0; a < dim_; ++a) middle += m.node(v[a])[k] / dim_;
    side += n[static_cast<std::size_t>(k)] * (centroid - middle);
  }
  if (side > 0) {
    for (double& x : n) x = -x;
  }
  return n;
}

std::vector<char> BoundaryState::tag_node_mask(const std::string& tag,
                                               const std::string& where) const {
  const common::Mesh& m = mesh_.local;
  check_tag_exists(m, tag, where);
  std::vector<double> flag(static_cast<std::size_t>(m.num_nodes()), 0.0);
  for (std::int32_t a : m.boundary_nodes(tag)) flag[static_cast<std::size_t>(a)] = 1.0;
  halo_.reverse_sum(flag, 1);  // owners learn about facets that bound other ranks' cells
  halo_.forward(flag, 1);
  std::vector<char> mask(flag.size());
  for (std::size_t a = 0; a < flag.size(); ++a) mask[a] = flag[a] > 0.5;
  return mask;
}

BoundaryState::TagGeometry BoundaryState::tag_geometry(int tag) const {
  const common::Mesh& m = mesh_.local;
  TagGeometry g;
  g.lower.assign(static_cast<std::size_t>(dim_), HUGE_VAL);
  g.upper.assign(static_cast<std::size_t>(dim_), -HUGE_VAL);
  g.area_normal.assign(static_cast<std::size_t>(dim_), 0.0);
  for (std::int32_t f = 0; f < m.num_facets(); ++f) {
    if (m.facet_tag[f] != tag)
      continue;
    ++g.facets;
    const auto n = facet_normal(f);
    for (int k = 0; k < dim_; ++k) {
      g.area_normal[static_cast<std::size_t>(k)] += n[static_cast<std::size_t>(k)];
      for (int a = 0; a < dim_; ++a) {
        const double x = m.node(m.facet(f)[a])[k];
        g.lower[static_cast<std::size_t>(k)] = std::min(g.lower[static_cast<std::size_t>(k)], x);
        g.upper[static_cast<std::size_t>(k)] = std::max(g.upper[static_cast<std::size_t>(k)], x);
      }
    }
  }
  common::global_min_in_place(mesh_.comm, g.lower);
  common::global_max_in_place(mesh_.comm, g.upper);
  common::global_sum_in_place(mesh_.comm, g.area_normal);
  g.facets = common::global_sum(mesh_.comm, g.facets);
  return g;
}

BoundaryState::BoundaryState(const common::DistributedMesh& mesh,
                             std::span<const BoundaryConditionSpec> specs,
                             common::HaloExchange& halo)
    : mesh_(mesh), halo_(halo), dim_(mesh.local.dim) {
  const std::size_t n = static_cast<std::size_t>(mesh.local.num_nodes());
  facet_cell_ = common::facet_to_cell(mesh.local).cell;
  velocity_dirichlet_.assign(n, 0);
  pressure_dirichlet_.assign(n, 0);

  check_conditions_against_mesh(specs);
  bind_velocity_conditions(specs);
  bind_slip_conditions(specs);
  bind_outlets(specs);
  for (const auto& spec : specs) {
    FSI_ASSERT(
        is_velocity_type(spec.type) || spec.type == BoundaryType::slip || is_outlet_type(spec.type),
        "unhandled boundary type");
  }
}

void BoundaryState::check_conditions_against_mesh(
    std::span<const BoundaryConditionSpec> specs) const {
  // Checks every rank makes identically (the tag maps are the input mesh's on every rank).
  const common::Mesh& m = mesh_.local;
  std::set<std::string> seen;
  for (const auto& spec : specs) {
    FSI_CHECK(seen.insert(spec.tag).second,
              spec.where << ": boundary tag '" << spec.tag << "' has two conditions");
    check_tag_exists(m, spec.tag, spec.where);
    if (spec.direction) {
      FSI_CHECK(spec.direction->size() == static_cast<std::size_t>(dim_),
                spec.where << ".direction: " << spec.direction->size() << " components, expected "
                           << dim_ << " (the mesh dimension)");
    }
  }

  // Every boundary tag of the mesh needs a condition: a tag left out would be natural for the
  // velocity (traction-free) and for Phi (no outlet) at once, which no physical boundary is.
  for (const auto& [name, id] : m.boundary_tags) {
    (void)id;
    FSI_CHECK(seen.count(name) > 0,
              m.source << ": boundary tag '" << name << "' has no condition in boundary_conditions "
                       << "(add {tag: " << name << ", type: no_slip | velocity | slip | "
                       << "traction_free | pressure})");
  }
}

BoundaryState::TagGeometry BoundaryState::tag_geometry_with_facets(
    const BoundaryConditionSpec& spec) const {
  const common::Mesh& m = mesh_.local;
  TagGeometry geo = tag_geometry(m.boundary_tag(spec.tag));
  FSI_CHECK(geo.facets > 0, spec.where << ": boundary tag '" << spec.tag
                                       << "' has no facets in the mesh " << m.source);
  return geo;
}

void BoundaryState::bind_velocity_conditions(std::span<const BoundaryConditionSpec> specs) {
  // Velocity Dirichlet: no_slip first, then velocity, each in config order; a node keeps the first.
  for (BoundaryType pass : {BoundaryType::no_slip, BoundaryType::velocity}) {
    for (const auto& spec : specs) {
      if (spec.type != pass)
        continue;
      const auto mask = tag_node_mask(spec.tag, spec.where);
      const TagGeometry geo = tag_geometry_with_facets(spec);
      // Before this condition claims its nodes: which of them earlier conditions hold.
      const std::vector<double> free_rim =
          pass == BoundaryType::velocity && spec.profile == VelocityProfile::parabolic
              ? free_rim_axes(mask, geo)
              : std::vector<double>(static_cast<std::size_t>(dim_), 0.0);
      VelocityGroup group;
      group.nodes = claim_nodes(mask, velocity_dirichlet_);
      if (pass == BoundaryType::velocity && spec.function)
        bind_velocity_function(spec, group);
      else if (pass == BoundaryType::velocity)
        bind_velocity_profile(spec, geo, free_rim, group);
      velocity_groups_.push_back(std::move(group));
    }
  }
}

void BoundaryState::bind_velocity_function(const BoundaryConditionSpec& spec,
                                           VelocityGroup& group) {
  const common::Mesh& m = mesh_.local;
  group.function = spec.function;
  // The speed bound of analytic data is unknown: sample it at the nodes at t = 0.
  double speed = 0, u[3];
  for (std::int32_t a : group.nodes) {
    spec.function(0.0, m.node(a), u);
    double u2 = 0;
    for (int k = 0; k < dim_; ++k) u2 += u[k] * u[k];
    speed = std::max(speed, std::sqrt(u2));
  }
  max_boundary_speed_ = std::max(max_boundary_speed_, common::global_max(mesh_.comm, speed));
}

std::vector<double> BoundaryState::free_rim_axes(const std::vector<char>& mask,
                                                 const TagGeometry& geo) const {
  // A parabola vanishes across an axis only where the tag's rim on that axis is held by a
  // condition applied before it (the no-slip walls an inlet meets): next to a slip wall (the z
  // faces of a slab of a 2D channel) the inflow must not vanish, or the slab's flow would not be
  // the 2D one. An axis with a tag node on either extreme plane that no earlier condition took is
  // left out of the product (1 in the result).
  const common::Mesh& m = mesh_.local;
  std::vector<double> free_rim(static_cast<std::size_t>(dim_), 0.0);
  double extent_max = 0;
  for (int k = 0; k < dim_; ++k) extent_max = std::max(extent_max, geo.upper[k] - geo.lower[k]);
  for (std::size_t a = 0; a < mask.size(); ++a) {
    if (!mask[a] || velocity_dirichlet_[a])
      continue;
    for (int k = 0; k < dim_; ++k) {
      const double x = m.node(static_cast<std::int32_t>(a))[k];
      if (std::min(x - geo.lower[k], geo.upper[k] - x) <= 1e-9 * extent_max)
        free_rim[static_cast<std::size_t>(k)] = 1.0;
    }
  }
  common::global_max_in_place(mesh_.comm, free_rim);
  return free_rim;
}

void BoundaryState::bind_velocity_profile(const BoundaryConditionSpec& spec, const TagGeometry& geo,
                                          const std::vector<double>& free_rim,
                                          VelocityGroup& group) {
  const common::Mesh& m = mesh_.local;
  const std::vector<double> d = velocity_direction(spec, geo.area_normal);
  const ProfileShape shape(spec.profile, geo.lower, geo.upper, free_rim, dim_);
  const double scale = spec.amplitude_kind == VelocityAmplitude::flow_rate
                           ? 1.0 / inflow_flux(spec, d, shape, group.nodes)
                           : 1.0;
  double shape_max = 0;
  group.shape.reserve(group.nodes.size() * static_cast<std::size_t>(dim_));
  for (std::int32_t a : group.nodes) {
    const double s = shape(m.node(a)) * scale;
    shape_max = std::max(shape_max, std::abs(s));
    for (int k = 0; k < dim_; ++k) group.shape.push_back(s * d[static_cast<std::size_t>(k)]);
  }
  group.amplitude = spec.amplitude;
  shape_max = common::global_max(mesh_.comm, shape_max);
  max_boundary_speed_ = std::max(max_boundary_speed_, shape_max * spec.amplitude.max_abs());
}

template <class Shape>
double BoundaryState::inflow_flux(const BoundaryConditionSpec& spec, const std::vector<double>& d,
                                  const Shape& shape,
                                  const std::vector<std::int32_t>& group_nodes) const {
  // Flux of the P1 interpolant of shape * d through the tag: exact for P1 data. Nodes a stronger
  // condition took (the no-slip edge of the inlet) carry zero, as they will.
  const common::Mesh& m = mesh_.local;
  std::vector<char> in_group(static_cast<std::size_t>(m.num_nodes()), 0);
  for (std::int32_t a : group_nodes) in_group[static_cast<std::size_t>(a)] = 1;
  double flux = 0;
  for (std::int32_t f = 0; f < m.num_facets(); ++f) {
    if (m.facet_tag[f] != m.boundary_tag(spec.tag))
      continue;
    const auto nf = facet_normal(f);
    double mean_shape = 0;
    for (int a = 0; a < dim_; ++a)
      mean_shape += in_group[m.facet(f)[a]] ? shape(m.node(m.facet(f)[a])) / dim_ : 0.0;
    flux -= mean_shape * dot(d, nf);  // inward flux: minus the outward normal
  }
  flux = common::global_sum(mesh_.comm, flux);
  FSI_CHECK(std::abs(flux) > 1e-300, spec.where << ": the flow-rate tag '" << spec.tag
                                                << "' has no flux area along its direction (the "
                                                   "velocity is tangential to it)");
  return flux;
}

std::vector<double> BoundaryState::slip_tag_normals(int tag) const {
  // Area-weighted outward normals at the tag's nodes, summed over ranks.
  const common::Mesh& m = mesh_.local;
  std::vector<double> normals(
      static_cast<std::size_t>(m.num_nodes()) * static_cast<std::size_t>(dim_), 0.0);
  for (std::int32_t f = 0; f < m.num_facets(); ++f) {
    if (m.facet_tag[f] != tag)
      continue;
    const auto nf = facet_normal(f);
    for (int a = 0; a < dim_; ++a) {
      for (int k = 0; k < dim_; ++k)
        normals[static_cast<std::size_t>(dim_ * m.facet(f)[a] + k)] += nf[k];
    }
  }
  halo_.reverse_sum(normals, dim_);
  halo_.forward(normals, dim_);
  return normals;
}

void BoundaryState::bind_slip_conditions(std::span<const BoundaryConditionSpec> specs) {
  // Slip: per-node normals of every slip tag, then an orthonormal frame per node when several slip
  // tags meet (an edge of a 3D channel). Velocity-Dirichlet nodes take no slip condition.
  const common::Mesh& m = mesh_.local;
  const std::size_t n = static_cast<std::size_t>(m.num_nodes());
  std::vector<std::vector<double>> tag_normals;
  std::vector<char> slip_mask(n, 0);
  for (const auto& spec : specs) {
    if (spec.type != BoundaryType::slip)
      continue;
    const auto mask = tag_node_mask(spec.tag, spec.where);
    std::vector<double> normals = slip_tag_normals(m.boundary_tag(spec.tag));
    for (std::size_t a = 0; a < n; ++a) slip_mask[a] = slip_mask[a] || mask[a];
    tag_normals.push_back(std::move(normals));
  }
  for (std::size_t a = 0; a < n; ++a) {
    if (!slip_mask[a] || velocity_dirichlet_[a])
      continue;
    const auto frame = slip_frame(tag_normals, a, dim_);
    if (frame.empty())
      continue;
    slip_nodes_.push_back(static_cast<std::int32_t>(a));
    slip_rank_.push_back(static_cast<int>(frame.size()));
    for (int r = 0; r < dim_; ++r) {
      for (int k = 0; k < dim_; ++k) {
        slip_frames_.push_back(r < static_cast<int>(frame.size()) ? frame[r][k] : 0.0);
      }
    }
  }
}

void BoundaryState::bind_outlets(std::span<const BoundaryConditionSpec> specs) {
  // Outlets: Dirichlet for Phi; pressure outlets also add their traction to the momentum.
  for (const auto& spec : specs) {
    if (!is_outlet_type(spec.type))
      continue;
    const auto mask = tag_node_mask(spec.tag, spec.where);
    tag_geometry_with_facets(spec);  // only to refuse a tag without facets
    OutletGroup group;
    group.nodes = claim_nodes(mask, pressure_dirichlet_);
    group.pressure =
        spec.type == BoundaryType::pressure ? spec.amplitude : TimeFunction::constant(0.0);
    if (spec.type == BoundaryType::pressure && spec.amplitude.max_abs() != 0.0)
      add_traction_weights(mesh_.local.boundary_tag(spec.tag), group);
    outlets_.push_back(std::move(group));
    has_outlet_ = true;
  }
}

void BoundaryState::add_traction_weights(int tag, OutletGroup& group) const {
  // int_Gamma N_a n over this rank's facets (unassembled: added before the reverse sum).
  const common::Mesh& m = mesh_.local;
  const std::size_t n = static_cast<std::size_t>(m.num_nodes());
  std::vector<double> weight(n * static_cast<std::size_t>(dim_), 0.0);
  std::vector<char> touched(n, 0);
  for (std::int32_t f = 0; f < m.num_facets(); ++f) {
    if (m.facet_tag[f] != tag)
      continue;
    const auto nf = facet_normal(f);
    for (int a = 0; a < dim_; ++a) {
      const std::int32_t node = m.facet(f)[a];
      touched[static_cast<std::size_t>(node)] = 1;
      for (int k = 0; k < dim_; ++k)
        weight[static_cast<std::size_t>(dim_ * node + k)] += nf[k] / dim_;
    }
  }
  for (std::size_t a = 0; a < n; ++a) {
    if (!touched[a])
      continue;
    group.traction_nodes.push_back(static_cast<std::int32_t>(a));
    for (int k = 0; k < dim_; ++k) group.traction_weight.push_back(weight[dim_ * a + k]);
  }
}

void BoundaryState::apply_velocity(double t, std::span<double> u) const {
  for (const auto& group : velocity_groups_) {
    if (group.function) {
      for (std::int32_t a : group.nodes)
        group.function(t, mesh_.local.node(a), u.data() + dim_ * a);
      continue;
    }
    if (group.shape.empty()) {
      for (std::int32_t a : group.nodes) {
        for (int k = 0; k < dim_; ++k) u[static_cast<std::size_t>(dim_ * a + k)] = 0.0;
      }
      continue;
    }
    const double amplitude = group.amplitude(t);
    for (std::size_t i = 0; i < group.nodes.size(); ++i) {
      double* ua = u.data() + dim_ * group.nodes[i];
      for (int k = 0; k < dim_; ++k) ua[k] = amplitude * group.shape[dim_ * i + k];
    }
  }
}

void BoundaryState::apply_slip(std::span<double> u) const {
  for (std::size_t i = 0; i < slip_nodes_.size(); ++i) {
    double* ua = u.data() + dim_ * slip_nodes_[i];
    const double* frame = slip_frames_.data() + dim_ * dim_ * i;
    for (int r = 0; r < slip_rank_[i]; ++r) {
      double p = 0;
      for (int k = 0; k < dim_; ++k) p += ua[k] * frame[dim_ * r + k];
      for (int k = 0; k < dim_; ++k) ua[k] -= p * frame[dim_ * r + k];
    }
  }
}

void BoundaryState::add_outlet_traction(double t, double density, std::span<double> b) const {
  for (const auto& group : outlets_) {
    if (group.traction_nodes.empty())
      continue;
    const double p = group.pressure(t) / density;
    for (std::size_t i = 0; i < group.traction_nodes.size(); ++i) {
      double* ba = b.data() + dim_ * group.traction_nodes[i];
      for (int k = 0; k < dim_; ++k) ba[k] -= p * group.traction_weight[dim_ * i + k];
    }
  }
}

void BoundaryState::apply_pressure(double t, double density, std::span<double> phi) const {
  for (const auto& group : outlets_) {
    const double p = group.pressure(t) / density;
    for (std::int32_t a : group.nodes) phi[static_cast<std::size_t>(a)] = p;
  }
}

}  // namespace fsi::fluid
