#pragma once
// The end of a coupled run (the fluid program calls it once both programs have finished): join the
// two programs' series into qoi.csv (coupled_series.hpp), take the periodic statistics
// (run_statistics.hpp), write summary.yaml with the solid's own keys (solid_summary.hpp) and print
// the results beside the reference.
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "fsi/postprocess/statistics_settings.hpp"

namespace fsi::postprocess {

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
  const StatisticsSettings* settings = nullptr;
};

/// @brief Rank 0 joins fluid-qoi.csv with solid-qoi.csv into qoi.csv, computes the statistics,
/// writes summary.yaml and logs the table; every rank then agrees on the outcome (a failure
/// throws the same fsi::common::Error on every rank). A missing solid series (the solid ran
/// elsewhere, or wrote to another directory) gives a warning and a summary of the fluid's part.
/// @note Collective over comm.
void write_coupled_summary(MPI_Comm comm, const CoupledRunFacts& facts);

}  // namespace fsi::postprocess
