// Solid side of the coupling (solid_coupling.hpp; protocol: docs/coupling-protocol.md).
#include "fsi/coupler/solid_coupling.hpp"

#include <algorithm>
#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/coupler/partner_notice.hpp"
#include "protocol/handshake.hpp"
#include "protocol/messages.hpp"
#include "supervision/collective.hpp"
#include "transport/link.hpp"

namespace fsi::coupler {

struct SolidCoupling::State {
  int dim = 0;
  std::vector<std::int64_t> ids;                             ///< global id of each local node
  std::vector<std::pair<std::int64_t, std::int32_t>> order;  ///< (global id, local), sorted
  std::int64_t num_global_nodes = 0;
  int num_fluid = 0;
  std::vector<double> fluid_boxes;     ///< 2*dim per fluid rank: lower then upper corner
  std::vector<double> last_positions;  ///< of the last send(), for error messages
  std::vector<int> fluid_ranks;        ///< 0 .. num_fluid-1
  bool sent = false;
  bool finalized = false;

  std::int32_t local_of(std::int64_t id) const {
    const auto it = std::lower_bound(order.begin(), order.end(), std::make_pair(id, 0));
    return it != order.end() && it->first == id ? it->second : -1;
  }
  bool in_box(int f, const double* x) const {
    const double* lo = fluid_boxes.data() + static_cast<std::size_t>(2 * dim) * f;
    const double* hi = lo + dim;
    for (int k = 0; k < dim; ++k) {
      if (x[k] < lo[k] || x[k] > hi[k])
        return false;
    }
    return true;
  }
  std::string describe_node(std::int32_t i) const {
    std::ostringstream os;
    os << "solid node " << ids[i];
    if (!last_positions.empty()) {
      os << " at (";
      for (int k = 0; k < dim; ++k) os << (k ? ", " : "") << last_positions[dim * i + k];
      os << ")";
    }
    return os.str();
  }
};

namespace {

// Over all solid ranks the ids must be 0 .. N-1, each once. Gathered on rank 0: the solid mesh
// is small (Oks et al. 2022, §2.4, use 1:200) and this runs once.
std::int64_t check_global_ids(MPI_Comm comm, std::span<const std::int64_t> ids) {
  const auto local_count = static_cast<long long>(ids.size());
  long long total = 0;
  MPI_Allreduce(&local_count, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  const int size = common::comm_size(comm);
  std::vector<int> counts(size), offsets(size + 1, 0);
  const int mine = static_cast<int>(ids.size());
  MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  for (int r = 0; r < size; ++r) offsets[r + 1] = offsets[r] + counts[r];
  std::vector<std::int64_t> all(common::comm_rank(comm) == 0 ? offsets[size] : 0);
  MPI_Gatherv(ids.data(), mine, MPI_INT64_T, all.data(), counts.data(), offsets.data(), MPI_INT64_T,
              0, comm);
  detail::on_root_collectively(comm, [&] {
    std::vector<int> seen(static_cast<std::size_t>(total), 0);
    for (const std::int64_t id : all) {
      FSI_CHECK(id >= 0 && id < total, "solid coupling: global node index "
                                           << id << " is outside 0.." << total - 1
                                           << " (the global indices of the " << total
                                           << " solid nodes must be 0..N-1)");
      FSI_CHECK(++seen[id] == 1, "solid coupling: global node index "
                                     << id
                                     << " is listed twice (each solid node must be listed "
                                        "by exactly one solid rank)");
    }
  });
  return total;
}

}  // namespace

SolidCoupling::SolidCoupling(Participant& participant, int dim,
                             std::span<const std::int64_t> global_ids,
                             const SolidCouplingSettings& settings)
    : participant_(participant), state_(std::make_unique<State>()) {
  FSI_CHECK(participant.side() == Side::solid,
            "SolidCoupling needs a Participant created with Side::solid");
  FSI_CHECK(dim == 2 || dim == 3, "solid coupling: dimension must be 2 or 3 (got " << dim << ")");
  const MPI_Comm comm = participant.comm();
  State& s = *state_;
  s.dim = dim;
  s.ids.assign(global_ids.begin(), global_ids.end());
  s.order.reserve(s.ids.size());
  for (std::size_t i = 0; i < s.ids.size(); ++i) {
    s.order.emplace_back(s.ids[i], static_cast<std::int32_t>(i));
  }
  std::sort(s.order.begin(), s.order.end());
  s.num_global_nodes = check_global_ids(comm, global_ids);

  detail::Link& link = participant.link();
  detail::Hello mine;
  mine.side = Side::solid;
  mine.dim = static_cast<std::uint32_t>(dim);
  mine.num_ranks = static_cast<std::uint32_t>(common::comm_size(comm));
  mine.solid_nodes = s.num_global_nodes;
  mine.settings_hash = settings.shared.hash();
  mine.program = settings.program_name;
  mine.settings_text = settings.shared.canonical_text();
  const double timeout = participant.transport().connect_timeout;
  const detail::Hello fluid = detail::exchange_hello(comm, link, mine, timeout);
  detail::check_hellos(fluid, mine);
  s.num_fluid = link.remote_size();
  FSI_CHECK(static_cast<int>(fluid.num_ranks) == s.num_fluid,
            "coupling handshake: the fluid says it has " << fluid.num_ranks << " ranks, the link "
                                                         << s.num_fluid);
  for (int f = 0; f < s.num_fluid; ++f) s.fluid_ranks.push_back(f);

  detail::Bytes boxes;
  detail::on_root_collectively(comm, [&] {
    auto m = link.receive(std::vector<int>{0}, timeout, "the fluid's bounding boxes (BOXES)");
    FSI_CHECK(m[0].tag == detail::tag_boxes,
              "coupling: expected BOXES from the fluid, received " << detail::tag_name(m[0].tag));
    boxes = std::move(m[0].payload);
  });
  s.fluid_boxes.resize(static_cast<std::size_t>(2 * dim) * s.num_fluid);
  if (common::comm_rank(comm) == 0)
    s.fluid_boxes = detail::decode_boxes(boxes, dim, s.num_fluid);
  MPI_Bcast(s.fluid_boxes.data(), static_cast<int>(s.fluid_boxes.size()), MPI_DOUBLE, 0, comm);
}

SolidCoupling::~SolidCoupling() = default;

std::int64_t SolidCoupling::num_global_nodes() const {
  return state_->num_global_nodes;
}
int SolidCoupling::num_fluid_ranks() const {
  return state_->num_fluid;
}

void SolidCoupling::send(std::span<const double> positions, std::span<const double> forces,
                         StepControl control) {
  State& s = *state_;
  const std::size_t m = s.ids.size();
  FSI_CHECK(!s.finalized, "SolidCoupling::send after finalize()");
  FSI_CHECK(!s.sent, "SolidCoupling::send called twice in step "
                         << step_ << " (each send must be followed by receive_velocities)");
  FSI_CHECK(positions.size() == m * s.dim && forces.size() == m * s.dim,
            "SolidCoupling::send: expected " << m * s.dim << " position and force values (" << m
                                             << " nodes x " << s.dim << "), got "
                                             << positions.size() << " and " << forces.size());
  s.last_positions.assign(positions.begin(), positions.end());

  // Route each node to every fluid rank whose box contains it; a node in no box goes to fluid
  // rank 0, which then reports it as outside the fluid mesh.
  std::vector<std::vector<std::int32_t>> to(static_cast<std::size_t>(s.num_fluid));
  for (std::size_t i = 0; i < m; ++i) {
    bool routed = false;
    for (int f = 0; f < s.num_fluid; ++f) {
      if (s.in_box(f, &positions[s.dim * i])) {
        to[f].push_back(static_cast<std::int32_t>(i));
        routed = true;
      }
    }
    if (!routed)
      to[0].push_back(static_cast<std::int32_t>(i));
  }
  detail::Link& link = participant_.link();
  std::vector<std::int64_t> ids;
  std::vector<double> x, f;
  for (int r = 0; r < s.num_fluid; ++r) {
    ids.clear();
    x.clear();
    f.clear();
    for (const std::int32_t i : to[r]) {
      ids.push_back(s.ids[i]);
      x.insert(x.end(), &positions[s.dim * i], &positions[s.dim * i] + s.dim);
      f.insert(f.end(), &forces[s.dim * i], &forces[s.dim * i] + s.dim);
    }
    link.send(r, detail::tag_step, detail::encode_step(step_, ids, x, f, control.encode()));
  }
  s.sent = true;
}

void SolidCoupling::receive_velocities(std::span<double> velocities) {
  tell_partner_on_error(participant_, Teller::first_rank, [&] {
    State& s = *state_;
    const std::size_t m = s.ids.size();
    FSI_CHECK(s.sent, "SolidCoupling::receive_velocities without a send() in step " << step_);
    FSI_CHECK(velocities.size() == m * s.dim, "SolidCoupling::receive_velocities: expected "
                                                  << m * s.dim << " values (" << m << " nodes x "
                                                  << s.dim << "), got " << velocities.size());
    detail::collectively(participant_.comm(), [&] {
      const std::string what = "the velocities of step " + std::to_string(step_);
      const auto messages = participant_.link().receive(
          s.fluid_ranks, participant_.transport().exchange_timeout, what);
      std::vector<int> hits(m, 0);
      StepControl control{};
      for (const detail::Message& msg : messages) {
        const std::string context = "VELOCITY from fluid rank " + std::to_string(msg.source);
        FSI_CHECK(msg.tag != detail::tag_bye, "the fluid finalized the coupling after "
                                                  << step_ << " steps while the solid waited for "
                                                  << what);
        FSI_CHECK(msg.tag == detail::tag_velocity,
                  "coupling: expected VELOCITY, received " << detail::tag_name(msg.tag));
        const detail::NodeBlock block = detail::decode_velocity(msg.payload, s.dim, context);
        FSI_CHECK(block.step == step_,
                  context << " is for step " << block.step << ", expected " << step_);
        control = control | StepControl::decode(block.control);
        for (std::size_t j = 0; j < block.ids.size(); ++j) {
          const std::int32_t i = s.local_of(block.ids[j]);
          FSI_CHECK(i >= 0, context << " carries node " << block.ids[j]
                                    << ", which is not on this solid rank");
          ++hits[i];
          std::copy_n(&block.first[s.dim * j], s.dim, &velocities[s.dim * i]);
        }
      }
      for (std::size_t i = 0; i < m; ++i) {
        FSI_CHECK(hits[i] == 1, "coupling: " << s.describe_node(static_cast<std::int32_t>(i))
                                             << " received " << hits[i]
                                             << " velocities from the fluid (expected exactly 1)");
      }
      partner_control_ = control;
    });
    s.sent = false;
    ++step_;
  });
}

void SolidCoupling::finalize(StepControl control) {
  tell_partner_on_error(participant_, Teller::first_rank, [&] {
    State& s = *state_;
    FSI_CHECK(!s.finalized, "SolidCoupling::finalize called twice");
    FSI_CHECK(!s.sent, "SolidCoupling::finalize between send() and receive_velocities()");
    detail::Link& link = participant_.link();
    detail::collectively(participant_.comm(), [&] {
      for (int f = 0; f < s.num_fluid; ++f)
        link.send(f, detail::tag_bye, detail::encode_bye(step_, control.encode()));
      const auto messages =
          link.receive(s.fluid_ranks, participant_.transport().exchange_timeout, "the fluid's BYE");
      for (const detail::Message& msg : messages) {
        FSI_CHECK(msg.tag == detail::tag_bye, "coupling: the solid finalized after "
                                                  << step_ << " steps but fluid rank " << msg.source
                                                  << " sent " << detail::tag_name(msg.tag)
                                                  << " instead of BYE");
        const std::int64_t steps = detail::decode_bye(msg.payload, "BYE").steps;
        FSI_CHECK(steps == step_, "coupling: the fluid finalized after "
                                      << steps << " steps, the solid after " << step_);
      }
      link.flush(participant_.transport().exchange_timeout);
    });
    link.mark_finished();
    s.finalized = true;
  });
}

}  // namespace fsi::coupler
