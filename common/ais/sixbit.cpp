#include "common/ais/sixbit.hpp"

#include "common/ais/text_util.hpp"

namespace vfleet::ais {
namespace {

// '0'..'W' carry 0..39 and '`'..'w' carry 40..63.
int ArmourValue(char c) noexcept {
  if (c >= '0' && c <= 'W') return c - '0';
  if (c >= '`' && c <= 'w') return c - '`' + 40;
  return -1;
}

}  // namespace

Result<Bits> Bits::FromArmoured(std::string_view armoured, int fill_bits) {
  if (fill_bits < 0 || fill_bits > 5) {
    return Error{"fill bits", "expected 0-5, got " + std::to_string(fill_bits)};
  }
  if (armoured.empty()) return Error{"payload", "empty"};
  Bits out;
  out.bits_.reserve(armoured.size() * 6);
  for (std::size_t i = 0; i < armoured.size(); ++i) {
    const int value = ArmourValue(armoured[i]);
    if (value < 0) {
      return Error{"payload", "character '" + Excerpt(armoured.substr(i, 1)) + "' at position " +
                                  std::to_string(i + 1) + " is not six-bit armour"};
    }
    for (int bit = 5; bit >= 0; --bit) out.bits_.push_back(static_cast<std::uint8_t>((value >> bit) & 1));
  }
  out.bits_.resize(out.bits_.size() - static_cast<std::size_t>(fill_bits));
  return out;
}

std::uint32_t Bits::Unsigned(std::size_t start, std::size_t width) const noexcept {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < width && i < 32; ++i) {
    const std::size_t at = start + i;
    value = (value << 1) | (at < bits_.size() ? bits_[at] : 0U);
  }
  return value;
}

std::int32_t Bits::Signed(std::size_t start, std::size_t width) const noexcept {
  if (width == 0 || width > 32) return 0;
  const auto raw = static_cast<std::int64_t>(Unsigned(start, width));
  const std::int64_t sign = std::int64_t{1} << (width - 1);
  return static_cast<std::int32_t>((raw & sign) != 0 ? raw - (sign << 1) : raw);
}

std::string Bits::RawText(std::size_t start, std::size_t chars) const {
  std::string out;
  out.reserve(chars);
  for (std::size_t i = 0; i < chars; ++i) {
    const auto v = Unsigned(start + 6 * i, 6);
    // Six-bit ASCII: 0..31 are '@'..'_', 32..63 are ' '..'?'.
    out += static_cast<char>(v < 32 ? v + 64 : v);
  }
  return out;
}

std::string CleanText(std::string_view raw) {
  const auto at = raw.find('@');
  if (at != std::string_view::npos) raw = raw.substr(0, at);
  while (!raw.empty() && raw.back() == ' ') raw.remove_suffix(1);
  return std::string(raw);
}

}  // namespace vfleet::ais
