// Participant: this program's communicator and its link to the partner (participant.hpp).
#include "fsi/coupler/participant.hpp"

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "transport/connect.hpp"
#include "transport/link.hpp"
#include "transport/wire.hpp"

namespace fsi::coupler {

Participant::Participant(MPI_Comm world, Side side, const TransportSettings& transport)
    : side_(side), transport_(transport) {
  FSI_CHECK(transport.connect_timeout > 0 && transport.exchange_timeout > 0,
            "transport.connect_timeout and exchange_timeout must be > 0 (got "
                << transport.connect_timeout << ", " << transport.exchange_timeout << ")");
  detail::Connection c;
  switch (transport.kind) {
    case TransportKind::mpmd: c = detail::connect_intercomm(world, side, transport, true); break;
    case TransportKind::split: c = detail::connect_intercomm(world, side, transport, false); break;
    case TransportKind::mpi_port: c = detail::connect_mpi_port(world, side, transport); break;
    case TransportKind::socket: c = detail::connect_socket(world, side, transport); break;
  }
  comm_ = c.comm;
  link_ = std::move(c.link);
}

Participant::~Participant() {
  link_.reset();  // before the communicator: an MPI link may still complete sends
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized && comm_ != MPI_COMM_NULL)
    MPI_Comm_free(&comm_);
}

int Participant::partner_size() const {
  return link_->remote_size();
}

detail::Link& Participant::link() {
  return *link_;
}

void Participant::abort_partner(const std::string& message) noexcept {
  try {
    if (!link_ || told_partner_)
      return;
    told_partner_ = true;
    const detail::Abort abort{side_, static_cast<std::uint32_t>(common::comm_rank(comm_)), message};
    for (int r = 0; r < link_->remote_size(); ++r) {
      link_->send(r, detail::tag_abort, detail::encode_abort(abort));
    }
    link_->try_flush(1.0);
  } catch (...) {
    // Best effort by contract: the link may already be broken.
  }
}

}  // namespace fsi::coupler
