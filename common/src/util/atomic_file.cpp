#include "fsi/common/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "fsi/common/error.hpp"

namespace fsi::common {

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  FSI_CHECK(fd >= 0, tmp.string() << ": cannot create file (" << std::strerror(errno) << ")");
  std::size_t written = 0;
  while (written < content.size()) {
    const ssize_t n = ::write(fd, content.data() + written, content.size() - written);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      const int error = errno;
      ::close(fd);
      FSI_FAIL(tmp.string() << ": write failed after " << written << " of " << content.size()
                            << " bytes (" << std::strerror(error) << ")");
    }
    written += static_cast<std::size_t>(n);
  }
  // fsync before rename: otherwise a power loss can leave the new name pointing at empty data.
  const bool synced = ::fsync(fd) == 0;
  const int sync_error = errno;
  ::close(fd);
  FSI_CHECK(synced, tmp.string() << ": fsync failed (" << std::strerror(sync_error) << ")");
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  FSI_CHECK(!ec,
            tmp.string() << ": cannot rename to " << path.string() << " (" << ec.message() << ")");
}

std::string format_double_exact(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  FSI_ASSERT(ec == std::errc(), "to_chars failed for a double");
  return std::string(buffer, end);
}

}  // namespace fsi::common
