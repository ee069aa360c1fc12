#pragma once
// The message link between the two programs, behind which the transports differ: any local rank
// can send to and receive from any partner rank, messages between one pair of ranks arrive in the
// order they were sent, every wait has a deadline, and an ABORT from any partner rank ends every
// wait with the partner's reason.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/coupler/partner_gone.hpp"  // PartnerStopped, thrown on ABORT
#include "fsi/coupler/settings.hpp"
#include "transport/byte_buffer.hpp"

namespace fsi::coupler::detail {

/// @brief One received message.
struct Message {
  int source = -1;  ///< partner rank
  int tag = 0;
  Bytes payload;
};

class Link {
 public:
  Link(Side local_side, int local_rank) : local_side_(local_side), local_rank_(local_rank) {}
  virtual ~Link() = default;
  Link(const Link&) = delete;
  Link& operator=(const Link&) = delete;
  Link(Link&&) = delete;
  Link& operator=(Link&&) = delete;

  /// @brief Number of ranks of the partner program.
  [[nodiscard]] virtual int remote_size() const = 0;

  /// @brief Queue a message to partner rank dest and return at once; the link keeps the payload
  /// until it has left.
  virtual void send(int dest, int tag, Bytes payload) = 0;

  /// @brief Wait for the next message from each of the partner ranks in sources; result[i] comes
  /// from sources[i].
  ///
  /// Throws fsi::common::Error: when any partner rank sent ABORT (with its message); when the
  /// partner went away (TCP: connection closed); when the messages have not all arrived within
  /// timeout seconds (what names the awaited messages for the error text).
  virtual std::vector<Message> receive(std::span<const int> sources, double timeout,
                                       const std::string& what) = 0;

  /// @brief Wait until every queued message has left; throws on a timeout.
  virtual void flush(double timeout) = 0;

  /// @brief Best effort: like flush, never throws; false when messages are still pending.
  virtual bool try_flush(double timeout) noexcept = 0;

  /// @brief Called by both programs after they exchanged BYE: the partner may now close without
  /// that being an error. MPI links disconnect here (collective with the partner).
  virtual void mark_finished() { finished_ = true; }

  [[nodiscard]] Side local_side() const { return local_side_; }
  [[nodiscard]] Side remote_side() const {
    return local_side_ == Side::fluid ? Side::solid : Side::fluid;
  }
  [[nodiscard]] int local_rank() const { return local_rank_; }
  [[nodiscard]] bool finished() const { return finished_; }

 protected:
  /// @brief Throw the error that an ABORT from partner rank source means.
  [[noreturn]] void throw_partner_abort(int source, std::span<const std::byte> payload) const;
  /// @brief Throw the timeout error for receive().
  [[noreturn]] void throw_timeout(std::span<const int> missing, double timeout,
                                  const std::string& what) const;

 private:
  Side local_side_;
  int local_rank_;
  bool finished_ = false;
};

/// @brief "solid rank 1" / "solid ranks 0, 2, 3" (at most a few listed).
std::string describe_ranks(Side side, std::span<const int> ranks);

}  // namespace fsi::coupler::detail
