// The output directory of a run: default location, refusal to overwrite, atomic writes.
#include "fsi/common/run_directory.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>

#include "fsi/common/error.hpp"

namespace fsi::common {
namespace {

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::array<char, 32> text{};
  std::strftime(text.data(), text.size(), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text.data();
}

std::string host_name() {
  std::array<char, 256> name{};
  if (gethostname(name.data(), name.size() - 1) != 0)
    return "unknown";
  return name.data();
}

std::string marker_text(const RunDirectory::Options& options, int ranks) {
  std::error_code ec;
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "program" << YAML::Value << options.program;
  out << YAML::Key << "started" << YAML::Value << utc_now_iso8601();
  out << YAML::Key << "ranks" << YAML::Value << ranks;
  out << YAML::Key << "host" << YAML::Value << host_name();
  out << YAML::Key << "working_directory" << YAML::Value
      << std::filesystem::current_path(ec).string();
  out << YAML::Key << "config_file" << YAML::Value << options.config_file.string();
  out << YAML::Key << "command_line" << YAML::Value << YAML::Flow << options.command_line;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

// Rank 0's part of create(): inspect, create, write the marker. Returns whether a marker was
// reused.
bool prepare(const std::filesystem::path& dir, const RunDirectory::Options& options, int ranks) {
  std::error_code ec;
  const std::filesystem::path marker = dir / RunDirectory::marker_name(options.program);
  FSI_CHECK(!std::filesystem::exists(dir, ec) || std::filesystem::is_directory(dir, ec),
            dir.string() << ": output path exists and is not a directory");
  const bool earlier_run = std::filesystem::exists(marker, ec);
  FSI_CHECK(!earlier_run || options.force,
            dir.string() << ": holds the results of an earlier " << options.program << " run ("
                         << marker.filename().string()
                         << "); choose another directory with --output, or pass --force to "
                            "reuse it (files are then overwritten)");
  std::filesystem::create_directories(dir, ec);
  FSI_CHECK(!ec, dir.string() << ": cannot create output directory (" << ec.message() << ")");
  write_file_atomically(marker, marker_text(options, ranks));
  return earlier_run;
}

// Run `work` on rank 0 and broadcast its outcome: a thrown Error is rethrown on every rank, so that
// no rank is left waiting in a later collective. Returns work()'s int result on every rank.
template <class Work>
int on_root_for_all(MPI_Comm comm, Work&& work) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  int outcome[2] = {0, 0};  // {failed, result}
  std::string message;
  if (rank == 0) {
    try {
      outcome[1] = work();
    } catch (const Error& e) {
      outcome[0] = 1;
      message = e.what();
    }
  }
  MPI_Bcast(outcome, 2, MPI_INT, 0, comm);
  if (outcome[0] == 0)
    return outcome[1];
  int length = static_cast<int>(message.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  message.resize(static_cast<std::size_t>(length));
  MPI_Bcast(message.data(), length, MPI_CHAR, 0, comm);
  throw Error(message);
}

}  // namespace

std::filesystem::path default_output_directory(const std::filesystem::path& config_file) {
  std::error_code ec;
  std::filesystem::path absolute = std::filesystem::absolute(config_file, ec);
  if (ec)
    absolute = config_file;
  std::string scene = absolute.lexically_normal().parent_path().filename().string();
  if (scene.empty() || scene == "." || scene == "..")
    scene = "run";
  return std::filesystem::path("out") / scene;
}

std::string RunDirectory::marker_name(std::string_view program) {
  return std::string(program) + ".run.yaml";
}

RunDirectory RunDirectory::create(MPI_Comm comm, const std::filesystem::path& dir,
                                  const Options& options) {
  FSI_ASSERT(!options.program.empty(), "RunDirectory::create needs the program name");
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const bool reused = on_root_for_all(comm, [&] { return prepare(dir, options, ranks) ? 1 : 0; });
  return RunDirectory(dir, reused);
}

void RunDirectory::write_file(std::string_view name, std::string_view content) const {
  write_file_atomically(path_ / std::string(name), content);
}

void RunDirectory::write_file_on_root(MPI_Comm comm, std::string_view name,
                                      std::string_view content) const {
  on_root_for_all(comm, [&] {
    write_file(name, content);
    return 0;
  });
}

}  // namespace fsi::common
