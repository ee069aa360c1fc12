// Link over TCP (socket_link.hpp).
#include "transport/socket_link.hpp"

#include <poll.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>

#include "fsi/common/error.hpp"
#include "transport/wire.hpp"

namespace fsi::coupler::detail {

SocketLink::SocketLink(std::vector<Socket> connections, Side local_side, int local_rank)
    : Link(local_side, local_rank), peers_(connections.size()) {
  for (std::size_t r = 0; r < connections.size(); ++r) peers_[r].socket = std::move(connections[r]);
}

void SocketLink::send(int dest, int tag, Bytes payload) {
  FSI_ASSERT(dest >= 0 && dest < remote_size(), "partner rank " << dest);
  Peer& peer = peers_[dest];
  Bytes frame = frame_header(tag, payload.size());
  frame.insert(frame.end(), payload.begin(), payload.end());
  peer.out.push_back(std::move(frame));
  write_available(peer);  // most messages leave at once; the rest go in later progress() calls
}

void SocketLink::write_available(Peer& peer) {
  while (!peer.out.empty() && !peer.closed) {
    const Bytes& frame = peer.out.front();
    const ssize_t n = ::send(peer.socket.fd(), frame.data() + peer.out_offset,
                             frame.size() - peer.out_offset, MSG_NOSIGNAL);
    if (n > 0) {
      peer.out_offset += static_cast<std::size_t>(n);
      if (peer.out_offset == frame.size()) {
        peer.out.pop_front();
        peer.out_offset = 0;
      }
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR))
      return;
    peer.closed = true;
    peer.error = errno;
  }
}

void SocketLink::read_available(int rank, Peer& peer) {
  std::byte chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::recv(peer.socket.fd(), chunk, sizeof(chunk), 0);
    if (n > 0) {
      peer.in.insert(peer.in.end(), chunk, chunk + n);
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR))
      break;
    peer.closed = true;
    peer.error = n < 0 ? errno : 0;
    break;
  }
  // Cut the buffer into complete frames.
  std::size_t pos = 0;
  while (peer.in.size() - pos >= frame_header_size) {
    std::int32_t tag = 0;
    std::uint64_t size = 0;
    parse_frame_header(peer.in.data() + pos, tag, size);
    if (peer.in.size() - pos - frame_header_size < size)
      break;
    Message m;
    m.source = rank;
    m.tag = tag;
    const auto* begin = peer.in.data() + pos + frame_header_size;
    m.payload.assign(begin, begin + size);
    peer.inbox.push_back(std::move(m));
    pos += frame_header_size + size;
  }
  peer.in.erase(peer.in.begin(), peer.in.begin() + static_cast<std::ptrdiff_t>(pos));
}

void SocketLink::progress(int timeout_ms) {
  std::vector<pollfd> fds;
  std::vector<int> ranks;
  for (std::size_t r = 0; r < peers_.size(); ++r) {
    const Peer& peer = peers_[r];
    if (peer.closed)
      continue;
    const short events = static_cast<short>(POLLIN | (peer.out.empty() ? 0 : POLLOUT));
    fds.push_back({peer.socket.fd(), events, 0});
    ranks.push_back(static_cast<int>(r));
  }
  if (fds.empty())
    return;
  const int rc = poll(fds.data(), fds.size(), timeout_ms);
  if (rc <= 0)
    return;
  for (std::size_t i = 0; i < fds.size(); ++i) {
    Peer& peer = peers_[ranks[i]];
    if (fds[i].revents & (POLLIN | POLLHUP | POLLERR))
      read_available(ranks[i], peer);
    if (fds[i].revents & POLLOUT)
      write_available(peer);
  }
}

void SocketLink::throw_if_abort_queued() const {
  for (std::size_t r = 0; r < peers_.size(); ++r) {
    for (const Message& m : peers_[r].inbox) {
      if (m.tag == tag_abort)
        throw_partner_abort(static_cast<int>(r), m.payload);
    }
  }
}

void SocketLink::throw_closed(int rank, const std::string& what) {
  // The partner's ranks stop one after the other: its rank 0 may still be sending the reason
  // (ABORT) while another rank's connection is already closed. Give the reason a moment.
  const Deadline grace(1.0);
  while (!grace.expired()) {
    progress(std::min(grace.remaining_ms(), 50));
    throw_if_abort_queued();
  }
  const Peer& peer = peers_[rank];
  FSI_FAIL("the " << side_name(remote_side()) << " program closed the connection ("
                  << side_name(remote_side()) << " rank " << rank
                  << (peer.error ? std::string(": ") + std::strerror(peer.error) : "")
                  << ") while the " << side_name(local_side()) << " waited for " << what
                  << ": it has ended or crashed");
}

std::vector<Message> SocketLink::receive(std::span<const int> sources, double timeout,
                                         const std::string& what) {
  std::vector<Message> result(sources.size());
  std::vector<bool> have(sources.size(), false);
  std::size_t missing = sources.size();
  const Deadline deadline(timeout);
  for (;;) {
    throw_if_abort_queued();  // an ABORT from any partner rank ends the wait
    for (std::size_t i = 0; i < sources.size(); ++i) {
      if (have[i])
        continue;
      Peer& peer = peers_[sources[i]];
      if (!peer.inbox.empty()) {
        result[i] = std::move(peer.inbox.front());
        peer.inbox.pop_front();
        have[i] = true;
        --missing;
      } else if (peer.closed) {
        throw_closed(sources[i], what);
      }
    }
    if (missing == 0)
      return result;
    if (deadline.expired()) {
      std::vector<int> late;
      for (std::size_t i = 0; i < sources.size(); ++i) {
        if (!have[i])
          late.push_back(sources[i]);
      }
      throw_timeout(late, timeout, what);
    }
    progress(std::min(deadline.remaining_ms(), 100));
  }
}

bool SocketLink::sends_pending() const {
  for (const Peer& peer : peers_) {
    if (!peer.out.empty() && !peer.closed)
      return true;
  }
  return false;
}

void SocketLink::flush(double timeout) {
  FSI_CHECK(try_flush(timeout),
            "timed out after " << timeout << " s sending coupling messages to the "
                               << side_name(remote_side()) << " program: it does not read them");
  for (std::size_t r = 0; r < peers_.size(); ++r) {
    FSI_CHECK(peers_[r].out.empty(), "the " << side_name(remote_side())
                                            << " program closed the connection ("
                                            << side_name(remote_side()) << " rank " << r
                                            << ") before it received every message");
  }
}

bool SocketLink::try_flush(double timeout) noexcept {
  try {
    const Deadline deadline(timeout);
    while (sends_pending()) {
      if (deadline.expired())
        return false;
      progress(std::min(deadline.remaining_ms(), 100));
    }
    return true;
  } catch (...) {
    return false;  // a corrupt incoming frame must not stop an abort from going out
  }
}

}  // namespace fsi::coupler::detail
