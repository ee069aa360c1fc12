#pragma once
// Link over an MPI intercommunicator (built by MPI_Intercomm_create for mpmd/split, or by
// MPI_Comm_accept/MPI_Comm_connect for mpi_port). The intercommunicator is the coupler's own, so
// its tags never meet the programs' traffic. Receives probe (MPI_Improbe) with a deadline instead
// of blocking, so a silent partner becomes a timeout error.
#include <mpi.h>

#include <list>

#include "supervision/deadline.hpp"
#include "supervision/process_watch.hpp"
#include "transport/link.hpp"

namespace fsi::coupler::detail {

class MpiLink final : public Link {
 public:
  /// Takes ownership of intercomm.
  MpiLink(MPI_Comm intercomm, Side local_side);
  ~MpiLink() override;

  [[nodiscard]] int remote_size() const override { return remote_size_; }
  void send(int dest, int tag, Bytes payload) override;
  std::vector<Message> receive(std::span<const int> sources, double timeout,
                               const std::string& what) override;
  void flush(double timeout) override;
  bool try_flush(double timeout) noexcept override;
  /// Disconnects from the partner (collective with the partner's own mark_finished).
  void mark_finished() override;

  /// @brief Watch these partner processes while waiting (index = partner rank; see
  /// process_watch.hpp): a vanished one ends the wait with an error.
  void watch_partner_processes(std::vector<ProcessId> processes) {
    partner_processes_ = std::move(processes);
  }

 private:
  struct PendingSend {
    MPI_Request request = MPI_REQUEST_NULL;
    Bytes payload;
  };
  void reap_completed_sends();
  void check_partner_processes(const std::string& what) const;
  /// check_partner_processes when a partner is watched and `next` has come; then moves `next` on.
  void check_partner_processes_if_due(Deadline::Clock::time_point& next,
                                      const std::string& what) const;
  /// Completes a probed receive without blocking: polled until the deadline, the partner watched.
  Message receive_matched(MPI_Message& handle, const MPI_Status& status, const Deadline& deadline,
                          const std::string& what);

  MPI_Comm intercomm_;
  int remote_size_ = 0;
  std::list<PendingSend> sends_;  // std::list: the buffers must not move while in flight
  std::vector<ProcessId> partner_processes_;
};

}  // namespace fsi::coupler::detail
