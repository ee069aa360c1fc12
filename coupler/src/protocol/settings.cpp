// Names, parsing and hashing of the coupler's settings (settings.hpp).
#include "fsi/coupler/settings.hpp"

#include <array>
#include <charconv>
#include <string>

#include "fsi/common/error.hpp"

namespace fsi::coupler {

const char* side_name(Side side) {
  return side == Side::fluid ? "fluid" : "solid";
}

const char* transport_kind_name(TransportKind kind) {
  switch (kind) {
    case TransportKind::mpmd: return "mpmd";
    case TransportKind::split: return "split";
    case TransportKind::mpi_port: return "mpi-port";
    case TransportKind::socket: return "socket";
  }
  return "?";
}

TransportKind parse_transport_kind(std::string_view name) {
  for (TransportKind kind : {TransportKind::mpmd, TransportKind::split, TransportKind::mpi_port,
                             TransportKind::socket}) {
    if (name == transport_kind_name(kind))
      return kind;
  }
  FSI_FAIL("unknown coupling transport '" << name
                                          << "' (expected one of: mpmd, split, mpi-port, socket)");
}

std::uint64_t fnv1a64(std::string_view bytes) {
  // FNV-1a, 64 bit: offset basis and prime from the FNV specification.
  std::uint64_t hash = 14695981039346656037ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  return hash;
}

void SharedSettings::set(const std::string& key, const std::string& value) {
  FSI_CHECK(!key.empty() && key.find_first_of("=\n") == std::string::npos,
            "shared coupling setting: invalid key '" << key
                                                     << "' (expected non-empty, without '=' or a "
                                                        "newline)");
  FSI_CHECK(value.find('\n') == std::string::npos,
            "shared coupling setting '" << key << "': the value must not contain a newline");
  entries_[key] = value;
}

void SharedSettings::set(const std::string& key, double value) {
  // Shortest text that reads back to the same double, so equal doubles give equal text.
  std::array<char, 64> text{};
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value);
  set(key, std::string(text.data(), result.ptr));
}

void SharedSettings::set(const std::string& key, std::int64_t value) {
  set(key, std::to_string(value));
}

std::string SharedSettings::canonical_text() const {
  std::string text;
  for (const auto& [key, value] : entries_) text += key + "=" + value + "\n";
  return text;
}

std::uint64_t SharedSettings::hash() const {
  return fnv1a64(canonical_text());
}

std::map<std::string, std::string> parse_canonical_settings(std::string_view text) {
  std::map<std::string, std::string> entries;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    const std::size_t eq = line.find('=');
    if (eq != std::string_view::npos) {
      entries[std::string(line.substr(0, eq))] = std::string(line.substr(eq + 1));
    }
    if (end == std::string_view::npos)
      break;
    text.remove_prefix(end + 1);
  }
  return entries;
}

}  // namespace fsi::coupler
