// Link over an MPI intercommunicator (mpi_link.hpp).
#include "transport/mpi_link.hpp"

#include <chrono>
#include <limits>
#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/coupler/partner_gone.hpp"
#include "supervision/deadline.hpp"
#include "transport/wire.hpp"

namespace fsi::coupler::detail {
namespace {

// How often a waiting rank checks that the partner's processes still exist.
constexpr auto kLivenessInterval = std::chrono::milliseconds(500);

int rank_in(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

}  // namespace

MpiLink::MpiLink(MPI_Comm intercomm, Side local_side)
    : Link(local_side, rank_in(intercomm)), intercomm_(intercomm) {
  MPI_Comm_remote_size(intercomm_, &remote_size_);
  // Errors on the coupler's own communicator come back as codes (checked below), so that a broken
  // partner gives our message rather than Open MPI's abort.
  MPI_Comm_set_errhandler(intercomm_, MPI_ERRORS_RETURN);
}

MpiLink::~MpiLink() {
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (finalized || intercomm_ == MPI_COMM_NULL)
    return;
  // Error path (a clean end disconnects in mark_finished): never wait for a partner that may be
  // gone. Deliberately leaked, as the program is about to stop: the buffers of sends still in
  // flight, which MPI may read after MPI_Request_free; and the intercommunicator itself, because a
  // freed context id can be reused by the next communicator, which would then receive this link's
  // stale messages (an ABORT the partner sent after we stopped listening).
  static auto* in_flight_forever = new std::list<PendingSend>;
  for (auto& s : sends_) MPI_Request_free(&s.request);
  in_flight_forever->splice(in_flight_forever->end(), sends_);
}

void MpiLink::mark_finished() {
  Link::mark_finished();
  // Both programs are in finalize() after their BYEs: disconnect together now (needed before
  // MPI_Finalize for port-connected jobs), rather than in a destructor that the partner may reach
  // much later or never.
  flush(5.0);
  MPI_Comm_disconnect(&intercomm_);
}

void MpiLink::reap_completed_sends() {
  for (auto it = sends_.begin(); it != sends_.end();) {
    int done = 0;
    MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
    it = done ? sends_.erase(it) : std::next(it);
  }
}

void MpiLink::send(int dest, int tag, Bytes payload) {
  FSI_ASSERT(dest >= 0 && dest < remote_size_, "partner rank " << dest);
  FSI_CHECK(intercomm_ != MPI_COMM_NULL, "the coupling link is already closed (after finalize)");
  FSI_CHECK(payload.size() <= static_cast<std::size_t>(std::numeric_limits<int>::max()),
            "coupling message " << tag_name(tag) << " of " << payload.size()
                                << " bytes exceeds MPI's 2^31-1 byte count");
  reap_completed_sends();
  auto& s = sends_.emplace_back();
  s.payload = std::move(payload);
  const int rc = MPI_Isend(s.payload.data(), static_cast<int>(s.payload.size()), MPI_BYTE, dest,
                           tag, intercomm_, &s.request);
  FSI_CHECK(rc == MPI_SUCCESS, "MPI_Isend of " << tag_name(tag) << " to "
                                               << side_name(remote_side()) << " rank " << dest
                                               << " failed (MPI error " << rc << ")");
}

Message MpiLink::receive_matched(MPI_Message& handle, const MPI_Status& status,
                                 const Deadline& deadline, const std::string& what) {
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  Message m;
  m.source = status.MPI_SOURCE;
  m.tag = status.MPI_TAG;
  m.payload.resize(static_cast<std::size_t>(count));
  // Not MPI_Mrecv: a probe matches on the message's header alone, and a payload above the shared
  // memory transport's eager size is then read from the sender's memory. If the sender is killed
  // in between, that read fails ("Read -1, expected ..., errno = 3" from Open MPI's vader) and a
  // blocking receive never returns (seen on CI: the solid hung after a fluid rank's kill -9).
  // So the transfer is polled, and the partner watched, like the wait for the header.
  MPI_Request request = MPI_REQUEST_NULL;
  int rc = MPI_Imrecv(m.payload.data(), count, MPI_BYTE, &handle, &request);
  FSI_CHECK(rc == MPI_SUCCESS, "MPI_Imrecv from " << side_name(remote_side()) << " rank "
                                                  << m.source << " failed (MPI error " << rc
                                                  << ")");
  // Abandoning the receive on an error: MPI may still write into the buffer, so it must outlive
  // the throw, as the send buffers in ~MpiLink do (moving a vector keeps its storage).
  const auto abandon = [&m] {
    static auto* unfinished_forever = new std::list<Bytes>;
    unfinished_forever->push_back(std::move(m.payload));
  };
  Backoff backoff;
  auto next_liveness_check = Deadline::Clock::now() + kLivenessInterval;
  for (;;) {
    int done = 0;
    rc = MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (rc != MPI_SUCCESS)
      abandon();
    FSI_CHECK(rc == MPI_SUCCESS, "receiving " << tag_name(m.tag) << " from "
                                              << side_name(remote_side()) << " rank " << m.source
                                              << " failed (MPI error " << rc
                                              << "): the partner has probably gone");
    if (done)
      return m;
    try {
      check_partner_processes_if_due(next_liveness_check, what);
    } catch (const PartnerGone&) {
      abandon();
      throw;
    }
    if (deadline.expired()) {
      abandon();
      const int late[] = {m.source};
      throw_timeout(late, deadline.seconds(), what);
    }
    backoff.pause();
  }
}

std::vector<Message> MpiLink::receive(std::span<const int> sources, double timeout,
                                      const std::string& what) {
  FSI_CHECK(intercomm_ != MPI_COMM_NULL, "the coupling link is already closed (after finalize)");
  std::vector<Message> result(sources.size());
  std::vector<bool> have(sources.size(), false);
  std::size_t missing = sources.size();
  const Deadline deadline(timeout);
  Backoff backoff;
  auto next_liveness_check = Deadline::Clock::now();
  while (missing > 0) {
    // An ABORT from any partner rank ends the wait, also from a rank we are not waiting for.
    int flag = 0;
    MPI_Message handle;
    MPI_Status status;
    MPI_Improbe(MPI_ANY_SOURCE, tag_abort, intercomm_, &flag, &handle, &status);
    if (flag) {
      const Message m = receive_matched(handle, status, deadline, what);
      throw_partner_abort(m.source, m.payload);
    }
    bool progressed = false;
    for (std::size_t i = 0; i < sources.size(); ++i) {
      if (have[i])
        continue;
      const int rc = MPI_Improbe(sources[i], MPI_ANY_TAG, intercomm_, &flag, &handle, &status);
      FSI_CHECK(rc == MPI_SUCCESS, "MPI_Improbe on the coupling link failed (MPI error "
                                       << rc << "): the " << side_name(remote_side())
                                       << " program has probably gone");
      if (!flag)
        continue;
      result[i] = receive_matched(handle, status, deadline, what);
      if (result[i].tag == tag_abort)
        throw_partner_abort(result[i].source, result[i].payload);
      have[i] = true;
      --missing;
      progressed = true;
    }
    if (missing == 0)
      break;
    // After the probes: what a partner sent before it died is still taken (and a transfer cut
    // off by its death is then caught in receive_matched).
    check_partner_processes_if_due(next_liveness_check, what);
    if (deadline.expired()) {
      std::vector<int> late;
      for (std::size_t i = 0; i < sources.size(); ++i) {
        if (!have[i])
          late.push_back(sources[i]);
      }
      throw_timeout(late, timeout, what);
    }
    if (!progressed)
      backoff.pause();
  }
  return result;
}

void MpiLink::check_partner_processes_if_due(Deadline::Clock::time_point& next,
                                             const std::string& what) const {
  if (partner_processes_.empty() || Deadline::Clock::now() < next)
    return;
  check_partner_processes(what);
  next = Deadline::Clock::now() + kLivenessInterval;
}

void MpiLink::check_partner_processes(const std::string& what) const {
  for (std::size_t r = 0; r < partner_processes_.size(); ++r) {
    const ProcessId& p = partner_processes_[r];
    if (!process_gone(p))
      continue;
    std::ostringstream message;
    message << "the " << side_name(remote_side()) << " program's rank " << r << " (pid " << p.pid
            << " on " << p.host << ") has ended while the " << side_name(local_side())
            << " waited for " << what << ": it crashed or was killed";
    throw PartnerGone(message.str());
  }
}

void MpiLink::flush(double timeout) {
  FSI_CHECK(try_flush(timeout), "timed out after " << timeout << " s sending " << sends_.size()
                                                   << " coupling message(s) to the "
                                                   << side_name(remote_side())
                                                   << " program: it does not receive them");
}

bool MpiLink::try_flush(double timeout) noexcept {
  const Deadline deadline(timeout);
  Backoff backoff;
  for (;;) {
    reap_completed_sends();
    if (sends_.empty())
      return true;
    if (deadline.expired())
      return false;
    backoff.pause();
  }
}

}  // namespace fsi::coupler::detail
