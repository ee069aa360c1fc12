#pragma once
// What the two programs agree on after each step, besides the fields: write a checkpoint of the
// state after this step, and stop (a SIGINT/SIGTERM to either program). Each program decides for
// itself (common::RunGuard::after_step); the decisions travel with the per-step messages
// (docs/coupling-protocol.md, "Step control") and are ORed, so both programs checkpoint and stop
// after the same step.
#include <cstdint>

namespace fsi::coupler {

struct StepControl {
  bool checkpoint = false;  ///< write a checkpoint of the state after this step
  int stop_signal = 0;      ///< stop after this step (and its checkpoint): the signal, 0: go on

  /// @brief Both decisions: checkpoint if either wants one, stop if either stops (the larger
  /// signal number when both do, as common::stop_requested does across ranks).
  StepControl operator|(const StepControl& other) const {
    return {checkpoint || other.checkpoint,
            stop_signal > other.stop_signal ? stop_signal : other.stop_signal};
  }
  bool operator==(const StepControl&) const = default;

  /// @brief The protocol's u32: bit 0 checkpoint, bits 8-15 the stop signal (0-255).
  std::uint32_t encode() const {
    return (checkpoint ? 1u : 0u) | (static_cast<std::uint32_t>(stop_signal & 0xff) << 8);
  }
  static StepControl decode(std::uint32_t bits) {
    return {(bits & 1u) != 0, static_cast<int>((bits >> 8) & 0xffu)};
  }
};

}  // namespace fsi::coupler
