#pragma once
// TCP plumbing for the socket transport: listening, connecting with retries, and the 16-byte frame
// header (docs/coupling-protocol.md, "TCP framing"):
//   bytes 0-3  magic "FSIc"    bytes 4-7  tag (i32)    bytes 8-15  payload length (u64)
// Every call that waits takes a Deadline; sockets are non-blocking and SIGPIPE is never raised
// (MSG_NOSIGNAL), so a vanished partner is an error code, not a dead process.
#include <cstdint>
#include <string>

#include "supervision/deadline.hpp"
#include "transport/byte_buffer.hpp"

namespace fsi::coupler::detail {

inline constexpr std::size_t frame_header_size = 16;
inline constexpr char frame_magic[4] = {'F', 'S', 'I', 'c'};
/// Frames larger than this are refused (a corrupt length would otherwise allocate without bound).
inline constexpr std::uint64_t max_frame_payload = std::uint64_t{1} << 34;

/// @brief Owns a file descriptor; closes it on destruction.
class Socket {
 public:
  Socket() = default;
  explicit Socket(int fd) : fd_(fd) {}
  Socket(Socket&& other) noexcept : fd_(other.release()) {}
  Socket& operator=(Socket&& other) noexcept;
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  ~Socket();
  int fd() const { return fd_; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  void close();

 private:
  int fd_ = -1;
};

/// @brief A non-blocking listening socket bound to host:port (port 0: the system chooses).
Socket listen_on(const std::string& host, int port);
/// @brief The port a bound socket listens on.
int bound_port(const Socket& socket);
/// @brief Accept one connection, waiting until deadline; throws fsi::common::Error naming what on
/// a timeout.
Socket accept_one(const Socket& listener, const Deadline& deadline, const std::string& what);
/// @brief Connect to host:port, retrying while it is refused (the listener may not be up yet);
/// throws naming what when the deadline passes.
Socket connect_to(const std::string& host, int port, const Deadline& deadline,
                  const std::string& what);

/// @brief Frame header for a payload of the given size.
Bytes frame_header(std::int32_t tag, std::uint64_t size);
/// @brief Decode a frame header: tag and payload size; throws when the magic is wrong.
void parse_frame_header(const std::byte* header, std::int32_t& tag, std::uint64_t& size);

/// @brief Write one whole frame, waiting for the socket to accept it (set-up phase only).
void write_frame(const Socket& socket, std::int32_t tag, const Bytes& payload,
                 const Deadline& deadline, const std::string& what);
/// @brief Read one whole frame (set-up phase only); returns the payload, sets tag.
Bytes read_frame(const Socket& socket, std::int32_t& tag, const Deadline& deadline,
                 const std::string& what);

/// @brief Disable Nagle's algorithm (each message is sent as one unit, latency matters).
void set_no_delay(const Socket& socket);

}  // namespace fsi::coupler::detail
