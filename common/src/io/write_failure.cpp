#include "fsi/common/write_failure.hpp"

#include <sys/resource.h>
#include <sys/statvfs.h>

#include <system_error>

namespace fsi::common {

std::string write_failure_cause(const std::filesystem::path& file, const std::string& errno_text) {
  std::error_code ec;
  const std::filesystem::path dir =
      file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
  if (!std::filesystem::is_directory(dir, ec)) {
    return "its directory " + dir.string() + " no longer exists";
  }
  rlimit limit{};
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  // A write that would cross the limit fails at it: the file then stands within one write of it.
  constexpr std::uintmax_t one_write = std::uintmax_t{64} << 20;
  if (!ec && getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      size + one_write >= limit.rlim_cur) {
    return "it is " + std::to_string(size) + " bytes and this process's file size limit is " +
           std::to_string(limit.rlim_cur) + " bytes (ulimit -f)";
  }
  struct statvfs fs {};
  if (statvfs(dir.c_str(), &fs) == 0) {
    const std::uintmax_t free_bytes = static_cast<std::uintmax_t>(fs.f_bavail) * fs.f_frsize;
    if (free_bytes < (std::uintmax_t{1} << 20)) {
      return "the file system holding it has " + std::to_string(free_bytes) + " bytes free";
    }
  }
  if (!errno_text.empty()) {
    return errno_text;
  }
  return "no cause found: the directory, the file size limit and the free space look fine";
}

}  // namespace fsi::common
