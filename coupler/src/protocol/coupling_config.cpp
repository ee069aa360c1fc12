// The coupling keys both programs read alike (coupling_config.hpp): each is documented here.
#include "fsi/coupler/coupling_config.hpp"

#include "fsi/common/config_document.hpp"

namespace fsi::coupler {

TransportSettings read_transport_settings(common::config::Block b) {
  TransportSettings s;
  const std::string kind =
      b.get<std::string>("kind")
          .doc(
              "how the programs find each other: mpmd (one mpirun job, fsirun's default), "
              "split (one executable running both), mpi-port (two jobs, ompi-server), socket")
          .one_of({"mpmd", "split", "mpi-port", "socket"})
          .or_default("mpmd");
  s.kind = parse_transport_kind(kind);
  s.address_file = b.get<std::string>("address_file")
                       .doc(
                           "mpi-port / socket: the file through which the fluid publishes its "
                           "address (relative to the working directory)")
                       .or_default("");
  s.host = b.get<std::string>("host")
               .doc("socket: address to listen on / connect to")
               .or_default(s.host);
  s.port = b.get<int>("port")
               .doc("socket: TCP port of fluid rank 0 (0: chosen by the system)")
               .min(0)
               .max(65535)
               .or_default(s.port);
  s.connect_timeout = b.get<double>("connect_timeout")
                          .unit("s")
                          .doc("wait at most this long for the partner to connect and answer")
                          .positive()
                          .or_default(s.connect_timeout);
  s.exchange_timeout = b.get<double>("exchange_timeout")
                           .unit("s")
                           .doc("wait at most this long for any one message of a step")
                           .positive()
                           .or_default(s.exchange_timeout);
  b.check(shares_world(s.kind) || !s.address_file.empty() ||
              (s.kind == TransportKind::socket && s.port > 0),
          "address_file", "is required for transport '" + kind + "'");
  return s;
}

bool config_is_coupled(const std::filesystem::path& config_file, const std::string& root_name) {
  return common::config::Document::from_file(config_file).root(root_name).contains("coupling");
}

SharedSettings shared_settings(const AgreedValues& values) {
  SharedSettings shared;
  shared.set("dt", values.dt);
  shared.set("end_time", values.end_time);
  shared.set("fluid_density", values.fluid_density);
  shared.set("transport", std::string(transport_kind_name(values.transport)));
  shared.set("restart_step", values.restart_step);
  return shared;
}

}  // namespace fsi::coupler
