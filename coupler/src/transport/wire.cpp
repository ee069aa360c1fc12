// Tag names, side codes and the ABORT message (wire.hpp, docs/coupling-protocol.md).
#include "transport/wire.hpp"

namespace fsi::coupler::detail {

const char* tag_name(int tag) {
  switch (tag) {
    case tag_connect: return "CONNECT";
    case tag_endpoints: return "ENDPOINTS";
    case tag_ident: return "IDENT";
    case tag_processes: return "PROCESSES";
    case tag_hello: return "HELLO";
    case tag_boxes: return "BOXES";
    case tag_step: return "STEP";
    case tag_velocity: return "VELOCITY";
    case tag_bye: return "BYE";
    case tag_abort: return "ABORT";
    default: return "unknown message";
  }
}

std::uint32_t encode_side(Side side) {
  return side == Side::fluid ? 0 : 1;
}

Side decode_side(std::uint32_t code, const char* what) {
  FSI_CHECK(code <= 1, what << ": invalid side code " << code << " (expected 0 fluid, 1 solid)");
  return code == 0 ? Side::fluid : Side::solid;
}

Bytes encode_abort(const Abort& abort) {
  ByteWriter w;
  w.put(encode_side(abort.side));
  w.put(abort.rank);
  w.put_string(abort.message);
  return w.take();
}

Abort decode_abort(std::span<const std::byte> bytes) {
  ByteReader r(bytes, "partner's ABORT message");
  Abort a;
  a.side = decode_side(r.get<std::uint32_t>(), "ABORT");
  a.rank = r.get<std::uint32_t>();
  a.message = r.get_string();
  return a;
}

}  // namespace fsi::coupler::detail
