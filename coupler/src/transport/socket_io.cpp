// TCP plumbing for the socket transport (socket_io.hpp).
#include "transport/socket_io.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "fsi/common/error.hpp"

namespace fsi::coupler::detail {
namespace {

std::string errno_text(int error) {
  return std::strerror(error);
}

void set_non_blocking(int fd) {
  const int flags = fcntl(fd, F_GETFL, 0);
  FSI_CHECK(flags >= 0 && fcntl(fd, F_SETFL, flags | O_NONBLOCK) == 0,
            "coupling socket: cannot make the socket non-blocking: " << errno_text(errno));
}

sockaddr_in resolve(const std::string& host, int port) {
  FSI_CHECK(port >= 0 && port <= 65535, "transport.port must be in 0..65535 (got " << port << ")");
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int rc = getaddrinfo(host.c_str(), nullptr, &hints, &found);
  FSI_CHECK(rc == 0 && found != nullptr,
            "transport.host '" << host << "' is not an IPv4 address or known host name ("
                               << gai_strerror(rc) << ")");
  sockaddr_in address{};
  std::memcpy(&address, found->ai_addr, sizeof(address));
  freeaddrinfo(found);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  return address;
}

// Wait until fd is ready for events or the deadline passes; false on timeout.
bool wait_ready(int fd, short events, const Deadline& deadline) {
  for (;;) {
    pollfd p{fd, events, 0};
    const int rc = poll(&p, 1, std::min(deadline.remaining_ms(), 100));
    if (rc > 0)
      return true;
    if (rc < 0 && errno != EINTR)
      return false;
    if (deadline.expired())
      return false;
  }
}

}  // namespace

Socket& Socket::operator=(Socket&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.release();
  }
  return *this;
}

Socket::~Socket() {
  close();
}

void Socket::close() {
  if (fd_ >= 0)
    ::close(fd_);
  fd_ = -1;
}

Socket listen_on(const std::string& host, int port) {
  const sockaddr_in address = resolve(host, port);
  Socket s(::socket(AF_INET, SOCK_STREAM, 0));
  FSI_CHECK(s.fd() >= 0, "coupling socket: socket() failed: " << errno_text(errno));
  const int yes = 1;
  setsockopt(s.fd(), SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  FSI_CHECK(bind(s.fd(), reinterpret_cast<const sockaddr*>(&address), sizeof(address)) == 0,
            "coupling socket: cannot listen on " << host << ":" << port << ": " << errno_text(errno)
                                                 << " (is another run using transport.port?)");
  FSI_CHECK(listen(s.fd(), 128) == 0, "coupling socket: listen() failed: " << errno_text(errno));
  set_non_blocking(s.fd());
  return s;
}

int bound_port(const Socket& socket) {
  sockaddr_in address{};
  socklen_t size = sizeof(address);
  FSI_CHECK(getsockname(socket.fd(), reinterpret_cast<sockaddr*>(&address), &size) == 0,
            "coupling socket: getsockname() failed: " << errno_text(errno));
  return ntohs(address.sin_port);
}

Socket accept_one(const Socket& listener, const Deadline& deadline, const std::string& what) {
  for (;;) {
    const int fd = accept(listener.fd(), nullptr, nullptr);
    if (fd >= 0) {
      Socket s(fd);
      set_non_blocking(fd);
      set_no_delay(s);
      return s;
    }
    FSI_CHECK(errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR || errno == ECONNABORTED,
              "coupling socket: accept() failed: " << errno_text(errno));
    FSI_CHECK(wait_ready(listener.fd(), POLLIN, deadline),
              "timed out after " << deadline.seconds() << " s waiting for " << what
                                 << " (transport.connect_timeout)");
  }
}

Socket connect_to(const std::string& host, int port, const Deadline& deadline,
                  const std::string& what) {
  const sockaddr_in address = resolve(host, port);
  int last_error = 0;
  while (!deadline.expired()) {
    Socket s(::socket(AF_INET, SOCK_STREAM, 0));
    FSI_CHECK(s.fd() >= 0, "coupling socket: socket() failed: " << errno_text(errno));
    set_non_blocking(s.fd());
    int rc = connect(s.fd(), reinterpret_cast<const sockaddr*>(&address), sizeof(address));
    if (rc != 0 && errno == EINPROGRESS) {
      if (wait_ready(s.fd(), POLLOUT, deadline)) {
        socklen_t size = sizeof(last_error);
        getsockopt(s.fd(), SOL_SOCKET, SO_ERROR, &last_error, &size);
        rc = last_error == 0 ? 0 : -1;
      }
    } else if (rc != 0) {
      last_error = errno;
    }
    if (rc == 0) {
      set_no_delay(s);
      return s;
    }
    // Refused: the listener is not up yet. Anything else is retried too until the deadline.
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  FSI_FAIL("timed out after " << deadline.seconds() << " s connecting to " << what << " at " << host
                              << ":" << port << " ("
                              << (last_error ? errno_text(last_error) : "no answer")
                              << "; transport.connect_timeout)");
}

void set_no_delay(const Socket& socket) {
  const int yes = 1;
  setsockopt(socket.fd(), IPPROTO_TCP, TCP_NODELAY, &yes, sizeof(yes));
}

Bytes frame_header(std::int32_t tag, std::uint64_t size) {
  ByteWriter w;
  w.put_raw(std::string_view(frame_magic, 4));
  w.put(tag);
  w.put(size);
  return w.take();
}

void parse_frame_header(const std::byte* header, std::int32_t& tag, std::uint64_t& size) {
  FSI_CHECK(std::memcmp(header, frame_magic, 4) == 0,
            "coupling socket: received bytes that are not a coupler frame (bad magic): the peer "
            "is not an fsi coupler or the stream is corrupt");
  std::memcpy(&tag, header + 4, 4);
  std::memcpy(&size, header + 8, 8);
  FSI_CHECK(size <= max_frame_payload,
            "coupling socket: frame announces " << size << " bytes (corrupt stream?)");
}

void write_frame(const Socket& socket, std::int32_t tag, const Bytes& payload,
                 const Deadline& deadline, const std::string& what) {
  Bytes frame = frame_header(tag, payload.size());
  frame.insert(frame.end(), payload.begin(), payload.end());
  std::size_t sent = 0;
  while (sent < frame.size()) {
    const ssize_t n = ::send(socket.fd(), frame.data() + sent, frame.size() - sent, MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    FSI_CHECK(n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR),
              "coupling socket: sending " << what << " failed: " << errno_text(errno));
    FSI_CHECK(wait_ready(socket.fd(), POLLOUT, deadline),
              "timed out after " << deadline.seconds() << " s sending " << what);
  }
}

Bytes read_frame(const Socket& socket, std::int32_t& tag, const Deadline& deadline,
                 const std::string& what) {
  auto read_exactly = [&](std::byte* data, std::size_t size) {
    std::size_t got = 0;
    while (got < size) {
      const ssize_t n = ::recv(socket.fd(), data + got, size - got, 0);
      if (n > 0) {
        got += static_cast<std::size_t>(n);
        continue;
      }
      FSI_CHECK(n != 0,
                "coupling socket: the peer closed the connection while this side waited "
                "for "
                    << what);
      FSI_CHECK(errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR,
                "coupling socket: receiving " << what << " failed: " << errno_text(errno));
      FSI_CHECK(wait_ready(socket.fd(), POLLIN, deadline),
                "timed out after " << deadline.seconds() << " s waiting for " << what
                                   << " (transport.connect_timeout)");
    }
  };
  std::byte header[frame_header_size];
  read_exactly(header, frame_header_size);
  std::uint64_t size = 0;
  parse_frame_header(header, tag, size);
  Bytes payload(size);
  read_exactly(payload.data(), size);
  return payload;
}

}  // namespace fsi::coupler::detail
