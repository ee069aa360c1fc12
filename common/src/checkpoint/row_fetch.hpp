#pragma once
// Internal to the checkpoint area: reading a global array back into any local numbering.
//
// The reader loads balanced contiguous blocks of rows (rank r: [n*r/P, n*(r+1)/P), one hyperslab
// each) and then every rank fetches the rows it needs by global index from the ranks holding
// them. Unlike BlockRedistribution, a row may be wanted by several ranks (ghosts) or by none, which
// is exactly what a restart on another rank count needs.
#include <mpi.h>

#include <cstdint>
#include <span>
#include <vector>

namespace fsi::common {

/// @brief First row of rank `rank`'s balanced block of num_global rows over `size` ranks.
std::int64_t balanced_block_begin(std::int64_t num_global, int rank, int size);

/// @brief out[i] = row wanted[i] of the global array whose balanced block on this rank is
/// block_rows (rows of `columns` values). Throws Error on every rank when a wanted index is
/// outside [0, num_global). @note Collective over comm.
void fetch_rows(MPI_Comm comm, std::int64_t num_global, int columns,
                std::span<const double> block_rows, std::span<const std::int64_t> wanted,
                std::span<double> out);
void fetch_rows(MPI_Comm comm, std::int64_t num_global, int columns,
                std::span<const std::int64_t> block_rows, std::span<const std::int64_t> wanted,
                std::span<std::int64_t> out);

}  // namespace fsi::common
