#pragma once
// What every link knows of the coupling protocol (docs/coupling-protocol.md): the message tags and
// their names, the protocol version, and the ABORT message. They sit with the transports because a
// link reads the tag of every message (an ABORT from any partner rank ends every wait, link.hpp)
// and names it in its errors, and the TCP set-up frames carry the version; the bodies of the other
// messages are the protocol layer's (protocol/messages.hpp).
#include <cstdint>
#include <span>
#include <string>

#include "fsi/coupler/settings.hpp"
#include "transport/byte_buffer.hpp"

namespace fsi::coupler::detail {

/// Version of the message layout; both sides must speak the same one.
/// 2: STEP, VELOCITY and BYE end with a u32 step control (checkpoint/stop agreement).
/// 3: PROCESSES (partner liveness) is exchanged on mpmd and split too, not only on mpi-port.
inline constexpr std::uint32_t protocol_version = 3;

/// Message tags (MPI tags on the MPI transports, the frame's tag field on TCP).
enum Tag : std::int32_t {
  tag_connect = 1,    ///< TCP only: solid rank 0 -> fluid rank 0, first frame
  tag_endpoints = 2,  ///< TCP only: fluid rank 0 -> solid rank 0, the fluid ranks' addresses
  tag_ident = 3,      ///< TCP only: solid rank s -> fluid rank f, first frame of a further link
  tag_processes = 4,  ///< MPI ports only: rank 0 <-> rank 0, host and pid of every rank
  tag_hello = 10,     ///< handshake, between rank 0 of each side, both directions
  tag_boxes = 11,     ///< fluid rank 0 -> solid rank 0, once: every fluid rank's bounding box
  tag_step = 20,      ///< every solid rank -> every fluid rank, once per step
  tag_velocity = 21,  ///< every fluid rank -> every solid rank, once per step
  tag_bye = 30,       ///< end of coupling: every rank -> every partner rank
  tag_abort = 99,     ///< any rank -> any partner rank: this program stops
};

/// @brief Name of a tag for messages ("STEP", "VELOCITY", ...).
const char* tag_name(int tag);

/// @brief The u32 code of a side on the wire (0 fluid, 1 solid).
std::uint32_t encode_side(Side side);
/// @brief The side of a code; throws fsi::common::Error naming the message (what) otherwise.
Side decode_side(std::uint32_t code, const char* what);

/// @brief ABORT: who stops and why.
struct Abort {
  Side side = Side::fluid;
  std::uint32_t rank = 0;
  std::string message;
};
Bytes encode_abort(const Abort& abort);
Abort decode_abort(std::span<const std::byte> bytes);

}  // namespace fsi::coupler::detail
