#pragma once
// Little-endian primitives of MCAP records: appending them (writer) and reading them with bounds
// checks (reader), so a malformed file is an error naming where, never a read past the end.

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "common/record/mcap_format.hpp"

namespace vfleet::record {

class ByteSink {
 public:
  std::vector<std::uint8_t>& bytes() { return bytes_; }
  void U8(std::uint8_t v) { bytes_.push_back(v); }
  void U16(std::uint16_t v) { Le(v, 2); }
  void U32(std::uint32_t v) { Le(v, 4); }
  void U64(std::uint64_t v) { Le(v, 8); }
  void String(const std::string& s) {
    U32(static_cast<std::uint32_t>(s.size()));
    Raw(s.data(), s.size());
  }
  void Raw(const void* data, std::size_t size) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    bytes_.insert(bytes_.end(), p, p + size);
  }
  // Opens a record: its opcode and a length that Close() fills in.
  std::size_t Open(Op op) {
    U8(static_cast<std::uint8_t>(op));
    const std::size_t at = bytes_.size();
    U64(0);
    return at;
  }
  void Close(std::size_t at) {
    const std::uint64_t length = bytes_.size() - at - 8;
    for (int i = 0; i < 8; ++i) bytes_[at + i] = static_cast<std::uint8_t>(length >> (8 * i));
  }

 private:
  void Le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t> bytes_;
};

// Reads a record's content; every getter returns nullopt (and sets ok() false) past its end.
class ByteSource {
 public:
  ByteSource(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool ok() const { return ok_; }
  std::size_t position() const { return pos_; }
  std::size_t remaining() const { return size_ - pos_; }
  std::uint8_t U8() { return static_cast<std::uint8_t>(Le(1)); }
  std::uint16_t U16() { return static_cast<std::uint16_t>(Le(2)); }
  std::uint32_t U32() { return static_cast<std::uint32_t>(Le(4)); }
  std::uint64_t U64() { return Le(8); }
  std::string String() {
    const std::uint32_t n = U32();
    if (!Has(n)) return {};
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }
  // `n` bytes from here (nullptr and !ok() if there are not as many).
  const std::uint8_t* Take(std::uint64_t n) {
    if (!Has(n)) return nullptr;
    const std::uint8_t* p = data_ + pos_;
    pos_ += static_cast<std::size_t>(n);
    return p;
  }

 private:
  bool Has(std::uint64_t n) {
    if (!ok_ || n > size_ - pos_) {
      ok_ = false;
      return false;
    }
    return true;
  }
  std::uint64_t Le(int n) {
    if (!Has(static_cast<std::uint64_t>(n))) return 0;
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(data_[pos_ + i]) << (8 * i);
    pos_ += n;
    return v;
  }
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool ok_ = true;
};

// CRC-32 (ISO-HDLC, zlib's), as MCAP's CRC fields use; `crc` continues a running one.
std::uint32_t Crc32(std::uint32_t crc, const std::uint8_t* data, std::size_t size);

}  // namespace vfleet::record
