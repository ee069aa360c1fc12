#pragma once
// What both programs read alike from their configs' `coupling:` blocks, and what both put into the
// handshake: one reader of the `transport:` block, one test for a coupled scene, one builder of the
// settings the handshake compares. The fluid's and the solid's own coupling keys stay with their
// programs (coupled_fluid_settings.hpp, coupled_solid_settings.hpp).
//
//   coupling:
//     transport:
//       kind: mpmd            # mpmd (default) | split | mpi-port | socket
//       address_file: ""      # mpi-port / socket: where the fluid publishes its address
//       host: 127.0.0.1       # socket: address to listen on / connect to
//       port: 0               # socket: TCP port of fluid rank 0 (0: chosen by the system)
//       connect_timeout: 120  # s
//       exchange_timeout: 600 # s
#include <cstdint>
#include <filesystem>
#include <string>

#include "fsi/common/config_block.hpp"
#include "fsi/coupler/settings.hpp"

namespace fsi::coupler {

/// @brief Read a `transport:` block (kind, address_file, host, port, connect_timeout,
/// exchange_timeout) into TransportSettings; every key is documented where it is read. Errors name
/// file:line:column and the key path.
TransportSettings read_transport_settings(common::config::Block transport);

/// @brief True when `config_file` (a YAML mapping whose top level is read as `root_name`) has a
/// top-level `coupling` key: the rule that selects a program's coupled driver. Throws
/// fsi::common::Error for an unreadable or malformed file (the config reader's message).
bool config_is_coupled(const std::filesystem::path& config_file, const std::string& root_name);

/// @brief The values both programs must agree on, each from its own config.
struct AgreedValues {
  double dt = 0.0;             ///< s, the agreed time step (time_step_agreement.hpp)
  double end_time = 0.0;       ///< s, time.end_time
  double fluid_density = 0.0;  ///< kg/m^3: the fluid's density, the solid's coupling.fluid_density
  TransportKind transport = TransportKind::mpmd;
  std::int64_t restart_step = 0;  ///< the step a restart resumes from (0: a fresh run)
};

/// @brief The handshake's SharedSettings (keys dt, end_time, fluid_density, transport,
/// restart_step): both programs build theirs here, so that the keys cannot drift apart and a
/// mismatch names the differing key on both sides.
SharedSettings shared_settings(const AgreedValues& values);

}  // namespace fsi::coupler
