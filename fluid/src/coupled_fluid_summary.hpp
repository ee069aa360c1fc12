#pragma once
// The end of a coupled run on the fluid side: join the two programs' series into qoi.csv, take
// the periodic statistics, write summary.yaml and print the results beside the reference.
// Private to the fluid's coupled driver.
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "fsi/fluid/coupled_fluid_settings.hpp"
#include "fsi/fluid/coupled_run_statistics.hpp"  // the run directory's file names

namespace fsi::fluid {

/// @brief What the fluid program knows about the finished run.
struct CoupledRunFacts {
  std::filesystem::path run_dir;
  std::string scene;         ///< the scene folder's name
  std::string command_line;  ///< the fluid's argv, joined
  double dt = 0.0;
  std::string dt_explanation;
  std::int64_t steps = 0;
  double time = 0.0;  ///< simulated time reached
  double wall_time_s = 0.0;
  std::int64_t nodes = 0, cells = 0;
  int ranks = 0;
  std::vector<std::pair<std::string, double>> timings;  ///< summary key (s) -> seconds
  const CoupledFluidSettings* settings = nullptr;
};

/// @brief Rank 0 joins fluid-qoi.csv with solid-qoi.csv into qoi.csv, computes the statistics,
/// writes summary.yaml and logs the table; every rank then agrees on the outcome (a failure
/// throws the same fsi::common::Error on every rank). A missing solid series (the solid ran
/// elsewhere, or wrote to another directory) gives a warning and a summary of the fluid's part.
/// @note Collective over comm.
void write_coupled_summary(MPI_Comm comm, const CoupledRunFacts& facts);

}  // namespace fsi::fluid
