#pragma once
// The fluid program's end of the coupling (Oks et al. 2022, Algorithm 1 and eqs. 49-52; Figure 2).
//
//   fsi::coupler::FluidCoupling coupling(me, mesh, settings);   // handshake, boxes, ghost cells
//   while (coupling.receive()) {            // x^n, f^n from the solid; locate (cached)
//     coupling.spread(force);               // f_f = S f_s = J^T f_s (eqs. 51-52), halo-summed
//     ... advance Navier-Stokes with force -> u^{n+1}, ghosts up to date ...
//     coupling.send_velocities(u);          // u~ = J u^{n+1} (eqs. 49-50) back to the solid
//   }                                       // receive() is false once the solid has finalized
//   coupling.finalize();
//
// Fields are node-major over the DistributedMesh's local nodes (owned, then ghosts):
// u[dim*i + k] is component k at local node i.
//
// Halo sum: spread() does the reverse halo sum itself (common's HaloExchange on mesh.halo), so the
// caller receives complete nodal forces on its owned nodes. Interpolation reads the local nodes of
// owned cells, ghosts included, so the caller must pass a velocity whose ghosts are up to date.
//
// Ownership: each solid node belongs to exactly one fluid rank - the owner of the cell it is in;
// a node on a face, edge or vertex shared by several cells belongs to the cell with the smallest
// global index, a rule every rank evaluates identically on the same data (cells owned by
// neighbouring ranks are copied once, at construction, for this purpose).
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fsi/common/distributed_mesh.hpp"
#include "fsi/coupler/participant.hpp"
#include "fsi/coupler/settings.hpp"
#include "fsi/coupler/step_control.hpp"

namespace fsi::coupler {

namespace detail {
struct NodeBlock;
}

/// @brief What the fluid program says about itself in the handshake, and how it locates nodes.
struct FluidCouplingSettings {
  std::string program_name = "fluid";  ///< shown in error messages on both sides
  SharedSettings shared;               ///< must equal the solid's (compared by hash)
  LocationSettings location;
  /// When >= 0, the solid's global node count must equal it (a handshake check); -1 accepts any.
  std::int64_t expected_solid_nodes = -1;
};

/// @brief Seconds spent in each phase, accumulated over the steps (this rank).
struct FluidCouplingTimings {
  double receive = 0;             ///< waiting for and unpacking the solid's messages
  double locate = 0;              ///< point location, ownership, outside-node check
  double spread = 0;              ///< f = J^T f_s and its reverse halo sum
  double interpolate = 0;         ///< u~ = J u
  double send = 0;                ///< packing and posting the velocity messages
  std::int64_t walks = 0;         ///< nodes found by walking from their cached cell
  std::int64_t bin_searches = 0;  ///< nodes looked up afresh in the spatial bins
};

/// @brief Fluid side of the coupling: receives solid positions and forces, spreads the forces,
/// interpolates the velocity and sends it back.
class FluidCoupling {
 public:
  /// @brief Handshake with the solid, send this rank's ghost-extended bounding box, copy the
  /// neighbouring ranks' cells around shared nodes, build the spatial bins.
  ///
  /// mesh must be P1 (tri3 or tet4) and stay alive, unchanged, as long as this object. Throws
  /// fsi::common::Error on every fluid rank on a handshake mismatch (the solid stops with the same
  /// list of differences) or when the solid does not answer within transport.connect_timeout.
  /// @note Collective over participant.comm(), which must be mesh.comm's group.
  FluidCoupling(Participant& participant, const common::DistributedMesh& mesh,
                const FluidCouplingSettings& settings);
  FluidCoupling(const FluidCoupling&) = delete;
  FluidCoupling& operator=(const FluidCoupling&) = delete;
  ~FluidCoupling();

  /// @brief Receive this step's solid positions x^n and forces f^n, and locate the nodes.
  ///
  /// Returns false (and locates nothing) when the solid has finalized instead of sending a step.
  /// Throws fsi::common::Error on every fluid rank, and stops the solid with the same message, when
  /// a node lies outside the fluid mesh (naming the node and its position; see
  /// LocationSettings::outside), and on a timeout (transport.exchange_timeout).
  /// @note Collective over participant.comm().
  bool receive();

  /// @brief Spread the solid forces to the fluid nodes: f_b = sum_A N_b(x_A) f_A (eqs. 51-52).
  ///
  /// force has dim entries per local node and is overwritten: after a reverse halo sum the owned
  /// entries hold the complete nodal force and the ghost entries zero, so the sum of force over
  /// the owned nodes of all ranks equals the total solid force to round-off. Call after receive()
  /// returned true.
  /// @note Collective over participant.comm() (the halo sum).
  void spread(std::span<double> force);

  /// @brief Interpolate u at the solid nodes, u~_A = sum_b N_b(x_A) u_b (eqs. 49-50), and send each
  /// solid rank the values of its nodes (one message per solid rank, possibly empty).
  ///
  /// velocity has dim entries per local node, ghosts up to date. The positions are those of the
  /// last receive() (Algorithm 1: J is evaluated at x^n, applied to u^{n+1}).
  ///
  /// control: the fluid's decision after this step (checkpoint, stop), which the solid ORs with
  /// its own and returns with the next STEP or BYE (partner_control()).
  void send_velocities(std::span<const double> velocity, StepControl control = {});

  /// @brief The solid's control from the last receive(): the agreed decision (fluid's OR solid's)
  /// for the step completed before it. A stop arrives with the solid's BYE (receive() false).
  StepControl partner_control() const { return partner_control_; }

  /// @brief Interpolate without sending (u~ for this rank's owned solid nodes, in the order of
  /// owned_solid_nodes()); for diagnostics and tests.
  void interpolate(std::span<const double> velocity, std::span<double> out) const;

  /// @brief End the coupling: wait for the solid's BYE (unless receive() already returned false),
  /// answer with BYE, complete every send. Throws on a timeout or when the solid sent another step.
  /// @note Collective over participant.comm().
  void finalize();

  /// Number of steps received.
  std::int64_t step() const { return step_; }
  /// Global indices of the solid nodes this rank owns in the current step, ascending.
  std::span<const std::int64_t> owned_solid_nodes() const;
  /// Positions (dim per node) of the owned solid nodes, in the order of owned_solid_nodes().
  std::span<const double> owned_solid_positions() const;
  /// Forces (dim per node) of the owned solid nodes, in the order of owned_solid_nodes().
  std::span<const double> owned_solid_forces() const;
  /// Global node count of the solid (from the handshake).
  std::int64_t num_solid_nodes() const;
  const FluidCouplingTimings& timings() const { return timings_; }

 private:
  struct State;
  void locate(const std::vector<detail::NodeBlock>& blocks);

  Participant& participant_;
  const common::DistributedMesh& mesh_;
  std::unique_ptr<State> state_;
  FluidCouplingTimings timings_;
  std::int64_t step_ = 0;
  bool solid_finalized_ = false;
  StepControl partner_control_{};
  bool finalized_ = false;
};

}  // namespace fsi::coupler
