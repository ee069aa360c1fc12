// spring-body: a rigid cylinder held in the flow by springs, an outside solid program that speaks
// the TCP transport of docs/coupling-protocol.md with POSIX sockets and the C++ standard library
// only (no MPI, no project library). It is the worked example of that document (section "A minimal
// outside solid" gives this program's loop in pseudo-code), and configs/spring-cylinder-socket
// runs it.
//
//   spring-body --address-file F | --host H --port P
//               --dt DT --end-time T --fluid-density RHO     (the fluid's: compared in HELLO)
//               [--center X,Y --radius R --points N --stiffness K --output DIR --qoi-every M
//                --timeout S]
//
// The body (2D): N Lagrangian points x_A on the circle of radius R about the centre, each tied to
// its anchor X_A (its place on the circle at rest) by a linear spring of stiffness K (N/m per m of
// depth, per point). Every step the points move with the fluid velocity interpolated there,
// x_A += dt u~_A, and the force the body exerts on the fluid at each point is the spring's pull
// back towards the anchor, f_A = -K (x_A - X_A): the fluid adds it as a body force, so the fluid's
// force on the body is -sum_A f_A = K sum_A (x_A - X_A) (the drag and lift).
//
// Output: DIR/solid-qoi.csv (the fluid's run directory: the fluid joins its flag_drag and
// flag_lift columns into its qoi.csv at the end), and a closing line on stdout.
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr int dim = 2;                         // the body is a ring in a 2D fluid
constexpr std::uint32_t protocol_version = 3;  // protocol doc, first lines
enum Tag : std::int32_t {
  tag_connect = 1,
  tag_endpoints = 2,
  tag_ident = 3,
  tag_hello = 10,
  tag_boxes = 11,
  tag_step = 20,
  tag_velocity = 21,
  tag_bye = 30,
  tag_abort = 99
};

// ---- Options -----------------------------------------------------------------------------------

struct Options {
  std::string address_file, host = "127.0.0.1", output;
  int port = 0;
  double dt = 0, end_time = 0, fluid_density = 0;
  std::array<double, 2> center{0.2, 0.2};
  double radius = 0.05, stiffness = 2.0, timeout = 120;
  std::int64_t points = 32, qoi_every = 1;
};

double number(const std::string& key, const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v))
    throw std::runtime_error("--" + key + ": expected a number, got '" + text + "'");
  return v;
}

double positive(const std::string& key, const std::string& text) {
  const double v = number(key, text);
  if (v <= 0)
    throw std::runtime_error("--" + key + ": expected a number > 0, got '" + text + "'");
  return v;
}

Options parse_options(int argc, char** argv) {
  Options o;
  using Setter = std::function<void(const std::string& key, const std::string& value)>;
  const auto count = [](std::int64_t& to) {
    return [&to](const std::string& k, const std::string& v) {
      to = static_cast<std::int64_t>(positive(k, v));
    };
  };
  const auto real = [](double& to) {
    return [&to](const std::string& k, const std::string& v) { to = positive(k, v); };
  };
  const std::map<std::string, Setter> options{
      {"address-file", [&](const std::string&, const std::string& v) { o.address_file = v; }},
      {"host", [&](const std::string&, const std::string& v) { o.host = v; }},
      {"port", [&](const std::string& k,
                   const std::string& v) { o.port = static_cast<int>(positive(k, v)); }},
      {"output", [&](const std::string&, const std::string& v) { o.output = v; }},
      {"dt", real(o.dt)},
      {"end-time", real(o.end_time)},
      {"fluid-density", real(o.fluid_density)},
      {"radius", real(o.radius)},
      {"stiffness", real(o.stiffness)},
      {"timeout", real(o.timeout)},
      {"points", count(o.points)},
      {"qoi-every", count(o.qoi_every)},
      {"center", [&](const std::string& k, const std::string& v) {
         const auto comma = v.find(',');
         if (comma == std::string::npos)
           throw std::runtime_error("--center: expected X,Y, got '" + v + "'");
         o.center = {number(k, v.substr(0, comma)), number(k, v.substr(comma + 1))};
       }}};
  for (int i = 1; i < argc; i += 2) {
    const std::string arg = argv[i];
    const auto option = arg.rfind("--", 0) == 0 ? options.find(arg.substr(2)) : options.end();
    if (option == options.end())
      throw std::runtime_error("unknown option '" + arg + "' (see the comment of spring_body.cpp)");
    if (i + 1 >= argc)
      throw std::runtime_error(arg + ": expected a value");
    option->second(option->first, argv[i + 1]);
  }
  if (o.dt == 0 || o.end_time == 0 || o.fluid_density == 0)
    throw std::runtime_error("--dt, --end-time and --fluid-density are required (the fluid's)");
  if (o.address_file.empty() && o.port == 0)
    throw std::runtime_error("give --address-file F, or --host H --port P, to find the fluid");
  if (o.points < 3)
    throw std::runtime_error("--points: expected at least 3");
  return o;
}

// ---- Encoding (protocol doc, "Encoding"): little-endian, packed. Checked at compile time below.

static_assert(std::endian::native == std::endian::little, "this encoder copies native bytes");

struct Writer {
  std::vector<unsigned char> bytes;
  template <class T>
  void put(T v) {
    raw(&v, sizeof v);
  }
  void raw(const void* data, std::size_t n) {
    const std::size_t at = bytes.size();  // resize + memcpy: GCC 12 warns about insert here
    bytes.resize(at + n);
    if (n > 0)
      std::memcpy(bytes.data() + at, data, n);
  }
  void text(const std::string& s) {  // str: u32 length, then the bytes
    put(static_cast<std::uint32_t>(s.size()));
    raw(s.data(), s.size());
  }
};

struct Reader {
  const std::vector<unsigned char>& bytes;
  std::size_t at = 0;
  template <class T>
  T get() {
    T v;
    std::memcpy(&v, take(sizeof v), sizeof v);
    return v;
  }
  std::string text() {
    const auto n = get<std::uint32_t>();
    return std::string(reinterpret_cast<const char*>(take(n)), n);
  }
  const unsigned char* take(std::size_t n) {
    if (at + n > bytes.size())
      throw std::runtime_error("a message from the fluid is shorter than its layout");
    at += n;
    return bytes.data() + at - n;
  }
};

// ---- TCP frames (protocol doc, "TCP"): bytes 'F' 'S' 'I' 'c', i32 tag, u64 length, payload.

double timeout_s = 120;

void wait_for(int fd, short events, const char* what) {
  pollfd p{fd, events, 0};
  if (poll(&p, 1, static_cast<int>(timeout_s * 1000)) <= 0)
    throw std::runtime_error(std::string("timed out waiting for ") + what);
}

void write_all(int fd, const unsigned char* data, std::size_t n) {
  for (ssize_t k = 0; n > 0; data += k, n -= static_cast<std::size_t>(k)) {
    wait_for(fd, POLLOUT, "the fluid to take a message");
    if ((k = send(fd, data, n, MSG_NOSIGNAL)) <= 0)
      throw std::runtime_error("the fluid closed the connection");
  }
}

void read_all(int fd, unsigned char* data, std::size_t n) {
  for (ssize_t k = 0; n > 0; data += k, n -= static_cast<std::size_t>(k)) {
    wait_for(fd, POLLIN, "a message from the fluid");
    if ((k = recv(fd, data, n, 0)) <= 0)
      throw std::runtime_error("the fluid closed the connection");
  }
}

void send_frame(int fd, std::int32_t tag, const Writer& payload) {
  Writer header;
  header.raw("FSIc", 4);
  header.put(tag);
  header.put(static_cast<std::uint64_t>(payload.bytes.size()));
  write_all(fd, header.bytes.data(), header.bytes.size());
  write_all(fd, payload.bytes.data(), payload.bytes.size());
}

// The next frame, which must carry `expected`; an ABORT ends this program with the fluid's reason.
std::vector<unsigned char> receive_frame(int fd, std::int32_t expected) {
  unsigned char header[16];
  read_all(fd, header, sizeof header);
  if (std::memcmp(header, "FSIc", 4) != 0)
    throw std::runtime_error("the peer is not an fsi coupler (frame magic)");
  std::int32_t tag = 0;
  std::uint64_t length = 0;
  std::memcpy(&tag, header + 4, 4);
  std::memcpy(&length, header + 8, 8);
  std::vector<unsigned char> payload(length);
  read_all(fd, payload.data(), length);
  if (tag == tag_abort) {
    Reader r{payload};
    r.get<std::uint32_t>();  // side
    const auto rank = r.get<std::uint32_t>();
    throw std::runtime_error("the fluid program stopped the coupling (fluid rank " +
                             std::to_string(rank) + "): " + r.text());
  }
  if (tag != expected)
    throw std::runtime_error("expected tag " + std::to_string(expected) + ", received " +
                             std::to_string(tag));
  return payload;
}

int connect_to(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found) != 0)
    throw std::runtime_error("cannot resolve host " + host);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    if (connect(fd, found->ai_addr, found->ai_addrlen) == 0) {
      const int yes = 1;  // small messages, one per step and direction: send them at once
      setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
      freeaddrinfo(found);
      return fd;
    }
    close(fd);
    if (std::chrono::steady_clock::now() > end) {
      freeaddrinfo(found);
      throw std::runtime_error("cannot connect to " + host + ":" + std::to_string(port));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // not listening yet: retry
  }
}

// ---- Address file (protocol doc, "Address file"): a fresh one, whose writer still runs.

std::string this_host() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

std::map<std::string, std::string> read_fresh_address_file(const std::string& path) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    std::ifstream in(path);
    std::string line;
    std::map<std::string, std::string> e;
    if (in && std::getline(in, line) && line == "fsi-coupler-address 1") {
      while (std::getline(in, line))
        if (const auto space = line.find(' '); space != std::string::npos)
          e[line.substr(0, space)] = line.substr(space + 1);
    }
    const bool stale = e.count("pid") && e["hostname"] == this_host() &&
                       kill(static_cast<pid_t>(std::stol(e["pid"])), 0) != 0 && errno == ESRCH;
    if (e.count("pid") && !stale) {
      if (e["transport"] != "socket")
        throw std::runtime_error(path + ": the fluid publishes a '" + e["transport"] +
                                 "' address; spring-body speaks socket only");
      return e;
    }
    if (std::chrono::steady_clock::now() > end)
      throw std::runtime_error(path + ": no fresh address file (is the fluid running?)");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

// ---- Set-up: CONNECT/ENDPOINTS/IDENT, HELLO, BOXES --------------------------------------------

struct Fluid {
  std::vector<int> ranks;     ///< socket of fluid rank f
  std::vector<double> boxes;  ///< per rank: lower[2], upper[2]
};

Fluid connect_fluid(const Options& o) {
  std::string host = o.host;
  int port = o.port;
  if (!o.address_file.empty()) {
    auto e = read_fresh_address_file(o.address_file);
    host = e["host"];
    port = std::stoi(e["port"]);
  }
  Fluid fluid;
  fluid.ranks.push_back(connect_to(host, port));
  Writer c;  // CONNECT {version, Ns = 1}
  c.put(protocol_version);
  c.put(std::uint32_t{1});
  send_frame(fluid.ranks[0], tag_connect, c);
  const auto endpoints = receive_frame(fluid.ranks[0], tag_endpoints);
  Reader r{endpoints};
  if (const auto v = r.get<std::uint32_t>(); v != protocol_version)
    throw std::runtime_error("coupling protocol version differs: fluid " + std::to_string(v) +
                             ", solid " + std::to_string(protocol_version));
  const auto nf = r.get<std::uint32_t>();
  for (std::uint32_t f = 0; f < nf; ++f) {
    const std::string h = r.text();
    const auto p = r.get<std::uint32_t>();
    if (f == 0)
      continue;  // the connection to fluid rank 0 exists already
    fluid.ranks.push_back(connect_to(h, static_cast<int>(p)));
    Writer ident;  // IDENT {version, s = 0}
    ident.put(protocol_version);
    ident.put(std::uint32_t{0});
    send_frame(fluid.ranks.back(), tag_ident, ident);
  }
  return fluid;
}

std::string shortest(double v) {  // std::to_chars: the shortest text that reads back to v
  char text[64];
  return std::string(text, std::to_chars(text, text + sizeof text, v).ptr);
}

// The shared settings (protocol doc, "Shared settings"): sorted keys, the fluid's values.
std::string shared_settings(const Options& o) {
  return "dt=" + shortest(o.dt) + "\nend_time=" + shortest(o.end_time) +
         "\nfluid_density=" + shortest(o.fluid_density) + "\nrestart_step=0\ntransport=socket\n";
}

std::uint64_t fnv1a64(const std::string& s) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

// HELLO both ways with fluid rank 0; a mismatch stops both (the fluid lists what differs).
void handshake(const Options& o, Fluid& fluid) {
  const std::string settings = shared_settings(o);
  Writer h;
  h.raw("fsi-cplr", 8);
  h.put(protocol_version);
  h.put(std::uint32_t{1});  // side: solid
  h.put(static_cast<std::uint32_t>(dim));
  h.put(std::uint32_t{1});  // num_ranks
  h.put(o.points);          // solid_nodes
  h.put(std::int64_t{-1});  // fluid_nodes
  h.put(std::int64_t{-1});  // fluid_cells
  h.put(fnv1a64(settings));
  h.text("spring-body");
  h.text(settings);
  send_frame(fluid.ranks[0], tag_hello, h);
  const auto theirs = receive_frame(fluid.ranks[0], tag_hello);
  Reader r{theirs};
  if (std::memcmp(r.take(8), "fsi-cplr", 8) != 0)
    throw std::runtime_error("the fluid's HELLO does not start with \"fsi-cplr\"");
  if (const auto v = r.get<std::uint32_t>(); v != protocol_version)
    throw std::runtime_error("coupling protocol version differs: fluid " + std::to_string(v));
  r.take(4);  // side
  if (const auto d = r.get<std::uint32_t>(); d != dim)
    throw std::runtime_error("the fluid is " + std::to_string(d) + "D, this body 2D");
  r.take(4 + 3 * 8);  // num_ranks, solid_nodes, fluid_nodes, fluid_cells
  const auto hash = r.get<std::uint64_t>();
  r.text();  // program
  if (const std::string text = r.text(); hash != fnv1a64(settings))
    throw std::runtime_error("shared settings differ: fluid\n" + text + "spring-body\n" + settings);

  const auto boxes = receive_frame(fluid.ranks[0], tag_boxes);
  Reader b{boxes};
  if (b.get<std::uint32_t>() != fluid.ranks.size())
    throw std::runtime_error("BOXES: not one box per fluid rank");
  fluid.boxes.resize(2 * dim * fluid.ranks.size());
  for (double& v : fluid.boxes) v = b.get<double>();
}

// ---- The body ----------------------------------------------------------------------------------

struct Body {
  std::vector<double> anchor, x, force, u;  ///< dim per point
  double stiffness = 0;

  explicit Body(const Options& o) : stiffness(o.stiffness) {
    for (std::int64_t a = 0; a < o.points; ++a) {
      const double angle = 2 * std::numbers::pi * static_cast<double>(a) / o.points;
      anchor.push_back(o.center[0] + o.radius * std::cos(angle));
      anchor.push_back(o.center[1] + o.radius * std::sin(angle));
    }
    x = anchor;
    force.assign(x.size(), 0.0);
    u.assign(x.size(), 0.0);
  }
  std::int64_t points() const { return static_cast<std::int64_t>(x.size() / dim); }

  // f_A = -K (x_A - X_A): the springs pull the points back; this is the force on the fluid.
  void compute_forces() {
    for (std::size_t i = 0; i < x.size(); ++i) force[i] = -stiffness * (x[i] - anchor[i]);
  }
  // The fluid's force on the body, -sum_A f_A (drag, lift).
  std::array<double, 2> load() const {
    std::array<double, 2> sum{0, 0};
    for (std::size_t i = 0; i < force.size(); ++i) sum[i % dim] -= force[i];
    return sum;
  }
  double largest(const std::vector<double>& v, const std::vector<double>* minus) const {
    double m = 0;
    for (std::size_t i = 0; i < v.size(); i += dim) {
      const double dx = v[i] - (minus ? (*minus)[i] : 0.0);
      const double dy = v[i + 1] - (minus ? (*minus)[i + 1] : 0.0);
      m = std::max(m, std::hypot(dx, dy));
    }
    return m;
  }
};

// ---- Each step: STEP to every fluid rank, VELOCITY from every fluid rank ----------------------

// STEP n: to fluid rank f the points in its closed box; a point in no box goes to rank 0.
void send_step(const Fluid& fluid, const Body& body, std::int64_t n) {
  const std::size_t nf = fluid.ranks.size();
  std::vector<std::vector<std::int64_t>> to(nf);
  for (std::int64_t a = 0; a < body.points(); ++a) {
    bool routed = false;
    for (std::size_t f = 0; f < nf; ++f) {
      const double* lower = &fluid.boxes[2 * dim * f];
      const double* upper = lower + dim;
      const double* xa = &body.x[dim * a];
      if (xa[0] >= lower[0] && xa[0] <= upper[0] && xa[1] >= lower[1] && xa[1] <= upper[1]) {
        to[f].push_back(a);
        routed = true;
      }
    }
    if (!routed)
      to[0].push_back(a);  // fluid rank 0 reports it as outside the fluid mesh
  }
  for (std::size_t f = 0; f < nf; ++f) {
    Writer s;
    s.put(n);
    s.put(static_cast<std::int64_t>(to[f].size()));
    for (const auto a : to[f]) s.put(a);
    for (const auto a : to[f]) s.raw(&body.x[dim * a], dim * sizeof(double));
    for (const auto a : to[f]) s.raw(&body.force[dim * a], dim * sizeof(double));
    s.put(std::uint32_t{0});  // step control: this body neither checkpoints nor stops by itself
    send_frame(fluid.ranks[f], tag_step, s);
  }
}

// VELOCITY n from every fluid rank: every point gets exactly one velocity. Returns the fluid's
// step control (bit 0 checkpoint, bits 8-15 a stop signal).
std::uint32_t receive_velocities(const Fluid& fluid, Body& body, std::int64_t n) {
  std::vector<int> got(static_cast<std::size_t>(body.points()), 0);
  std::uint32_t control = 0;
  for (const int fd : fluid.ranks) {
    const auto v = receive_frame(fd, tag_velocity);
    Reader r{v};
    if (r.get<std::int64_t>() != n)
      throw std::runtime_error("VELOCITY of another step than " + std::to_string(n));
    const auto m = r.get<std::int64_t>();
    std::vector<std::int64_t> ids(static_cast<std::size_t>(m));
    for (auto& id : ids) id = r.get<std::int64_t>();
    for (const auto id : ids) {
      if (id < 0 || id >= body.points() || got[id]++)
        throw std::runtime_error("VELOCITY: point " + std::to_string(id) + " out of range/twice");
      body.u[dim * id] = r.get<double>();
      body.u[dim * id + 1] = r.get<double>();
    }
    control |= r.get<std::uint32_t>();
  }
  if (std::count(got.begin(), got.end(), 1) != body.points())
    throw std::runtime_error("VELOCITY: some points got no velocity");
  return control;
}

// ---- solid-qoi.csv (protocol doc, "The solid's series") ----------------------------------------

class Series {
 public:
  explicit Series(const std::string& dir) {
    if (dir.empty())
      return;
    out_.open(dir + "/solid-qoi.csv", std::ios::trunc);
    if (!out_)
      throw std::runtime_error("cannot write " + dir + "/solid-qoi.csv");
    out_ << "time,flag_drag,flag_lift,max_offset\n";
  }
  void row(double t, const Body& body) {
    if (!out_.is_open())
      return;
    const auto load = body.load();
    const double values[] = {t, load[0], load[1], body.largest(body.x, &body.anchor)};
    for (std::size_t i = 0; i < 4; ++i) out_ << (i ? "," : "") << shortest(values[i]);
    out_ << "\n" << std::flush;
  }
  void close() {  // before BYE: the fluid reads the file once BYE has arrived
    if (out_.is_open())
      out_.close();
  }

 private:
  std::ofstream out_;
};

// ---- The run -----------------------------------------------------------------------------------

std::int64_t number_of_steps(const Options& o) {
  // end_time / dt rounded up; a quotient within round-off of an integer is that integer (as the
  // project's solid program counts, so both programs of a scene agree on the last step).
  const double q = o.end_time / o.dt;
  return static_cast<std::int64_t>(std::ceil(q - 1e-9 * std::max(1.0, q)));
}

void say_bye(const Fluid& fluid, std::int64_t steps, std::uint32_t control) {
  for (const int fd : fluid.ranks) {
    Writer bye;
    bye.put(steps);
    bye.put(control);
    send_frame(fd, tag_bye, bye);
  }
  for (const int fd : fluid.ranks) {
    const auto answer = receive_frame(fd, tag_bye);
    Reader r{answer};
    if (r.get<std::int64_t>() != steps)
      throw std::runtime_error("the fluid counted another number of steps");
    close(fd);
  }
}

void tell_fluid(const Fluid& fluid, const std::string& message) noexcept {
  try {
    for (const int fd : fluid.ranks) {
      Writer a;  // ABORT {side 1, rank 0, message}
      a.put(std::uint32_t{1});
      a.put(std::uint32_t{0});
      a.text("spring-body: " + message);
      send_frame(fd, tag_abort, a);
    }
  } catch (...) {
    // Best effort: the connection may be gone already.
  }
}

int run(const Options& o) {
  Fluid fluid = connect_fluid(o);
  try {
    handshake(o, fluid);
    Body body(o);
    Series series(o.output);  // after HELLO: the fluid's run directory exists now
    series.row(0.0, body);
    const std::int64_t steps = number_of_steps(o);
    std::int64_t done = 0;
    std::uint32_t stop = 0;
    double offset = 0, speed = 0;
    while (done < steps && stop == 0) {
      body.compute_forces();  // f^n at x^n
      send_step(fluid, body, done);
      const std::uint32_t control = receive_velocities(fluid, body, done);
      if ((control >> 8) & 0xffu)
        stop = control;  // the fluid was stopped by a signal: stop with it after this step
      offset = body.largest(body.x, &body.anchor);
      speed = body.largest(body.u, nullptr);
      ++done;
      if (done % o.qoi_every == 0 || done == steps || stop)
        series.row(static_cast<double>(done) * o.dt, body);  // f^n acted over (t_n, t_n+1)
      for (std::size_t i = 0; i < body.x.size(); ++i) body.x[i] += o.dt * body.u[i];
    }
    series.close();
    say_bye(fluid, done, stop);
    const auto load = body.load();
    std::printf(
        "spring-body: %lld steps, %lld points, %zu fluid ranks; last step: drag %.17g N/m, "
        "lift %.17g N/m, max |x - X| %.6g m, max |u| %.6g m/s\n",
        static_cast<long long>(done), static_cast<long long>(body.points()), fluid.ranks.size(),
        load[0], load[1], offset, speed);
    return 0;
  } catch (const std::exception& e) {
    tell_fluid(fluid, e.what());
    throw;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse_options(argc, argv);
    timeout_s = o.timeout;
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spring-body: error: %s\n", e.what());
    return 1;
  }
}
