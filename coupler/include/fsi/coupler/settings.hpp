#pragma once
// Settings of the coupler: how the two programs find each other (TransportSettings), what they must
// agree on (SharedSettings, compared in the handshake), and how the fluid locates solid nodes
// (LocationSettings). Plain structs: the config layer fills them from YAML, the coupler never reads
// files of its own apart from the port/address file named here.
// The wire protocol these settings drive is specified in docs/coupling-protocol.md.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace fsi::coupler {

/// @brief Which of the two programs of a coupled run this is.
enum class Side { fluid, solid };

/// @brief "fluid" or "solid".
const char* side_name(Side side);

/// @brief How the two programs find each other (DESIGN.md, "Processes and data flow").
enum class TransportKind {
  mpmd,      ///< one job: `mpirun -np Nf fluid ... : -np Ns solid ...`, split by MPI_APPNUM
  split,     ///< one job and one executable running both sides (tests, single-binary launchers):
             ///< MPI_COMM_WORLD is split by Side, then joined as for mpmd
  mpi_port,  ///< two jobs joined by MPI_Open_port / MPI_Comm_accept / MPI_Comm_connect
  socket,    ///< TCP, one connection per (fluid rank, solid rank) pair; the solid needs no MPI
};

/// @brief Whether the two programs share MPI_COMM_WORLD (mpmd and split: one job). Then a
/// program waiting in a collective call of that world cannot hear the partner's errors through
/// the link (error_before_coupling.hpp, time_step_agreement.hpp).
constexpr bool shares_world(TransportKind kind) {
  return kind == TransportKind::mpmd || kind == TransportKind::split;
}

/// @brief "mpmd", "split", "mpi-port" or "socket" (the spelling used in configs).
const char* transport_kind_name(TransportKind kind);

/// @brief Parse a transport name as spelled by transport_kind_name(); throws fsi::common::Error
/// listing the accepted names otherwise.
TransportKind parse_transport_kind(std::string_view name);

/// @brief How to reach the partner program, and how long to wait for it.
struct TransportSettings {
  TransportKind kind = TransportKind::mpmd;
  /// mpi_port: file through which the fluid publishes its MPI port name (required).
  /// socket: file through which the fluid publishes fluid rank 0's host and TCP port; required
  /// when port == 0, optional otherwise. Written to a temporary name and renamed, so a reader never
  /// sees half a file; removed by the fluid when the coupling ends.
  std::string address_file;
  /// socket: the address every fluid rank listens on and the solid connects to. Loopback by default
  /// so that nothing is exposed beyond this machine.
  std::string host = "127.0.0.1";
  /// socket: TCP port of fluid rank 0; 0 lets the system choose (published in address_file). The
  /// other fluid ranks always use system-chosen ports, announced by fluid rank 0.
  int port = 0;
  /// Seconds to wait for the partner to connect and to answer the handshake (covers the partner's
  /// start-up: reading and partitioning its mesh).
  double connect_timeout = 120.0;
  /// Seconds to wait for any one message of the per-step exchange (covers one step of the partner).
  double exchange_timeout = 600.0;
};

/// @brief Settings both programs must agree on (time step, end time, ...), as key = value text.
///
/// The handshake sends the canonical text and its hash (FNV-1a, 64 bit); when the hashes differ,
/// both programs stop with an error listing every key whose values differ, with both values.
class SharedSettings {
 public:
  /// @brief Set key to a text value (keys: non-empty, no '=' or newline; values: no newline).
  void set(const std::string& key, const std::string& value);
  /// @brief Set key to a number, written as the shortest text that reads back to the same double.
  void set(const std::string& key, double value);
  /// @brief Set key to an integer.
  void set(const std::string& key, std::int64_t value);
  void set(const std::string& key, int value) { set(key, static_cast<std::int64_t>(value)); }

  /// @brief "key=value\n" for every key in ascending key order.
  std::string canonical_text() const;
  /// @brief FNV-1a 64-bit hash of canonical_text().
  std::uint64_t hash() const;
  const std::map<std::string, std::string>& entries() const { return entries_; }

 private:
  std::map<std::string, std::string> entries_;
};

/// @brief Parse a canonical text back into key/value pairs (used to explain a hash mismatch).
std::map<std::string, std::string> parse_canonical_settings(std::string_view text);

/// @brief FNV-1a 64-bit hash of a byte string.
std::uint64_t fnv1a64(std::string_view bytes);

/// @brief What to do with a solid node that lies in no fluid cell.
enum class OutsidePolicy {
  error,    ///< stop both programs, naming the node and its position (default)
  nearest,  ///< attribute it to the nearest cell within outside_distance (see LocationSettings)
};

/// @brief How the fluid side locates solid nodes in its cells (seed sec. 2.3.2).
struct LocationSettings {
  /// A node is inside a cell when each barycentric coordinate is >= -barycentric_tolerance.
  /// Dimensionless, so independent of the mesh's units. A node inside several cells (on a shared
  /// face, edge or vertex) belongs to the one with the smallest global cell index.
  double barycentric_tolerance = 1e-12;
  /// Caching across steps: a node that moved less than relocate_distance times the size of the cell
  /// it was in is found by walking from that cell; a node that moved further is looked up afresh in
  /// the spatial bins.
  double relocate_distance = 1.0;
  OutsidePolicy outside = OutsidePolicy::error;
  /// nearest: largest distance (mesh length units) from a node to the cell it is attributed to.
  /// The node is mapped to the point q of that cell closest to it and interpolated and spread
  /// with q's barycentric weights (>= 0, sum 1), so total force is still conserved. The cell with
  /// the smallest distance |x - q| wins (ties: smallest global cell index). Keep it well below
  /// the fluid cell size: it is meant for nodes that round-off or a small overshoot pushed just
  /// outside the fluid mesh.
  double outside_distance = 0.0;
};

}  // namespace fsi::coupler
