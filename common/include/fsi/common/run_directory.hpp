#pragma once
// The output directory of a run.
//
//   const auto dir = cli.output_dir.value_or(default_output_directory(cli.config_file));
//   RunDirectory run = RunDirectory::create(comm, dir, {.program = "fluid", .force = cli.force,
//                                                      .config_file = cli.config_file});
//   run.write_file_on_root(comm, "config.resolved.yaml", doc.resolved_yaml());   // collective
//
// Each run leaves a marker `<program>.run.yaml` (program, start time, ranks, config file, command
// line). A directory holding that marker is an earlier run of the same program: it is refused
// unless `force`, so results are never overwritten by accident. Fluid and solid of one coupled run
// may share a directory (their markers differ). With `force` the earlier marker is replaced and
// files are overwritten in place; files of the earlier run that this run does not rewrite are left
// alone (never a recursive delete of a user-chosen path).
#include <mpi.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fsi/common/atomic_file.hpp"  // write_file_atomically

namespace fsi::common {

/// @brief `out/<scene>` relative to the working directory, where <scene> is the name of the folder
///        holding `config_file` (configs/dfg-2d-1/fluid.yaml -> out/dfg-2d-1); "out/run" if none.
std::filesystem::path default_output_directory(const std::filesystem::path& config_file);

/// @brief A created (or knowingly reused) output directory.
class RunDirectory {
 public:
  struct Options {
    std::string program;                      ///< "fluid", "solid": names the marker file
    bool force = false;                       ///< reuse a directory holding an earlier run's marker
    std::filesystem::path config_file{};      ///< recorded in the marker
    std::vector<std::string> command_line{};  ///< recorded in the marker (argv)
  };

  /// @brief Create `dir` (with parents) and write the marker, or refuse (Error on every rank).
  /// @note Collective over `comm`: rank 0 inspects and creates, the outcome is broadcast.
  static RunDirectory create(MPI_Comm comm, const std::filesystem::path& dir,
                             const Options& options);

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  /// @brief File name of the marker for `program`: "<program>.run.yaml".
  static std::string marker_name(std::string_view program);
  /// @brief True when this run replaced an earlier run's marker (--force).
  [[nodiscard]] bool reused() const { return reused_; }

  /// @brief write_file_atomically(path()/name, content). Not collective: the caller picks the rank.
  void write_file(std::string_view name, std::string_view content) const;

  /// @brief Rank 0 writes path()/name atomically; a failure throws the same Error on every rank.
  /// @note Collective over `comm` (`content` matters on rank 0 only).
  void write_file_on_root(MPI_Comm comm, std::string_view name, std::string_view content) const;

 private:
  RunDirectory(std::filesystem::path path, bool reused) : path_(std::move(path)), reused_(reused) {}
  std::filesystem::path path_;
  bool reused_ = false;
};

}  // namespace fsi::common
