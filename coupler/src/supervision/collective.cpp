// Collective failure agreement (collective.hpp).
#include "supervision/collective.hpp"

namespace fsi::coupler::detail {

void agree_on_failure(MPI_Comm comm, int failure, const std::string& message) {
  const int rank = common::comm_rank(comm);
  // Lowest failing rank: encode (failed ? rank : size) and take the minimum.
  const int size = common::comm_size(comm);
  int mine = failure != 0 ? rank : size;
  int first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size)
    return;
  int kind = failure;
  MPI_Bcast(&kind, 1, MPI_INT, first, comm);
  std::string text = message;
  int length = static_cast<int>(text.size());
  MPI_Bcast(&length, 1, MPI_INT, first, comm);
  text.resize(static_cast<std::size_t>(length));
  MPI_Bcast(text.data(), length, MPI_CHAR, first, comm);
  if (kind == 2)
    throw PartnerStopped(text);
  if (kind == 3)
    throw PartnerGone(text);
  throw common::Error(text);
}

}  // namespace fsi::coupler::detail
