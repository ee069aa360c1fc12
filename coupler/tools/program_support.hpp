#pragma once
// What the small coupler programs share: "--key value" arguments, transport settings from them,
// and a main() wrapper that reports errors the way STYLE.md asks (print, tell the partner, end the
// job non-zero). Also the fake fields both fake programs agree on.
#include <mpi.h>

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "fsi/coupler/participant.hpp"

namespace fsi::coupler::tools {

/// @brief "--key value" pairs; unknown keys and missing values are errors naming the key.
class Arguments {
 public:
  Arguments(int argc, char** argv, const std::set<std::string>& known);
  std::string text(const std::string& key, const std::string& fallback) const;
  double number(const std::string& key, double fallback) const;
  int integer(const std::string& key, int fallback) const;
  bool has(const std::string& key) const { return values_.count(key) != 0; }

 private:
  std::map<std::string, std::string> values_;
};

/// Keys of transport_from(): transport, address-file, host, port, connect-timeout,
/// exchange-timeout.
const std::set<std::string>& transport_keys();
TransportSettings transport_from(const Arguments& args);

/// @brief MPI_Init, run body, MPI_Finalize. An fsi::common::Error from body is printed as
/// "<program>: error: <message>" (by rank 0; another rank prints if rank 0 did not stop the job
/// within three seconds), the partner is told (Participant::abort_partner), and the job ends with
/// MPI_Abort(1). body receives a slot for its Participant so that the wrapper can reach it.
int run_program(const char* program, int argc, char** argv,
                const std::function<void(std::unique_ptr<Participant>&)>& body);

/// @brief The fake fluid's velocity field: linear in x (so that P1 interpolation is exact) and
/// changing with the step: u_k = b_k + 0.1 n + sum_j A_kj x_j.
void fake_fluid_velocity(int dim, const double* x, int step, double* u);

}  // namespace fsi::coupler::tools
