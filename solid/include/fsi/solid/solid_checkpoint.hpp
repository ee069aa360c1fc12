#pragma once
// The solid's part of a checkpoint (docs/operations.md): what is stored, and how a run resumes.
//
//   solid_<step>.h5   standalone dynamic run (Newmark):  /arrays/displacement, velocity,
//                                                         acceleration        N x dim
//                     coupled run (FSI mode):             /arrays/displacement N x dim  d^n
//                                                         /arrays/velocity     N x dim  u~^n, the
//                                                             last interpolated fluid velocity
//                                                         /arrays/extra_inertia_force  N x dim g^n
//
// The solid is replicated (or held by rank 0 in a coupled run), so the arrays use the replicated
// layout: rank 0 writes them, every rank reads all of them back.
#include <mpi.h>

#include <filesystem>
#include <functional>
#include <span>
#include <string>

#include "fsi/common/checkpoint.hpp"
#include "fsi/solid/newmark.hpp"

namespace fsi::solid {

/// @brief Open the solid checkpoint `--restart PATH` names (common::resolve_restart), warn when
/// the config differs from the one it was written with, and hand it to `read`. Throws Error on
/// every rank naming the file when it cannot be used. @note Collective over comm.
void read_solid_restart(MPI_Comm comm, const std::filesystem::path& restart_path,
                        const std::string& config_hash,
                        const std::function<void(const common::CheckpointReader&)>& read);

/// @brief Newmark state: d_n, v_n, a_n of `num_nodes` nodes, dim components. @note Collective.
void write_newmark_state(common::CheckpointWriter& writer, MPI_Comm comm,
                         const NewmarkIntegrator& integrator, std::int64_t num_nodes, int dim);
void restore_newmark_state(const common::CheckpointReader& reader, MPI_Comm comm,
                           NewmarkIntegrator& integrator, std::int64_t num_nodes, int dim);

/// @brief A replicated nodal array (num_nodes x dim) under `name`: rank 0's `values` are stored
/// (other ranks may pass an empty span); read fills values (num_nodes * dim) on every rank.
/// @note Collective.
void write_nodal(common::CheckpointWriter& writer, MPI_Comm comm, const char* name,
                 std::span<const double> values, std::int64_t num_nodes, int dim);
void read_nodal(const common::CheckpointReader& reader, MPI_Comm comm, const char* name,
                std::span<double> values, std::int64_t num_nodes, int dim);

}  // namespace fsi::solid
