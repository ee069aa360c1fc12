#pragma once
// The solid program's end of the coupling (Oks et al. 2022, Algorithm 1, eqs. 49-52; Figure 2).
//
//   fsi::coupler::SolidCoupling coupling(me, dim, my_global_node_ids, settings);  // handshake
//   for (step ...) {
//     coupling.send(positions, forces);        // x^n and f^n = f_ext - f_int, one message out
//     coupling.receive_velocities(u_tilde);    // u~ = J u^{n+1} at my nodes, one message in
//     d += dt * u_tilde; forces = ...;          // Algorithm 1, lines 11-13
//   }
//   coupling.finalize();
//
// Arrays are node-major: positions[dim*i + k] is coordinate k of node i, node i being the node
// with global index global_ids[i]. Each solid node is listed by exactly one solid rank, with its
// complete force (a solid code that shares nodes between its partitions sums them first).
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "fsi/coupler/participant.hpp"
#include "fsi/coupler/settings.hpp"
#include "fsi/coupler/step_control.hpp"

namespace fsi::coupler {

/// @brief What the solid program says about itself in the handshake.
struct SolidCouplingSettings {
  std::string program_name = "solid";  ///< shown in error messages on both sides
  SharedSettings shared;               ///< must equal the fluid's (compared by hash)
};

/// @brief Solid side of the coupling: sends node positions and forces, receives velocities.
class SolidCoupling {
 public:
  /// @brief Handshake with the fluid (protocol version, dimension, node counts, settings hash) and
  /// receive the fluid ranks' bounding boxes.
  ///
  /// global_ids: the global indices of this rank's solid nodes; over all solid ranks they must be
  /// 0 .. N-1, each exactly once (checked here). Throws fsi::common::Error on every solid rank when
  /// the handshake finds a mismatch (the fluid stops with the same list) or the ids are not a
  /// permutation, and when the fluid does not answer within transport.connect_timeout.
  /// @note Collective over participant.comm().
  SolidCoupling(Participant& participant, int dim, std::span<const std::int64_t> global_ids,
                const SolidCouplingSettings& settings);
  SolidCoupling(const SolidCoupling&) = delete;
  SolidCoupling& operator=(const SolidCoupling&) = delete;
  ~SolidCoupling();

  /// @brief Send this step's node positions x^n and nodal forces f^n (dim per node each).
  ///
  /// Each node goes only to the fluid ranks whose ghost-extended bounding box contains it (one
  /// message per fluid rank, possibly empty). Returns once the messages are posted; the spans may
  /// be reused at once (they are copied).
  ///
  /// control: the agreed decision (this solid's OR the fluid's partner_control()) for the step
  /// completed before this one; the fluid checkpoints on it.
  void send(std::span<const double> positions, std::span<const double> forces,
            StepControl control = {});

  /// @brief Receive u~ = J u (eqs. 49-50) at this rank's nodes, dim per node.
  ///
  /// Waits for one message from every fluid rank. Throws fsi::common::Error naming the fluid's
  /// reason when the fluid stopped (e.g. a node outside its mesh), on a timeout
  /// (transport.exchange_timeout), or when a node received no velocity or two.
  void receive_velocities(std::span<double> velocities);

  /// @brief The fluid's control from the last receive_velocities(): its decision (checkpoint,
  /// stop) after the step whose velocities these are. The same on every solid rank.
  StepControl partner_control() const { return partner_control_; }

  /// @brief End the coupling: tell every fluid rank (BYE), wait for the fluid's BYE and for every
  /// message to have left. Throws on a timeout.
  /// control: a stop agreed after the last step (sent with BYE, so that the fluid stops too, and
  /// checkpoints when control.checkpoint); {} for the normal end. @note Collective over
  /// participant.comm().
  void finalize(StepControl control = {});

  /// Number of completed send/receive_velocities pairs.
  std::int64_t step() const { return step_; }
  /// Global node count N (over all solid ranks).
  std::int64_t num_global_nodes() const;
  /// Number of fluid ranks.
  int num_fluid_ranks() const;

 private:
  struct State;
  Participant& participant_;
  std::unique_ptr<State> state_;
  std::int64_t step_ = 0;
  StepControl partner_control_{};
};

}  // namespace fsi::coupler
