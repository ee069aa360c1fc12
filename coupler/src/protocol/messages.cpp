// Encoding and decoding of the protocol messages (messages.hpp, docs/coupling-protocol.md).
#include "protocol/messages.hpp"

#include <string_view>

namespace fsi::coupler::detail {
namespace {

// First 8 bytes of HELLO: tells a coupler peer from anything else that reached the port.
constexpr std::string_view hello_magic = "fsi-cplr";

void check_count(std::int64_t m, const std::string& what) {
  FSI_CHECK(m >= 0, what << ": negative node count " << m);
}

}  // namespace

Bytes encode_hello(const Hello& hello) {
  ByteWriter w;
  w.put_raw(hello_magic);
  w.put(hello.version);
  w.put(encode_side(hello.side));
  w.put(hello.dim);
  w.put(hello.num_ranks);
  w.put(hello.solid_nodes);
  w.put(hello.fluid_nodes);
  w.put(hello.fluid_cells);
  w.put(hello.settings_hash);
  w.put_string(hello.program);
  w.put_string(hello.settings_text);
  return w.take();
}

Hello decode_hello(std::span<const std::byte> bytes) {
  ByteReader r(bytes, "coupling handshake (HELLO)");
  const std::string magic = bytes.size() >= hello_magic.size() ? r.get_raw(hello_magic.size()) : "";
  FSI_CHECK(magic == hello_magic,
            "coupling handshake: the partner is not an fsi coupler (the "
            "first message does not start with \""
                << hello_magic << "\")");
  Hello h;
  h.version = r.get<std::uint32_t>();
  // Only the version is certain to be readable when the layouts differ: stop before reading more.
  if (h.version != protocol_version)
    return h;
  h.side = decode_side(r.get<std::uint32_t>(), "HELLO");
  h.dim = r.get<std::uint32_t>();
  h.num_ranks = r.get<std::uint32_t>();
  h.solid_nodes = r.get<std::int64_t>();
  h.fluid_nodes = r.get<std::int64_t>();
  h.fluid_cells = r.get<std::int64_t>();
  h.settings_hash = r.get<std::uint64_t>();
  h.program = r.get_string();
  h.settings_text = r.get_string();
  r.expect_end();
  return h;
}

Bytes encode_boxes(int dim, const std::vector<double>& boxes) {
  ByteWriter w;
  w.put(static_cast<std::uint32_t>(boxes.size() / (2 * static_cast<std::size_t>(dim))));
  w.put_array<double>(boxes);
  return w.take();
}

std::vector<double> decode_boxes(std::span<const std::byte> bytes, int dim, int num_fluid_ranks) {
  ByteReader r(bytes, "fluid bounding boxes (BOXES)");
  const auto n = r.get<std::uint32_t>();
  FSI_CHECK(static_cast<int>(n) == num_fluid_ranks,
            "BOXES: " << n << " boxes for " << num_fluid_ranks << " fluid ranks");
  std::vector<double> boxes = r.get_array<double>(static_cast<std::size_t>(2 * dim) * n);
  r.expect_end();
  return boxes;
}

Bytes encode_step(std::int64_t step, std::span<const std::int64_t> ids,
                  std::span<const double> positions, std::span<const double> forces,
                  std::uint32_t control) {
  ByteWriter w;
  w.reserve(20 + ids.size_bytes() + positions.size_bytes() + forces.size_bytes());
  w.put(step);
  w.put(static_cast<std::int64_t>(ids.size()));
  w.put_array(ids);
  w.put_array(positions);
  w.put_array(forces);
  w.put(control);
  return w.take();
}

NodeBlock decode_step(std::span<const std::byte> bytes, int dim, const std::string& what) {
  ByteReader r(bytes, what);
  NodeBlock b;
  b.step = r.get<std::int64_t>();
  const auto m = r.get<std::int64_t>();
  check_count(m, what);
  b.ids = r.get_array<std::int64_t>(static_cast<std::size_t>(m));
  b.first = r.get_array<double>(static_cast<std::size_t>(m) * dim);
  b.second = r.get_array<double>(static_cast<std::size_t>(m) * dim);
  b.control = r.get<std::uint32_t>();
  r.expect_end();
  return b;
}

Bytes encode_velocity(std::int64_t step, std::span<const std::int64_t> ids,
                      std::span<const double> velocities, std::uint32_t control) {
  ByteWriter w;
  w.reserve(20 + ids.size_bytes() + velocities.size_bytes());
  w.put(step);
  w.put(static_cast<std::int64_t>(ids.size()));
  w.put_array(ids);
  w.put_array(velocities);
  w.put(control);
  return w.take();
}

NodeBlock decode_velocity(std::span<const std::byte> bytes, int dim, const std::string& what) {
  ByteReader r(bytes, what);
  NodeBlock b;
  b.step = r.get<std::int64_t>();
  const auto m = r.get<std::int64_t>();
  check_count(m, what);
  b.ids = r.get_array<std::int64_t>(static_cast<std::size_t>(m));
  b.first = r.get_array<double>(static_cast<std::size_t>(m) * dim);
  b.control = r.get<std::uint32_t>();
  r.expect_end();
  return b;
}

Bytes encode_bye(std::int64_t steps, std::uint32_t control) {
  ByteWriter w;
  w.put(steps);
  w.put(control);
  return w.take();
}

Bye decode_bye(std::span<const std::byte> bytes, const std::string& what) {
  ByteReader r(bytes, what);
  Bye b;
  b.steps = r.get<std::int64_t>();
  b.control = r.get<std::uint32_t>();
  r.expect_end();
  return b;
}

}  // namespace fsi::coupler::detail
