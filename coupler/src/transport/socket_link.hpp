#pragma once
// Link over TCP: one connection per partner rank (made by connect_socket.cpp). A single progress
// loop (poll) reads every connection and drains every send queue at once, so two programs that
// both send large messages can never block each other on full kernel buffers.
#include <deque>
#include <vector>

#include "transport/link.hpp"
#include "transport/socket_io.hpp"

namespace fsi::coupler::detail {

class SocketLink final : public Link {
 public:
  /// connections[r] is the connection to partner rank r.
  SocketLink(std::vector<Socket> connections, Side local_side, int local_rank);
  ~SocketLink() override = default;

  [[nodiscard]] int remote_size() const override { return static_cast<int>(peers_.size()); }
  void send(int dest, int tag, Bytes payload) override;
  std::vector<Message> receive(std::span<const int> sources, double timeout,
                               const std::string& what) override;
  void flush(double timeout) override;
  bool try_flush(double timeout) noexcept override;

 private:
  struct Peer {
    Socket socket;
    Bytes in;                    ///< received bytes not yet parsed into frames
    std::deque<Message> inbox;   ///< complete frames, in arrival order
    std::deque<Bytes> out;       ///< frames (header + payload) waiting to be written
    std::size_t out_offset = 0;  ///< bytes of out.front() already written
    bool closed = false;         ///< the partner closed (or reset) the connection
    int error = 0;               ///< errno of a failed read/write, 0 on an orderly close
  };
  /// Wait up to timeout_ms for readiness, then read and write whatever can be.
  void progress(int timeout_ms);
  void read_available(int rank, Peer& peer);
  void write_available(Peer& peer);
  bool sends_pending() const;
  void throw_if_abort_queued() const;
  [[noreturn]] void throw_closed(int rank, const std::string& what);

  std::vector<Peer> peers_;
};

}  // namespace fsi::coupler::detail
