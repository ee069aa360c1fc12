#include "fsi/common/program_rank.hpp"

#include <cstdlib>
#include <sstream>
#include <string>

#include "fsi/common/mpi_utils.hpp"

namespace fsi::common {
namespace {

int application_number() {
  int* appnum = nullptr;
  int flag = 0;
  MPI_Comm_get_attr(MPI_COMM_WORLD, MPI_APPNUM, &appnum, &flag);
  return flag && appnum ? *appnum : 0;
}

}  // namespace

bool first_rank_of_program() {
  const int world_rank = comm_rank(MPI_COMM_WORLD);
  const int appnum = application_number();
  const char* sizes = std::getenv("OMPI_APP_CTX_NUM_PROCS");  // e.g. "2 1": fluid 2, solid 1
  if (sizes == nullptr)
    return appnum == 0 ? world_rank == 0 : true;
  std::istringstream in(sizes);
  int first = 0;
  int size = 0;
  for (int app = 0; app < appnum; ++app) {
    if (!(in >> size))
      return true;
    first += size;
  }
  return world_rank == first;
}

bool world_holds_other_programs() {
  const char* sizes = std::getenv("OMPI_APP_CTX_NUM_PROCS");
  if (sizes == nullptr)
    return application_number() > 0;
  std::istringstream in(sizes);
  int blocks = 0;
  for (int size = 0; in >> size;) ++blocks;
  return blocks > 1;
}

}  // namespace fsi::common
