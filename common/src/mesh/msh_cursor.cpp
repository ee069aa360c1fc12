// Tokenizer of .msh files for the Gmsh reader (see msh_cursor.hpp).
#include "msh_cursor.hpp"

#include <charconv>
#include <cstring>
#include <sstream>

#include "fsi/common/error.hpp"

namespace fsi::common::msh {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

std::string printable(std::string_view token) {
  constexpr std::size_t max_shown = 40;
  std::string out;
  for (char c : token.substr(0, max_shown)) {
    out += (c >= 32 && c < 127) ? c : '?';
  }
  if (token.size() > max_shown)
    out += "...";
  return out;
}

}  // namespace

void MshCursor::skip_whitespace() {
  while (pos_ < data_.size() && is_space(data_[pos_])) {
    if (data_[pos_] == '\n')
      ++line_;
    ++pos_;
  }
}

bool MshCursor::at_end() {
  skip_whitespace();
  return pos_ >= data_.size();
}

std::string_view MshCursor::next_line(const char* expected) {
  skip_whitespace();
  token_line_ = line_;
  token_pos_ = pos_;
  if (pos_ >= data_.size())
    fail(std::string("unexpected end of file (expected ") + expected + ")");
  const std::size_t end = data_.find('\n', pos_);
  std::string_view line = data_.substr(pos_, end == std::string_view::npos ? end : end - pos_);
  if (end == std::string_view::npos) {
    pos_ = data_.size();
  } else {
    pos_ = end + 1;  // past the newline: binary data may start right after it
    ++line_;
  }
  while (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

void MshCursor::expect_line(std::string_view marker) {
  const std::string_view line = next_line(std::string(marker).c_str());
  if (line != marker) {
    fail("expected '" + std::string(marker) + "' (got '" + printable(line) + "')");
  }
}

void MshCursor::skip_section(std::string_view name) {
  const std::string end_marker = "$End" + std::string(name);
  // Section data may be binary: search the raw bytes for the end marker at a line start.
  std::size_t at = pos_;
  while (true) {
    at = data_.find(end_marker, at);
    if (at == std::string_view::npos) {
      fail("section $" + std::string(name) + " has no '" + end_marker + "' (file truncated?)");
    }
    if (at == 0 || data_[at - 1] == '\n')
      break;
    ++at;
  }
  for (std::size_t i = pos_; i < at; ++i) {
    if (data_[i] == '\n')
      ++line_;
  }
  pos_ = at;
  expect_line(end_marker);
}

std::string_view MshCursor::next_token(const char* what) {
  skip_whitespace();
  token_line_ = line_;
  token_pos_ = pos_;
  if (pos_ >= data_.size()) {
    fail(std::string("unexpected end of file (expected ") + what + ")");
  }
  const std::size_t start = pos_;
  while (pos_ < data_.size() && !is_space(data_[pos_])) ++pos_;
  const std::string_view token = data_.substr(start, pos_ - start);
  if (token.front() == '$') {
    fail(std::string("expected ") + what + ", found '" + printable(token) +
         "' (the section ends early: truncated or inconsistent counts)");
  }
  return token;
}

void MshCursor::require_bytes(std::size_t n, const char* what) {
  token_pos_ = pos_;
  if (data_.size() - pos_ < n) {
    fail(std::string("unexpected end of file (expected ") + what + ", " + std::to_string(n) +
         " bytes; binary data truncated)");
  }
}

template <class T>
T MshCursor::read_raw(const char* what) {
  require_bytes(sizeof(T), what);
  T value;
  std::memcpy(&value, data_.data() + pos_, sizeof(T));
  pos_ += sizeof(T);
  return value;
}

std::int32_t MshCursor::read_raw_int32(const char* what) {
  return read_raw<std::int32_t>(what);
}

std::uint64_t MshCursor::read_size(const char* what) {
  if (binary_) {
    return size_t_bytes_ == 8 ? read_raw<std::uint64_t>(what) : read_raw<std::uint32_t>(what);
  }
  const std::string_view token = next_token(what);
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size()) {
    fail(std::string("expected ") + what + " (a non-negative integer), got '" + printable(token) +
         "'");
  }
  return value;
}

int MshCursor::read_int(const char* what) {
  if (binary_)
    return read_raw<std::int32_t>(what);
  const std::string_view token = next_token(what);
  int value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size()) {
    fail(std::string("expected ") + what + " (an integer), got '" + printable(token) + "'");
  }
  return value;
}

double MshCursor::read_double(const char* what) {
  if (binary_)
    return read_raw<double>(what);
  const std::string_view token = next_token(what);
  double value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size()) {
    fail(std::string("expected ") + what + " (a number), got '" + printable(token) + "'");
  }
  return value;
}

std::string MshCursor::where() const {
  std::ostringstream os;
  if (binary_) {  // line numbers mean nothing once binary data (with its 0x0a bytes) starts
    os << source_ << ": byte offset " << token_pos_;
  } else {
    os << source_ << ":" << token_line_;
  }
  return os.str();
}

void MshCursor::fail(const std::string& message) const {
  throw Error(where() + ": " + message);
}

}  // namespace fsi::common::msh
