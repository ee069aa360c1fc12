// Shared parts of the coupler programs (program_support.hpp).
#include "program_support.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "fsi/common/error.hpp"
#include "fsi/common/program_exit.hpp"
#include "fsi/common/stderr_line.hpp"
#include "fsi/coupler/partner_gone.hpp"

namespace fsi::coupler::tools {

Arguments::Arguments(int argc, char** argv, const std::set<std::string>& known) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    FSI_CHECK(arg.rfind("--", 0) == 0,
              "argument " << i << " '" << arg << "': expected --key value");
    const std::string key = arg.substr(2);
    FSI_CHECK(known.count(key), "unknown option --" << key);
    FSI_CHECK(i + 1 < argc, "option --" << key << " needs a value");
    values_[key] = argv[++i];
  }
}

std::string Arguments::text(const std::string& key, const std::string& fallback) const {
  const auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second;
}

double Arguments::number(const std::string& key, double fallback) const {
  const auto it = values_.find(key);
  if (it == values_.end())
    return fallback;
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    FSI_FAIL("option --" << key << ": '" << it->second << "' is not a number");
  }
}

int Arguments::integer(const std::string& key, int fallback) const {
  const auto it = values_.find(key);
  if (it == values_.end())
    return fallback;
  try {
    return std::stoi(it->second);
  } catch (const std::exception&) {
    FSI_FAIL("option --" << key << ": '" << it->second << "' is not an integer");
  }
}

const std::set<std::string>& transport_keys() {
  static const std::set<std::string> keys{"transport", "address-file",    "host",
                                          "port",      "connect-timeout", "exchange-timeout"};
  return keys;
}

TransportSettings transport_from(const Arguments& args) {
  TransportSettings t;
  t.kind = parse_transport_kind(args.text("transport", "mpmd"));
  t.address_file = args.text("address-file", "");
  t.host = args.text("host", t.host);
  t.port = args.integer("port", t.port);
  t.connect_timeout = args.number("connect-timeout", t.connect_timeout);
  t.exchange_timeout = args.number("exchange-timeout", t.exchange_timeout);
  return t;
}

int run_program(const char* program, int argc, char** argv,
                const std::function<void(std::unique_ptr<Participant>&)>& body) {
  MPI_Init(&argc, &argv);
  std::unique_ptr<Participant> participant;
  try {
    body(participant);
  } catch (const PartnerGone& e) {
    // As in the fluid and solid programs: no MPI_Abort, which waits for mpirun's answer and so for
    // as long as mpirun is busy ending the dead partner (odls_base_sigkill_timeout).
    int program_rank = 0;
    MPI_Comm_rank(participant ? participant->comm() : MPI_COMM_WORLD, &program_rank);
    common::exit_without_finalize(program, e.what(), program_rank == 0,
                                  common::ErrorScope::collective);
  } catch (const common::Error& e) {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (participant)
      participant->abort_partner(e.what());
    int program_rank = rank;
    if (participant)
      MPI_Comm_rank(participant->comm(), &program_rank);
    // Collective errors are thrown on every rank: let this program's rank 0 speak.
    if (program_rank != 0)
      std::this_thread::sleep_for(std::chrono::seconds(3));
    common::write_stderr_line(program, std::string("error: ") + e.what());
    std::fflush(stderr);
    std::fflush(stdout);
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  participant.reset();  // disconnect before MPI_Finalize
  MPI_Finalize();
  return 0;
}

void fake_fluid_velocity(int dim, const double* x, int step, double* u) {
  constexpr double A[3][3] = {{0.5, -1.25, 0.75}, {2.0, 0.125, -0.5}, {-0.375, 1.5, 0.25}};
  constexpr double b[3] = {0.1, -0.2, 0.3};
  for (int k = 0; k < dim; ++k) {
    u[k] = b[k] + 0.1 * step;
    for (int j = 0; j < dim; ++j) u[k] += A[k][j] * x[j];
  }
}

}  // namespace fsi::coupler::tools
