// mpi_port transport: two MPI jobs joined through MPI_Open_port / MPI_Comm_accept /
// MPI_Comm_connect, the port name travelling through the address file (connect.hpp).
//
// MPI cannot time out MPI_Comm_accept, so the fluid enters it only once the solid has announced
// itself with a knock file (address_file.hpp); a watchdog covers the short window in which the
// solid could still vanish.
#include <string>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "supervision/collective.hpp"
#include "supervision/process_watch.hpp"
#include "supervision/watchdog.hpp"
#include "transport/address_file.hpp"
#include "transport/connect.hpp"
#include "transport/mpi_link.hpp"
#include "transport/process_exchange.hpp"

namespace fsi::coupler::detail {
namespace {

std::string mpi_error_text(int code) {
  char text[MPI_MAX_ERROR_STRING] = {};
  int length = 0;
  MPI_Error_string(code, text, &length);
  return std::string(text, static_cast<std::size_t>(length));
}

// Open MPI needs a common name server for jobs started by separate mpirun commands.
constexpr const char* ompi_server_hint =
    "two separately started jobs need Open MPI's name server: start `ompi-server "
    "--no-daemonize -r URI` once and both mpirun commands with `--ompi-server file:URI` (see "
    "docs/coupling-protocol.md, \"MPI ports\")";

void broadcast_string(std::string& text, MPI_Comm comm) {
  int size = static_cast<int>(text.size());
  MPI_Bcast(&size, 1, MPI_INT, 0, comm);
  text.resize(static_cast<std::size_t>(size));
  MPI_Bcast(text.data(), size, MPI_CHAR, 0, comm);
}

MPI_Comm accept_solid(MPI_Comm comm, const TransportSettings& transport, const Deadline& deadline) {
  const std::string& path = transport.address_file;
  std::string port_name;
  on_root_collectively(comm, [&] {
    char name[MPI_MAX_PORT_NAME] = {};
    const int rc = MPI_Open_port(MPI_INFO_NULL, name);
    FSI_CHECK(rc == MPI_SUCCESS, "MPI_Open_port failed: " << mpi_error_text(rc));
    port_name = name;
    publish_address_file(path, {{"transport", "mpi-port"}, {"port_name", port_name}});
    if (!wait_for_knock_file(path, deadline)) {
      // Withdraw the address while this process still runs, so no solid connects to it later.
      remove_address_file(path);
      MPI_Close_port(port_name.c_str());
      FSI_FAIL("no solid program connected within "
               << deadline.seconds() << " s (transport.connect_timeout): start it with "
               << "transport mpi-port and address_file " << path);
    }
  });
  Watchdog watchdog(deadline.remaining_ms() / 1000.0 + 10.0,
                    "fluid: MPI_Comm_accept on the coupling port did not return although the solid "
                    "announced itself (" +
                        path + "); " + ompi_server_hint);
  MPI_Comm intercomm = MPI_COMM_NULL;
  const int rc = MPI_Comm_accept(port_name.c_str(), MPI_INFO_NULL, 0, comm, &intercomm);
  if (common::comm_rank(comm) == 0) {
    MPI_Close_port(port_name.c_str());
    remove_address_file(path);
  }
  common::collective_check(
      comm, rc == MPI_SUCCESS,
      "MPI_Comm_accept failed: " + mpi_error_text(rc) + "; " + ompi_server_hint);
  return intercomm;
}

MPI_Comm connect_to_fluid(MPI_Comm comm, const TransportSettings& transport,
                          const Deadline& deadline) {
  const std::string& path = transport.address_file;
  std::string port_name;
  on_root_collectively(comm, [&] {
    const AddressFile file = wait_for_address_file(path, deadline);
    FSI_CHECK(file.at(path, "transport") == "mpi-port",
              path << ": the fluid published a '" << file.at(path, "transport")
                   << "' address, but this solid uses transport mpi-port");
    port_name = file.at(path, "port_name");
    write_knock_file(path);
  });
  broadcast_string(port_name, comm);
  Watchdog watchdog(
      deadline.remaining_ms() / 1000.0 + 10.0,
      "solid: MPI_Comm_connect to the port in " + path + " did not return; " + ompi_server_hint);
  MPI_Comm intercomm = MPI_COMM_NULL;
  const int rc = MPI_Comm_connect(port_name.c_str(), MPI_INFO_NULL, 0, comm, &intercomm);
  common::collective_check(comm, rc == MPI_SUCCESS,
                           "MPI_Comm_connect to the port in " + path +
                               " failed: " + mpi_error_text(rc) + "; " + ompi_server_hint);
  return intercomm;
}

}  // namespace

Connection connect_mpi_port(MPI_Comm world, Side side, const TransportSettings& transport) {
  FSI_CHECK(!transport.address_file.empty(),
            "transport mpi-port needs transport.address_file (the file through which the fluid "
            "publishes its port name)");
  Connection c;
  MPI_Comm_dup(world, &c.comm);
  // Failed accept/connect must return an error code, not abort the job.
  MPI_Comm_set_errhandler(c.comm, MPI_ERRORS_RETURN);
  const Deadline deadline(transport.connect_timeout);
  const MPI_Comm intercomm = side == Side::fluid ? accept_solid(c.comm, transport, deadline)
                                                 : connect_to_fluid(c.comm, transport, deadline);
  MPI_Comm_set_errhandler(c.comm, MPI_ERRORS_ARE_FATAL);
  auto link = std::make_unique<MpiLink>(intercomm, side);
  link->watch_partner_processes(exchange_processes(c.comm, *link, transport.connect_timeout));
  c.link = std::move(link);
  return c;
}

}  // namespace fsi::coupler::detail
