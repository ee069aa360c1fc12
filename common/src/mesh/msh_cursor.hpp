#pragma once
// Private to the Gmsh reader: a read position in a .msh 4.1 file held in memory, which reads the
// file's fields as text tokens (ASCII files, and the text parts of binary files) or as raw
// little-endian values (the data of binary files), and names its position in every error:
// "file:line N" for ASCII files, "file: byte offset N" for binary ones.
#include <cstdint>
#include <string>
#include <string_view>

namespace fsi::common::msh {

class MshCursor {
 public:
  MshCursor(std::string_view data, std::string source) : data_(data), source_(std::move(source)) {}

  /// Switch the number fields to raw binary (after $MeshFormat says file-type 1), with the given
  /// byte width of the format's size_t fields (the header's data-size).
  void set_binary(int size_t_bytes) {
    binary_ = true;
    size_t_bytes_ = size_t_bytes;
  }
  bool binary() const { return binary_; }
  /// Bytes not read yet: an upper bound for any count the file declares (reserve no more).
  std::size_t remaining() const { return data_.size() - pos_; }

  /// True when only whitespace is left.
  bool at_end();
  /// The next text line (trimmed of '\r'), skipping blank lines; fails at end of file.
  std::string_view next_line(const char* expected);
  /// Skip whitespace and check that the next line is exactly `marker` (e.g. "$EndNodes").
  void expect_line(std::string_view marker);
  /// Skip everything up to and including the line `$End<name>`.
  void skip_section(std::string_view name);

  /// A size_t field (non-negative integer; data-size bytes in binary).
  std::uint64_t read_size(const char* what);
  /// An int field (4 bytes in binary).
  int read_int(const char* what);
  /// A double field (8 bytes in binary).
  double read_double(const char* what);
  /// One raw 4-byte int in binary, regardless of mode (the endianness check in $MeshFormat).
  std::int32_t read_raw_int32(const char* what);

  /// "file:N" (line, ASCII file) or "file: byte offset N" (binary file) of the last field read.
  std::string where() const;
  const std::string& source() const { return source_; }
  /// Throw fsi::common::Error "<where>: <message>".
  [[noreturn]] void fail(const std::string& message) const;

 private:
  void skip_whitespace();
  std::string_view next_token(const char* what);
  void require_bytes(std::size_t n, const char* what);
  template <class T>
  T read_raw(const char* what);

  std::string_view data_;
  std::string source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;        // line number of pos_ (text mode)
  std::size_t token_line_ = 1;  // line of the last token started (for error positions)
  std::size_t token_pos_ = 0;   // byte offset of the last field started
  bool binary_ = false;
  int size_t_bytes_ = 8;
};

}  // namespace fsi::common::msh
