#include "fsi/common/summary_writer.hpp"

#include <cmath>
#include <cstdio>

#include "fsi/common/atomic_file.hpp"
#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"

namespace fsi::common {
namespace {

bool is_valid_key(std::string_view key) {
  const auto letter = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
  };
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  if (key.empty() || !letter(key.front())) {
    return false;
  }
  for (const char c : key) {
    if (!letter(c) && !digit(c) && c != '.') {
      return false;
    }
  }
  return true;
}

/// A YAML float: the shortest exact decimal, with ".0" added where there is no dot (1 -> 1.0,
/// 1e+20 -> 1.0e+20), so that both YAML 1.1 and 1.2 readers see a float.
std::string yaml_float(double value) {
  if (std::isnan(value)) {
    return ".nan";
  }
  if (std::isinf(value)) {
    return value > 0 ? ".inf" : "-.inf";
  }
  // YAML 1.1 readers (PyYAML) need a dot in a float, "1e+20" alone reads as a string there.
  std::string text = format_double_exact(value);
  if (text.find('.') == std::string::npos) {
    const std::size_t exponent = text.find('e');
    text.insert(exponent == std::string::npos ? text.size() : exponent, ".0");
  }
  return text;
}

/// A YAML double-quoted scalar: backslash, quote and control characters escaped.
std::string yaml_quoted(std::string_view value) {
  std::string text = "\"";
  for (const char c : value) {
    switch (c) {
      case '"': text += "\\\""; break;
      case '\\': text += "\\\\"; break;
      case '\n': text += "\\n"; break;
      case '\t': text += "\\t"; break;
      case '\r': text += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof(escaped), "\\x%02x", static_cast<unsigned>(c));
          text += escaped;
        } else {
          text += c;
        }
    }
  }
  return text + "\"";
}

}  // namespace

void SummaryWriter::set_text(std::string_view key, std::string value_text) {
  FSI_CHECK(is_valid_key(key),
            "summary.yaml: key '" << key << "' must match [A-Za-z_][A-Za-z0-9_.]*");
  for (auto& [existing, text] : entries_) {
    if (existing == key) {
      text = std::move(value_text);
      return;
    }
  }
  entries_.emplace_back(std::string(key), std::move(value_text));
}

void SummaryWriter::set(std::string_view key, double value) {
  set_text(key, yaml_float(value));
}
void SummaryWriter::set(std::string_view key, std::int64_t value) {
  set_text(key, std::to_string(value));
}
void SummaryWriter::set(std::string_view key, bool value) {
  set_text(key, value ? "true" : "false");
}
void SummaryWriter::set(std::string_view key, std::string_view value) {
  set_text(key, yaml_quoted(value));
}

std::string SummaryWriter::text() const {
  std::string text;
  for (const auto& [key, value] : entries_) {
    text += key + ": " + value + "\n";
  }
  return text;
}

void SummaryWriter::write(MPI_Comm comm, const std::filesystem::path& file) const {
  std::string problem;
  if (comm_rank(comm) == 0) {
    try {
      write_file_atomically(file, text());
    } catch (const Error& e) {
      problem = e.what();
    }
  }
  collective_output_check(comm, problem.empty(), problem);
}

}  // namespace fsi::common
