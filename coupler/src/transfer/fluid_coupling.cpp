// Fluid side of the coupling (fluid_coupling.hpp; protocol: docs/coupling-protocol.md).
#include "fsi/coupler/fluid_coupling.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

#include "fsi/common/error.hpp"
#include "fsi/common/halo_exchange.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/coupler/partner_notice.hpp"
#include "protocol/handshake.hpp"
#include "protocol/messages.hpp"
#include "supervision/collective.hpp"
#include "transfer/ghost_cells.hpp"
#include "transfer/point_locator.hpp"
#include "transfer/unowned_nodes.hpp"
#include "transport/link.hpp"

namespace fsi::coupler {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One solid node as received in a step.
struct Incoming {
  std::int64_t id;
  int source;          ///< solid rank that sent it
  std::size_t offset;  ///< into the message's arrays, in values (dim per node)
  int message;         ///< index of the message
};

}  // namespace

struct FluidCoupling::State {
  int dim = 0;
  MPI_Comm comm = MPI_COMM_NULL;  ///< private duplicate of the fluid's communicator
  std::int64_t num_solid = 0;
  std::vector<int> solid_ranks;
  LocationSettings location;
  detail::GhostCells ghosts;
  std::unique_ptr<detail::PointLocator> locator;
  std::unique_ptr<common::HaloExchange> halo;
  bool have_step = false;  ///< received, velocities not yet sent

  // The solid nodes this rank owns in the current step, ascending global id.
  std::vector<std::int64_t> ids;
  std::vector<int> source;         ///< solid rank of each
  std::vector<std::int32_t> cell;  ///< owned local cell of each
  std::vector<double> weights;     ///< (dim+1) N_i(x) per node
  std::vector<double> positions;   ///< dim per node
  std::vector<double> forces;      ///< dim per node

  ~State() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized && comm != MPI_COMM_NULL)
      MPI_Comm_free(&comm);
  }

  void clear_step() {
    ids.clear();
    source.clear();
    cell.clear();
    weights.clear();
    positions.clear();
    forces.clear();
  }
  void add_owned(std::int64_t id, int src, const detail::NodeLocation& loc, const double* x,
                 const double* f) {
    ids.push_back(id);
    source.push_back(src);
    cell.push_back(loc.cell);
    weights.insert(weights.end(), loc.weights.begin(), loc.weights.begin() + dim + 1);
    positions.insert(positions.end(), x, x + dim);
    forces.insert(forces.end(), f, f + dim);
  }
};

namespace {

// This rank's box for the solid's routing: the owned cells' box, enlarged by what the location
// tolerance (and the nearest policy) accepts outside a cell. Empty rank: lower > upper.
std::vector<double> routing_box(const detail::PointLocator& locator, int dim,
                                const LocationSettings& location) {
  std::vector<double> box(static_cast<std::size_t>(2 * dim));
  const auto& lo = locator.bins().lower();
  const auto& hi = locator.bins().upper();
  double margin = 2 * location.barycentric_tolerance * locator.max_cell_diameter();
  if (location.outside == OutsidePolicy::nearest)
    margin += location.outside_distance;
  for (int k = 0; k < dim; ++k) {
    box[k] = lo[k] - margin;
    box[dim + k] = hi[k] + margin;
  }
  return box;
}

}  // namespace

FluidCoupling::FluidCoupling(Participant& participant, const common::DistributedMesh& mesh,
                             const FluidCouplingSettings& settings)
    : participant_(participant), mesh_(mesh), state_(std::make_unique<State>()) {
  FSI_CHECK(participant.side() == Side::fluid,
            "FluidCoupling needs a Participant created with Side::fluid");
  FSI_CHECK(mesh.local.cell_type == common::CellType::tri3 ||
                mesh.local.cell_type == common::CellType::tet4,
            "fluid coupling: the fluid mesh must be P1 (tri3 or tet4), got "
                << common::cell_type_name(mesh.local.cell_type));
  FSI_CHECK(settings.location.barycentric_tolerance >= 0 &&
                settings.location.relocate_distance >= 0 && settings.location.outside_distance >= 0,
            "fluid coupling: location tolerances must be >= 0");
  int same_group = MPI_UNEQUAL;
  MPI_Comm_compare(mesh.comm, participant.comm(), &same_group);
  FSI_CHECK(same_group != MPI_UNEQUAL,
            "fluid coupling: the mesh is distributed over another communicator than the "
            "participant's (distribute the fluid mesh over participant.comm())");
  State& s = *state_;
  s.dim = mesh.local.dim;
  s.location = settings.location;
  MPI_Comm_dup(participant.comm(), &s.comm);
  const MPI_Comm comm = participant.comm();
  detail::Link& link = participant.link();
  const double timeout = participant.transport().connect_timeout;

  detail::Hello mine;
  mine.side = Side::fluid;
  mine.dim = static_cast<std::uint32_t>(s.dim);
  mine.num_ranks = static_cast<std::uint32_t>(common::comm_size(comm));
  mine.solid_nodes = settings.expected_solid_nodes;
  mine.fluid_nodes = mesh.num_global_nodes;
  mine.fluid_cells = mesh.num_global_cells;
  mine.settings_hash = settings.shared.hash();
  mine.program = settings.program_name;
  mine.settings_text = settings.shared.canonical_text();
  const detail::Hello solid = detail::exchange_hello(comm, link, mine, timeout);
  detail::check_hellos(mine, solid);
  s.num_solid = solid.solid_nodes;
  for (int r = 0; r < link.remote_size(); ++r) s.solid_ranks.push_back(r);

  s.ghosts = detail::exchange_ghost_cells(mesh, s.comm);
  s.locator = std::make_unique<detail::PointLocator>(mesh, s.ghosts, s.location, s.num_solid);
  s.halo = std::make_unique<common::HaloExchange>(mesh.halo);

  const std::vector<double> box = routing_box(*s.locator, s.dim, s.location);
  const int size = common::comm_size(comm);
  std::vector<double> boxes(static_cast<std::size_t>(2 * s.dim) * size);
  MPI_Gather(box.data(), 2 * s.dim, MPI_DOUBLE, boxes.data(), 2 * s.dim, MPI_DOUBLE, 0, comm);
  if (common::comm_rank(comm) == 0)
    link.send(0, detail::tag_boxes, detail::encode_boxes(s.dim, boxes));
}

FluidCoupling::~FluidCoupling() = default;

std::span<const std::int64_t> FluidCoupling::owned_solid_nodes() const {
  return state_->ids;
}
std::span<const double> FluidCoupling::owned_solid_positions() const {
  return state_->positions;
}
std::span<const double> FluidCoupling::owned_solid_forces() const {
  return state_->forces;
}
std::int64_t FluidCoupling::num_solid_nodes() const {
  return state_->num_solid;
}

bool FluidCoupling::receive() {
  return tell_partner_on_error(participant_, Teller::first_rank, [&] {
    State& s = *state_;
    FSI_CHECK(!finalized_ && !solid_finalized_, "FluidCoupling::receive after the coupling ended");
    FSI_CHECK(!s.have_step, "FluidCoupling::receive called twice in step "
                                << step_ << " (each receive must be followed by send_velocities)");
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<detail::NodeBlock> blocks;
    bool bye = false;
    StepControl control{};
    detail::collectively(participant_.comm(), [&] {
      const std::string what = "the positions and forces of step " + std::to_string(step_);
      const auto messages = participant_.link().receive(
          s.solid_ranks, participant_.transport().exchange_timeout, what);
      std::size_t byes = 0;
      for (const auto& m : messages) byes += m.tag == detail::tag_bye ? 1 : 0;
      FSI_CHECK(byes == 0 || byes == messages.size(),
                "coupling: some solid ranks finalized and others sent step " << step_);
      bye = byes > 0;
      for (const auto& m : messages) {
        const std::string context =
            std::string(detail::tag_name(m.tag)) + " from solid rank " + std::to_string(m.source);
        if (bye) {
          const detail::Bye b = detail::decode_bye(m.payload, context);
          FSI_CHECK(b.steps == step_, "coupling: the solid finalized after "
                                          << b.steps << " steps, the fluid received " << step_);
          control = control | StepControl::decode(b.control);
          continue;
        }
        FSI_CHECK(m.tag == detail::tag_step,
                  "coupling: expected STEP, received " << detail::tag_name(m.tag));
        blocks.push_back(detail::decode_step(m.payload, s.dim, context));
        control = control | StepControl::decode(blocks.back().control);
        FSI_CHECK(blocks.back().step == step_,
                  context << " is for step " << blocks.back().step << ", expected " << step_);
      }
    });
    timings_.receive += seconds_since(t0);
    partner_control_ = control;
    if (bye) {
      solid_finalized_ = true;
      return false;
    }
    const auto t1 = std::chrono::steady_clock::now();
    locate(blocks);
    timings_.locate += seconds_since(t1);
    s.have_step = true;
    ++step_;
    return true;
  });
}

void FluidCoupling::locate(const std::vector<detail::NodeBlock>& blocks) {
  State& s = *state_;
  const int dim = s.dim;
  std::vector<Incoming> incoming;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    for (std::size_t j = 0; j < blocks[b].ids.size(); ++j) {
      incoming.push_back({blocks[b].ids[j], s.solid_ranks[b], j * dim, static_cast<int>(b)});
    }
  }
  // Ascending global id: the order of spreading sums, so results do not depend on arrival order.
  // (A solid sends the same ids every step, usually ascending already: check before sorting.)
  const auto by_id = [](const Incoming& a, const Incoming& b) { return a.id < b.id; };
  if (!std::is_sorted(incoming.begin(), incoming.end(), by_id))
    std::sort(incoming.begin(), incoming.end(), by_id);
  bool ids_ok = true;
  std::string id_error;
  for (std::size_t i = 0; i < incoming.size() && ids_ok; ++i) {
    if (incoming[i].id < 0 || incoming[i].id >= s.num_solid ||
        (i > 0 && incoming[i].id == incoming[i - 1].id)) {
      ids_ok = false;
      id_error = "coupling: solid node " + std::to_string(incoming[i].id) +
                 " is out of range or was sent by two solid ranks";
    }
  }
  common::collective_check(s.comm, ids_ok, id_error);

  s.clear_step();
  detail::LocatorCounters counters;
  std::vector<detail::NodeLocation> found(incoming.size());
  std::int64_t owned = 0;
  for (std::size_t i = 0; i < incoming.size(); ++i) {
    const Incoming& n = incoming[i];
    found[i] = s.locator->locate(n.id, &blocks[n.message].first[n.offset], counters);
    owned += found[i].cell >= 0 ? 1 : 0;
  }
  timings_.walks += counters.walks;
  timings_.bin_searches += counters.bin_searches;
  std::int64_t total_owned = owned;
  MPI_Allreduce(MPI_IN_PLACE, &total_owned, 1, MPI_INT64_T, MPI_SUM, s.comm);
  FSI_ASSERT(total_owned <= s.num_solid, total_owned << " owned solid nodes of " << s.num_solid);

  if (total_owned < s.num_solid) {
    // Rare path: some nodes are in no cell of any rank (outside the mesh, or in a hole).
    std::vector<detail::ReceivedNode> report(incoming.size());
    std::vector<detail::NearestCell> nearest(incoming.size());
    for (std::size_t i = 0; i < incoming.size(); ++i) {
      const Incoming& n = incoming[i];
      const double* x = &blocks[n.message].first[n.offset];
      report[i].id = n.id;
      report[i].owned = found[i].cell >= 0;
      report[i].distance = std::numeric_limits<double>::infinity();
      std::copy_n(x, dim, report[i].x);
      if (!report[i].owned && s.location.outside == OutsidePolicy::nearest) {
        nearest[i] = s.locator->nearest(x, s.location.outside_distance);
        if (nearest[i].location.cell >= 0) {
          report[i].distance = nearest[i].distance;
          report[i].global_cell = nearest[i].global_cell;
        }
      }
    }
    for (const std::size_t i :
         detail::resolve_unowned(s.comm, dim, report, s.location, s.num_solid)) {
      found[i] = nearest[i].location;
    }
  }
  for (std::size_t i = 0; i < incoming.size(); ++i) {
    if (found[i].cell < 0)
      continue;
    const Incoming& n = incoming[i];
    s.add_owned(n.id, n.source, found[i], &blocks[n.message].first[n.offset],
                &blocks[n.message].second[n.offset]);
  }
}

void FluidCoupling::spread(std::span<double> force) {
  State& s = *state_;
  const int dim = s.dim;
  FSI_CHECK(s.have_step, "FluidCoupling::spread without a received step");
  const std::size_t expected = static_cast<std::size_t>(mesh_.num_local_nodes()) * dim;
  FSI_CHECK(force.size() == expected, "FluidCoupling::spread: force has "
                                          << force.size() << " values, expected " << expected
                                          << " (" << mesh_.num_local_nodes() << " local nodes x "
                                          << dim << ")");
  const auto t0 = std::chrono::steady_clock::now();
  std::fill(force.begin(), force.end(), 0.0);
  // f_b = sum_A S_bA f_A with S = J^T (eqs. 51-52): node A adds N_b(x_A) f_A to each vertex b of
  // its cell. Sum N_b = 1, so the total force is conserved.
  for (std::size_t j = 0; j < s.ids.size(); ++j) {
    const std::int32_t* vertices = mesh_.local.cell(s.cell[j]);
    const double* w = &s.weights[j * (dim + 1)];
    const double* f = &s.forces[j * dim];
    for (int i = 0; i <= dim; ++i) {
      double* fb = &force[static_cast<std::size_t>(vertices[i]) * dim];
      for (int k = 0; k < dim; ++k) fb[k] += w[i] * f[k];
    }
  }
  s.halo->reverse_sum(force, dim);
  std::fill(force.begin() + static_cast<std::ptrdiff_t>(mesh_.num_owned_nodes) * dim, force.end(),
            0.0);
  timings_.spread += seconds_since(t0);
}

void FluidCoupling::interpolate(std::span<const double> velocity, std::span<double> out) const {
  const State& s = *state_;
  const int dim = s.dim;
  FSI_CHECK(s.have_step, "FluidCoupling::interpolate without a received step");
  const std::size_t expected = static_cast<std::size_t>(mesh_.num_local_nodes()) * dim;
  FSI_CHECK(velocity.size() == expected, "FluidCoupling: velocity has "
                                             << velocity.size() << " values, expected " << expected
                                             << " (" << mesh_.num_local_nodes() << " local nodes x "
                                             << dim << ")");
  FSI_CHECK(out.size() == s.ids.size() * dim, "FluidCoupling::interpolate: out has "
                                                  << out.size() << " values, expected "
                                                  << s.ids.size() * dim);
  // u~_A = sum_b J_Ab u_b with J_Ab = N_b(x_A) (eqs. 49-50).
  for (std::size_t j = 0; j < s.ids.size(); ++j) {
    const std::int32_t* vertices = mesh_.local.cell(s.cell[j]);
    const double* w = &s.weights[j * (dim + 1)];
    double* u = &out[j * dim];
    for (int k = 0; k < dim; ++k) u[k] = 0.0;
    for (int i = 0; i <= dim; ++i) {
      const double* ub = &velocity[static_cast<std::size_t>(vertices[i]) * dim];
      for (int k = 0; k < dim; ++k) u[k] += w[i] * ub[k];
    }
  }
}

void FluidCoupling::send_velocities(std::span<const double> velocity, StepControl control) {
  State& s = *state_;
  const int dim = s.dim;
  FSI_CHECK(s.have_step, "FluidCoupling::send_velocities without a received step");
  auto t0 = std::chrono::steady_clock::now();
  std::vector<double> values(s.ids.size() * dim);
  interpolate(velocity, values);
  timings_.interpolate += seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  // One message per solid rank, with the nodes it sent that this rank owns (ascending id).
  std::vector<std::vector<std::int64_t>> ids(s.solid_ranks.size());
  std::vector<std::vector<double>> u(s.solid_ranks.size());
  for (std::size_t j = 0; j < s.ids.size(); ++j) {
    ids[s.source[j]].push_back(s.ids[j]);
    u[s.source[j]].insert(u[s.source[j]].end(), &values[j * dim], &values[j * dim] + dim);
  }
  detail::Link& link = participant_.link();
  for (const int r : s.solid_ranks) {
    link.send(r, detail::tag_velocity,
              detail::encode_velocity(step_ - 1, ids[r], u[r], control.encode()));
  }
  s.have_step = false;
  timings_.send += seconds_since(t0);
}

void FluidCoupling::finalize() {
  tell_partner_on_error(participant_, Teller::first_rank, [&] {
    State& s = *state_;
    FSI_CHECK(!finalized_, "FluidCoupling::finalize called twice");
    FSI_CHECK(!s.have_step, "FluidCoupling::finalize between receive() and send_velocities()");
    detail::Link& link = participant_.link();
    detail::collectively(participant_.comm(), [&] {
      if (!solid_finalized_) {
        const auto messages = link.receive(s.solid_ranks, participant_.transport().exchange_timeout,
                                           "the solid's BYE");
        for (const auto& m : messages) {
          FSI_CHECK(m.tag == detail::tag_bye, "coupling: the fluid finalized after "
                                                  << step_ << " steps but solid rank " << m.source
                                                  << " sent " << detail::tag_name(m.tag)
                                                  << " (the solid goes on stepping)");
        }
      }
      for (const int r : s.solid_ranks) link.send(r, detail::tag_bye, detail::encode_bye(step_));
      link.flush(participant_.transport().exchange_timeout);
    });
    solid_finalized_ = true;
    link.mark_finished();
    finalized_ = true;
  });
}

}  // namespace fsi::coupler
