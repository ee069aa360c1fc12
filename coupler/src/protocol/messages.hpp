#pragma once
// The coupling protocol's messages (docs/coupling-protocol.md is the specification; keep the two in
// step). Each message is a tag and a little-endian payload; on MPI the tag is the MPI tag and the
// payload an MPI_BYTE array, on TCP both travel in a 16-byte frame header (socket_io.hpp). The
// tags, the version and ABORT, which the links read themselves, are in transport/wire.hpp; here are
// the bodies of the messages the coupling exchanges over a connected link.
#include <cstdint>
#include <string>
#include <vector>

#include "fsi/coupler/settings.hpp"
#include "transport/byte_buffer.hpp"
#include "transport/wire.hpp"  // tags, protocol_version, ABORT

namespace fsi::coupler::detail {

/// @brief The handshake: what each side says about itself (HELLO).
struct Hello {
  std::uint32_t version = protocol_version;
  Side side = Side::fluid;
  std::uint32_t dim = 0;
  std::uint32_t num_ranks = 0;
  std::int64_t solid_nodes = -1;  ///< solid: its node count N; fluid: expected N or -1
  std::int64_t fluid_nodes = -1;  ///< fluid: global node count; solid: -1
  std::int64_t fluid_cells = -1;  ///< fluid: global cell count; solid: -1
  std::uint64_t settings_hash = 0;
  std::string program;
  std::string settings_text;
};
Bytes encode_hello(const Hello& hello);
/// @brief Decode a HELLO; throws fsi::common::Error when the magic is wrong (not a coupler peer).
Hello decode_hello(std::span<const std::byte> bytes);

/// @brief Bounding boxes of the fluid ranks (BOXES): per rank dim lower then dim upper bounds;
/// an empty rank has lower = +inf, upper = -inf.
Bytes encode_boxes(int dim, const std::vector<double>& boxes);
std::vector<double> decode_boxes(std::span<const std::byte> bytes, int dim, int num_fluid_ranks);

/// @brief The body of a STEP (solid nodes sent to one fluid rank: ids, positions, forces) or a
/// VELOCITY (velocities of one solid rank's nodes: ids, velocities).
struct NodeBlock {
  std::int64_t step = 0;
  std::vector<std::int64_t> ids;
  std::vector<double> first;   ///< STEP: positions; VELOCITY: velocities (dim per node)
  std::vector<double> second;  ///< STEP: forces (dim per node); VELOCITY: unused
  std::uint32_t control = 0;   ///< the sender's step control (step_control.hpp)
};
Bytes encode_step(std::int64_t step, std::span<const std::int64_t> ids,
                  std::span<const double> positions, std::span<const double> forces,
                  std::uint32_t control = 0);
NodeBlock decode_step(std::span<const std::byte> bytes, int dim, const std::string& what);
Bytes encode_velocity(std::int64_t step, std::span<const std::int64_t> ids,
                      std::span<const double> velocities, std::uint32_t control = 0);
NodeBlock decode_velocity(std::span<const std::byte> bytes, int dim, const std::string& what);

/// @brief BYE carries the number of steps the sender completed and its step control (a stop).
struct Bye {
  std::int64_t steps = 0;
  std::uint32_t control = 0;
};
Bytes encode_bye(std::int64_t steps, std::uint32_t control = 0);
Bye decode_bye(std::span<const std::byte> bytes, const std::string& what);

}  // namespace fsi::coupler::detail
