#pragma once
// The handshake (docs/coupling-protocol.md, "Handshake"): rank 0 of each side sends its HELLO to
// rank 0 of the other, each broadcasts what it received to its own ranks, and both sides compare
// the same two HELLOs with the same function, so a mismatch stops both with the same text.
#include <mpi.h>

#include "protocol/messages.hpp"
#include "transport/link.hpp"

namespace fsi::coupler::detail {

/// @brief Exchange HELLOs between the two rank-0s and return the partner's on every rank.
/// @note Collective over comm; throws the same error on every rank.
Hello exchange_hello(MPI_Comm comm, Link& link, const Hello& mine, double timeout);

/// @brief Compare the fluid's and the solid's HELLO; throws fsi::common::Error listing every
/// difference with both values. Pure: both sides get the same verdict and text.
void check_hellos(const Hello& fluid, const Hello& solid);

}  // namespace fsi::coupler::detail
