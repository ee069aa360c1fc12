#pragma once
// Little-endian encoding of the protocol's fields (docs/coupling-protocol.md, "Encoding"): fixed-
// width integers, IEEE-754 doubles, and strings as a u32 byte count followed by the bytes. The
// reader checks every length against what is left and names the message it was decoding.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fsi/common/error.hpp"

namespace fsi::coupler::detail {

static_assert(std::endian::native == std::endian::little,
              "the coupling protocol is little-endian and this code writes native byte order");

using Bytes = std::vector<std::byte>;

/// @brief Appends protocol fields to a byte vector.
class ByteWriter {
 public:
  template <class T>
  void put(T value) {
    static_assert(std::is_arithmetic_v<T>);
    const auto* p = reinterpret_cast<const std::byte*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <class T>
  void put_array(std::span<const T> values) {
    static_assert(std::is_arithmetic_v<T>);
    const auto* p = reinterpret_cast<const std::byte*>(values.data());
    bytes_.insert(bytes_.end(), p, p + values.size_bytes());
  }
  void put_string(std::string_view text) {
    put(static_cast<std::uint32_t>(text.size()));
    const auto* p = reinterpret_cast<const std::byte*>(text.data());
    bytes_.insert(bytes_.end(), p, p + text.size());
  }
  void put_raw(std::string_view text) {
    const auto* p = reinterpret_cast<const std::byte*>(text.data());
    bytes_.insert(bytes_.end(), p, p + text.size());
  }
  void reserve(std::size_t n) { bytes_.reserve(n); }
  Bytes take() { return std::move(bytes_); }

 private:
  Bytes bytes_;
};

/// @brief Reads protocol fields from a received message; throws fsi::common::Error naming the
/// message (what) when it is shorter than its fields say.
class ByteReader {
 public:
  ByteReader(std::span<const std::byte> bytes, std::string what)
      : bytes_(bytes), what_(std::move(what)) {}

  template <class T>
  T get() {
    static_assert(std::is_arithmetic_v<T>);
    require(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  template <class T>
  std::vector<T> get_array(std::size_t count) {
    static_assert(std::is_arithmetic_v<T>);
    FSI_CHECK(count <= remaining() / sizeof(T), what_ << ": announces " << count << " values of "
                                                      << sizeof(T) << " bytes but only "
                                                      << remaining() << " bytes remain");
    std::vector<T> values(count);
    if (count > 0)  // an empty vector's data() may be null, which memcpy must not get
      std::memcpy(values.data(), bytes_.data() + pos_, count * sizeof(T));
    pos_ += count * sizeof(T);
    return values;
  }
  std::string get_string() {
    const auto size = get<std::uint32_t>();
    require(size);
    std::string text(reinterpret_cast<const char*>(bytes_.data() + pos_), size);
    pos_ += size;
    return text;
  }
  std::string get_raw(std::size_t size) {
    require(size);
    std::string text(reinterpret_cast<const char*>(bytes_.data() + pos_), size);
    pos_ += size;
    return text;
  }
  [[nodiscard]] std::size_t remaining() const { return bytes_.size() - pos_; }
  /// @brief Throw unless every byte was read (a longer message than its fields is malformed too).
  void expect_end() const {
    FSI_CHECK(remaining() == 0, what_ << ": " << remaining() << " unexpected trailing bytes");
  }

 private:
  void require(std::size_t n) const {
    FSI_CHECK(n <= remaining(),
              what_ << ": truncated (needs " << n << " more bytes, has " << remaining() << ")");
  }
  std::span<const std::byte> bytes_;
  std::size_t pos_ = 0;
  std::string what_;
};

}  // namespace fsi::coupler::detail
