#pragma once
// Which rank speaks for this program when it reports an error, found without communication: the
// error may come before the coupling has split MPI_COMM_WORLD into the two programs, or instead of
// it, and a collective then could wait for a partner that never calls it. In an MPMD job
// (mpirun -np Nf fluid ... : -np Ns solid ...) the programs hold consecutive blocks of world
// ranks in the order of the command line, numbered by MPI_APPNUM.
#include <mpi.h>

namespace fsi::common {

/// @brief True on the first world rank of this program's block. Open MPI gives the block sizes in
/// OMPI_APP_CTX_NUM_PROCS; without them, a program started first (MPI_APPNUM 0) speaks on world
/// rank 0 and any other on every rank (a repeated message beats a lost one).
bool first_rank_of_program();

/// @brief True when MPI_COMM_WORLD holds another program besides this one (an MPMD job), found
/// without communication as above: more than one block in OMPI_APP_CTX_NUM_PROCS, or, without
/// it, MPI_APPNUM > 0 (a first program cannot tell and says false).
bool world_holds_other_programs();

}  // namespace fsi::common
