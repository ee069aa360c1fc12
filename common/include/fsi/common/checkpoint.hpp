#pragma once
// Checkpoint files: the state a program needs to resume a run, in one HDF5 file per checkpoint.
//
// A checkpoint holds named arrays (float64 or int64, rows x components) in a *global numbering*,
// so that a run may restart on any number of ranks, plus scalars (time, step, anything else) and
// string attributes (program, config hash, protocol version). HDF5 layout:
//   /arrays/<name>        num_global x components, written collectively, each row by its owner
//   root attributes       fsi_checkpoint_format (int64), program, config_hash, protocol_version,
//                         step (int64), time (float64)
//   /scalars (group)      one attribute per scalar set with set_scalar()
//   /strings (group)      one attribute per string set with set_string()
//
// Crash safety: a checkpoint is written to "<file>.tmp", closed, fsync'ed and only then renamed to
// its final name, so a file with the final name is always complete; a crash mid-write leaves a
// .tmp that every reader ignores.
//
//   CheckpointSeries series(comm, run_dir / "checkpoints", "fluid", /*keep=*/2);
//   CheckpointWriter w = series.begin({.program = "fluid", .config_hash = h}, step, t);
//   w.write("velocity", CheckpointLayout::nodes(mesh), u, dim);
//   w.write("pressure", CheckpointLayout::nodes(mesh), p, 1);
//   series.commit(w);                    // rename + delete all but the last 2
//   ...
//   const auto file = find_latest_checkpoint(comm, dir, "fluid");   // on restart
//   CheckpointReader r(comm, *file, "fluid");     // refuses another program's checkpoint
//   r.read("velocity", CheckpointLayout::nodes(mesh), u, dim);  // owned and ghost nodes filled
//
// Every member function is collective over the communicator unless it says otherwise; arguments
// that are not per-rank data (names, step, time, scalars) must be the same on every rank.
#include <mpi.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fsi::common {

struct DistributedMesh;

/// @brief Version of the file layout above; a reader refuses any other.
inline constexpr std::int64_t kCheckpointFormatVersion = 1;

/// @brief Which entries of an array this rank writes (owned) and reads back (local), by global
/// index.
///
/// Writing takes the values of the owned entries (the first owned_global.size() entries of the
/// local array); reading fills every local entry, owned and ghost, straight from the file, so no
/// halo exchange is needed after a restart.
struct CheckpointLayout {
  std::vector<std::int64_t> owned_global;  ///< global index of local entry i < num_owned
  std::vector<std::int64_t> local_global;  ///< global index of every local entry (owned first)
  std::int64_t num_global = 0;             ///< rows of the array in the file

  /// @brief The nodes of a distributed (or replicated) mesh.
  static CheckpointLayout nodes(const DistributedMesh& mesh);
  /// @brief The owned cells of a distributed mesh (cell arrays hold owned cells only).
  static CheckpointLayout cells(const DistributedMesh& mesh);
  /// @brief An array of n entries held whole on every rank (a serial mesh, the solid's state, a
  /// force vector): rank 0 writes it, every rank reads all of it back.
  static CheckpointLayout replicated(MPI_Comm comm, std::int64_t n);
};

/// @brief Who wrote a checkpoint, checked on restart.
struct CheckpointIdentity {
  std::string program;             ///< "fluid", "solid": a reader expecting another program refuses
  std::string config_hash{};       ///< hash of the resolved config (informational: see docs)
  std::string protocol_version{};  ///< coupling protocol or state version of the program
};

/// @brief One checkpoint being written to "<path>.tmp"; it becomes "<path>" only at commit().
class CheckpointWriter {
 public:
  /// @brief Create (truncate) "<path>.tmp" for collective writing. Throws fsi::common::Error on
  /// every rank when it cannot be created or the program name is empty.
  CheckpointWriter(MPI_Comm comm, std::filesystem::path path, CheckpointIdentity identity,
                   std::int64_t step, double time);
  CheckpointWriter(CheckpointWriter&& other) noexcept;
  CheckpointWriter& operator=(CheckpointWriter&&) = delete;
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;
  /// @brief An uncommitted checkpoint is abandoned: the file is closed and the .tmp removed (when
  /// not unwinding from an exception, where a collective close could hang; a stray .tmp is
  /// harmless).
  ~CheckpointWriter();

  /// @brief Write array `name` of layout.num_global rows x components: this rank gives the values
  /// of its owned entries (values holds at least owned_global.size() * components; trailing
  /// ghost values are ignored). Throws Error on every rank when the name is not plain (letters,
  /// digits, '_', '-', '.'), repeated, or the sizes do not match.
  void write(std::string_view name, const CheckpointLayout& layout, std::span<const double> values,
             int components);
  void write(std::string_view name, const CheckpointLayout& layout,
             std::span<const std::int64_t> values, int components);
  /// @brief Store a scalar or a string (rank 0's value is stored); written at commit().
  void set_scalar(std::string_view name, double value);
  void set_scalar(std::string_view name, std::int64_t value);
  void set_string(std::string_view name, std::string_view value);

  /// @brief Write the attributes, close, fsync, and rename "<path>.tmp" to "<path>". Only now
  /// does the checkpoint exist. Returns the final path.
  const std::filesystem::path& commit();

  const std::filesystem::path& path() const { return path_; }
  std::int64_t step() const { return step_; }

 private:
  template <class T>
  void write_array(std::string_view name, const CheckpointLayout& layout, std::span<const T> values,
                   int components);
  void write_attributes();

  MPI_Comm comm_ = MPI_COMM_NULL;
  std::filesystem::path path_, tmp_path_;
  CheckpointIdentity identity_;
  std::int64_t step_ = 0;
  double time_ = 0;
  std::int64_t file_ = -1;  ///< hid_t of the open .tmp (HDF5 kept out of this header)
  std::vector<std::string> array_names_;
  std::map<std::string, double, std::less<>> double_scalars_;
  std::map<std::string, std::int64_t, std::less<>> int_scalars_;
  std::map<std::string, std::string, std::less<>> strings_;
  int uncaught_at_construction_ = 0;
};

/// @brief A complete checkpoint opened for reading.
class CheckpointReader {
 public:
  /// @brief Open `path` for collective reading. Throws Error on every rank, naming the file, when
  /// it is missing or not an HDF5 checkpoint, its format version differs, or it was written by a
  /// program other than expected_program.
  CheckpointReader(MPI_Comm comm, const std::filesystem::path& path,
                   std::string_view expected_program);
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;
  /// @brief Closes the file (collective), except while unwinding from an exception.
  ~CheckpointReader();

  const std::filesystem::path& path() const { return path_; }
  const CheckpointIdentity& identity() const { return identity_; }
  std::int64_t step() const { return step_; }
  double time() const { return time_; }

  /// @brief True when the checkpoint holds array `name` (not collective).
  bool has_array(std::string_view name) const;
  /// @brief Read array `name` into every local entry of `layout` (owned and ghost), as the same
  /// bits that were written. values holds exactly local_global.size() * components. Throws Error
  /// on every rank when the array is missing or has another shape: a row count different from
  /// layout.num_global names both counts (a checkpoint of another mesh).
  void read(std::string_view name, const CheckpointLayout& layout, std::span<double> values,
            int components) const;
  void read(std::string_view name, const CheckpointLayout& layout, std::span<std::int64_t> values,
            int components) const;
  /// @brief A scalar or string (text) stored with set_scalar/set_string; Error naming it when
  /// absent (not collective).
  double scalar_double(std::string_view name) const;
  std::int64_t scalar_int(std::string_view name) const;
  std::string text(std::string_view name) const;
  /// @brief Error unless scalar_int(name) == expected: "<file>: checkpoint has <what> = 10, this
  /// run has 12". For mesh sizes and other counts that must match.
  void require_int(std::string_view name, std::int64_t expected, std::string_view what) const;

 private:
  template <class T>
  void read_array(std::string_view name, const CheckpointLayout& layout, std::span<T> values,
                  int components) const;

  MPI_Comm comm_ = MPI_COMM_NULL;
  std::filesystem::path path_;
  CheckpointIdentity identity_;
  std::int64_t step_ = 0;
  double time_ = 0;
  std::int64_t file_ = -1;
  std::vector<std::string> array_names_;
  int uncaught_at_construction_ = 0;
};

/// @brief The checkpoints of one program in one directory: "<dir>/<prefix>_<step:08d>.h5".
class CheckpointSeries {
 public:
  /// @brief Checkpoints go to `directory` (created on rank 0 when absent); the last `keep` (>= 1)
  /// are kept. Stray "<prefix>_*.h5.tmp" of a crashed run are removed. Throws Error on every rank
  /// when keep < 1, the prefix is not plain or the directory cannot be created.
  CheckpointSeries(MPI_Comm comm, std::filesystem::path directory, std::string prefix, int keep);

  /// @brief File name of the checkpoint of `step` (not collective).
  std::filesystem::path path_for(std::int64_t step) const;
  /// @brief Start the checkpoint of `step` (its identity's program is typically the prefix).
  CheckpointWriter begin(CheckpointIdentity identity, std::int64_t step, double time) const;
  /// @brief writer.commit(), then delete all but the newest `keep` complete checkpoints.
  std::filesystem::path commit(CheckpointWriter& writer) const;

  const std::filesystem::path& directory() const { return directory_; }

 private:
  MPI_Comm comm_;
  std::filesystem::path directory_;
  std::string prefix_;
  int keep_;
};

/// @brief Complete checkpoints "<prefix>_<step>.h5" in `directory`, oldest first (by step). Not
/// collective (reads the directory); an absent directory gives an empty list; .tmp files and other
/// names are ignored.
std::vector<std::filesystem::path> list_checkpoints(const std::filesystem::path& directory,
                                                    std::string_view prefix);

/// @brief The newest complete checkpoint of `prefix` in `directory`, as rank 0 sees it, on every
/// rank; std::nullopt when there is none. @note Collective.
std::optional<std::filesystem::path> find_latest_checkpoint(MPI_Comm comm,
                                                            const std::filesystem::path& directory,
                                                            std::string_view prefix);

}  // namespace fsi::common
