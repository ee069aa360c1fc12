#pragma once
// Running the project's launcher (build/bin/fsirun) and other commands from a test: the status,
// the output (stdout and stderr together) and the run directory. For the coupled-run tests of
// this folder, which all read what a whole run wrote.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace fsi::test {

/// A directory named by an environment variable (FSI_SOURCE_DIR, FSI_BINARY_DIR; ctest sets them).
inline std::filesystem::path env_path(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::filesystem::path(value) : std::filesystem::path();
}

struct ProgramRun {
  int status = -1;  ///< the exit status; 128 when the command did not exit (a signal)
  std::string output;
  std::filesystem::path dir;
};

/// Run a shell command; its status and its output (stdout and stderr).
inline ProgramRun run_command(const std::string& command) {
  ProgramRun run;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe)
    return run;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128;
  return run;
}

/// fsirun on configs/<scene> into build/tests/fsi_runs/<name>, emptied first (so the run never
/// needs --force), with the further arguments `args`; no plot.
inline ProgramRun fsirun(const std::string& name, const std::vector<std::string>& args,
                         const std::string& scene = "fsi-tiny") {
  const std::filesystem::path dir = env_path("FSI_BINARY_DIR") / "tests" / "fsi_runs" / name;
  std::filesystem::remove_all(dir);
  std::ostringstream cmd;
  cmd << "'" << (env_path("FSI_BINARY_DIR") / "bin" / "fsirun").string() << "' '"
      << (env_path("FSI_SOURCE_DIR") / "configs" / scene).string() << "' --no-plot --output '"
      << dir.string() << "'";
  for (const auto& a : args) cmd << " '" << a << "'";
  ProgramRun run = run_command(cmd.str());
  run.dir = dir;
  return run;
}

}  // namespace fsi::test
