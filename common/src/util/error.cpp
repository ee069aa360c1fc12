#include "fsi/common/error.hpp"

#include <mpi.h>

namespace fsi::common {

void throw_internal_error(const char* file, int line, const char* condition,
                          const std::string& message) {
  int initialized = 0;
  int rank = -1;
  MPI_Initialized(&initialized);
  if (initialized != 0) {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  }
  std::ostringstream os;
  os << "internal error at " << file << ":" << line << " (world rank " << rank << "): '"
     << condition << "' failed";
  if (!message.empty()) {
    os << ": " << message;
  }
  throw InternalError(os.str());
}

}  // namespace fsi::common
