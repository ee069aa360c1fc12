// socket transport: TCP connections between every fluid rank and every solid rank (connect.hpp;
// the exchange is specified in docs/coupling-protocol.md, "TCP set-up").
//
//   fluid rank f listens (rank 0 on transport.port, the others on system-chosen ports);
//   solid rank 0 connects to fluid rank 0 and sends CONNECT {version, Ns};
//   fluid rank 0 answers ENDPOINTS {version, Nf, host and port of every fluid rank};
//   every solid rank s connects to every other fluid rank and sends IDENT {version, s}.
#include <string>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "supervision/collective.hpp"
#include "transport/address_file.hpp"
#include "transport/connect.hpp"
#include "transport/socket_link.hpp"
#include "transport/wire.hpp"

namespace fsi::coupler::detail {
namespace {

struct Endpoint {
  std::string host;
  int port = 0;
};

void broadcast_bytes(Bytes& bytes, MPI_Comm comm) {
  long long size = static_cast<long long>(bytes.size());
  MPI_Bcast(&size, 1, MPI_LONG_LONG, 0, comm);
  bytes.resize(static_cast<std::size_t>(size));
  MPI_Bcast(bytes.data(), static_cast<int>(size), MPI_BYTE, 0, comm);
}

void check_versions(std::uint32_t fluid_version, std::uint32_t solid_version) {
  FSI_CHECK(fluid_version == solid_version, "coupling protocol version differs: fluid "
                                                << fluid_version << ", solid " << solid_version);
}

Connection accept_solids(MPI_Comm comm, const TransportSettings& transport,
                         const Deadline& deadline) {
  const int rank = common::comm_rank(comm);
  const int num_fluid = common::comm_size(comm);
  Socket listener;
  collectively(comm, [&] { listener = listen_on(transport.host, rank == 0 ? transport.port : 0); });
  const int my_port = bound_port(listener);
  std::vector<int> ports(static_cast<std::size_t>(num_fluid));
  MPI_Gather(&my_port, 1, MPI_INT, ports.data(), 1, MPI_INT, 0, comm);

  // Rank 0 meets solid rank 0 and learns the solid's size.
  std::vector<Socket> connections;
  int num_solid = 0;
  Socket first;
  on_root_collectively(comm, [&] {
    if (!transport.address_file.empty()) {
      publish_address_file(
          transport.address_file,
          {{"transport", "socket"}, {"host", transport.host}, {"port", std::to_string(my_port)}});
    }
    try {
      first =
          accept_one(listener, deadline,
                     "the solid to connect on " + transport.host + ":" + std::to_string(my_port));
    } catch (const common::Error&) {
      // Withdraw the address while this process still runs, so no solid connects to it later.
      if (!transport.address_file.empty())
        remove_address_file(transport.address_file);
      throw;
    }
    std::int32_t tag = 0;
    const Bytes hello = read_frame(first, tag, deadline, "the solid's CONNECT");
    FSI_CHECK(tag == tag_connect, "coupling socket: the first message of the solid is "
                                      << tag_name(tag) << ", expected CONNECT");
    ByteReader r(hello, "CONNECT");
    const auto solid_version = r.get<std::uint32_t>();
    num_solid = static_cast<int>(r.get<std::uint32_t>());
    ByteWriter w;  // answer even on a version mismatch, so that both sides report it
    w.put(protocol_version);
    w.put(static_cast<std::uint32_t>(num_fluid));
    for (int f = 0; f < num_fluid; ++f) {
      w.put_string(transport.host);
      w.put(static_cast<std::uint32_t>(ports[f]));
    }
    write_frame(first, tag_endpoints, w.take(), deadline, "ENDPOINTS");
    check_versions(protocol_version, solid_version);
    FSI_CHECK(num_solid >= 1, "coupling socket: the solid announces " << num_solid << " ranks");
  });
  MPI_Bcast(&num_solid, 1, MPI_INT, 0, comm);
  connections.resize(static_cast<std::size_t>(num_solid));
  if (rank == 0)
    connections[0] = std::move(first);

  // Every fluid rank accepts the remaining solid ranks, which say who they are.
  collectively(comm, [&] {
    const int expected = rank == 0 ? num_solid - 1 : num_solid;
    for (int i = 0; i < expected; ++i) {
      Socket s = accept_one(listener, deadline,
                            "solid ranks to connect to fluid rank " + std::to_string(rank));
      std::int32_t tag = 0;
      const Bytes ident = read_frame(s, tag, deadline, "a solid rank's IDENT");
      FSI_CHECK(tag == tag_ident, "coupling socket: expected IDENT, received " << tag_name(tag));
      ByteReader r(ident, "IDENT");
      check_versions(protocol_version, r.get<std::uint32_t>());
      const auto solid_rank = static_cast<int>(r.get<std::uint32_t>());
      FSI_CHECK(solid_rank >= 0 && solid_rank < num_solid && connections[solid_rank].fd() < 0,
                "coupling socket: IDENT from solid rank " << solid_rank << " (of " << num_solid
                                                          << ") is out of range or repeated");
      connections[solid_rank] = std::move(s);
    }
  });
  if (rank == 0 && !transport.address_file.empty())
    remove_address_file(transport.address_file);
  Connection c;
  c.link = std::make_unique<SocketLink>(std::move(connections), Side::fluid, rank);
  return c;
}

Endpoint fluid_rank0_endpoint(const TransportSettings& transport, const Deadline& deadline) {
  if (transport.address_file.empty()) {
    FSI_CHECK(transport.port > 0,
              "transport socket: the solid needs transport.port (> 0) or "
              "transport.address_file to find the fluid");
    return {transport.host, transport.port};
  }
  const std::string& path = transport.address_file;
  const AddressFile file = wait_for_address_file(path, deadline);
  FSI_CHECK(file.at(path, "transport") == "socket",
            path << ": the fluid published a '" << file.at(path, "transport")
                 << "' address, but this solid uses transport socket");
  return {file.at(path, "host"), std::stoi(file.at(path, "port"))};
}

Connection connect_to_fluids(MPI_Comm comm, const TransportSettings& transport,
                             const Deadline& deadline) {
  const int rank = common::comm_rank(comm);
  const int num_solid = common::comm_size(comm);
  Socket first;
  Bytes endpoints_message;
  on_root_collectively(comm, [&] {
    const Endpoint fluid0 = fluid_rank0_endpoint(transport, deadline);
    first = connect_to(fluid0.host, fluid0.port, deadline, "fluid rank 0");
    ByteWriter w;
    w.put(protocol_version);
    w.put(static_cast<std::uint32_t>(num_solid));
    write_frame(first, tag_connect, w.take(), deadline, "CONNECT");
    std::int32_t tag = 0;
    endpoints_message = read_frame(first, tag, deadline, "the fluid's ENDPOINTS");
    FSI_CHECK(tag == tag_endpoints,
              "coupling socket: the fluid answered " << tag_name(tag) << ", expected ENDPOINTS");
  });
  broadcast_bytes(endpoints_message, comm);
  ByteReader r(endpoints_message, "ENDPOINTS");
  const auto fluid_version = r.get<std::uint32_t>();
  check_versions(fluid_version, protocol_version);  // the same verdict on every solid rank
  const auto num_fluid = static_cast<int>(r.get<std::uint32_t>());
  std::vector<Endpoint> endpoints(static_cast<std::size_t>(num_fluid));
  for (auto& e : endpoints) {
    e.host = r.get_string();
    e.port = static_cast<int>(r.get<std::uint32_t>());
  }

  std::vector<Socket> connections(static_cast<std::size_t>(num_fluid));
  if (rank == 0)
    connections[0] = std::move(first);
  collectively(comm, [&] {
    for (int f = 0; f < num_fluid; ++f) {
      if (rank == 0 && f == 0)
        continue;
      Socket s = connect_to(endpoints[f].host, endpoints[f].port, deadline,
                            "fluid rank " + std::to_string(f));
      ByteWriter w;
      w.put(protocol_version);
      w.put(static_cast<std::uint32_t>(rank));
      write_frame(s, tag_ident, w.take(), deadline, "IDENT");
      connections[f] = std::move(s);
    }
  });
  Connection c;
  c.link = std::make_unique<SocketLink>(std::move(connections), Side::solid, rank);
  return c;
}

}  // namespace

Connection connect_socket(MPI_Comm world, Side side, const TransportSettings& transport) {
  MPI_Comm comm = MPI_COMM_NULL;
  MPI_Comm_dup(world, &comm);
  const Deadline deadline(transport.connect_timeout);
  Connection c = side == Side::fluid ? accept_solids(comm, transport, deadline)
                                     : connect_to_fluids(comm, transport, deadline);
  c.comm = comm;
  return c;
}

}  // namespace fsi::coupler::detail
