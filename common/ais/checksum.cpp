#include "common/ais/checksum.hpp"

namespace vfleet::ais {
namespace {

int HexDigit(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

}  // namespace

std::uint8_t NmeaChecksum(std::string_view body) noexcept {
  std::uint8_t sum = 0;
  for (char c : body) sum ^= static_cast<std::uint8_t>(c);
  return sum;
}

std::optional<std::uint8_t> ParseHexByte(std::string_view text) noexcept {
  if (text.size() != 2) return std::nullopt;
  const int hi = HexDigit(text[0]);
  const int lo = HexDigit(text[1]);
  if (hi < 0 || lo < 0) return std::nullopt;
  return static_cast<std::uint8_t>(hi * 16 + lo);
}

std::string FormatHexByte(std::uint8_t value) {
  static constexpr char kDigits[] = "0123456789ABCDEF";
  return std::string{kDigits[value >> 4], kDigits[value & 0x0F]};
}

}  // namespace vfleet::ais
