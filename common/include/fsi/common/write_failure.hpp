#pragma once
// Why a write of the output failed, for the message of OutputFailed (error.hpp). HDF5 over MPI-IO
// reports only that its write failed, and the operating system's errno is gone by then; so the
// likely causes are looked up afresh: the directory removed, the process's file size limit
// reached (ulimit -f), the file system full.
#include <filesystem>
#include <string>

namespace fsi::common {

/// "the file system holding it has 0 bytes free", "it is 102400 bytes, this process's file size
/// limit (ulimit -f)", "its directory ... no longer exists", else `errno_text` when not empty,
/// else "no cause found: the file system, the limits and the directory look fine".
std::string write_failure_cause(const std::filesystem::path& file, const std::string& errno_text);

}  // namespace fsi::common
