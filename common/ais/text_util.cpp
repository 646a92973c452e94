#include "common/ais/text_util.hpp"

#include "common/ais/checksum.hpp"

namespace vfleet::ais {

std::string Excerpt(std::string_view text, std::size_t max_chars) {
  std::string out;
  const bool cut = text.size() > max_chars;
  if (cut) text = text.substr(0, max_chars);
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7F) {
      out += c;
    } else {
      out += "\\x" + FormatHexByte(byte);
    }
  }
  if (cut) out += "...";
  return out;
}

bool IsAllDigits(std::string_view text) noexcept {
  if (text.empty()) return false;
  for (char c : text) {
    if (c < '0' || c > '9') return false;
  }
  return true;
}

}  // namespace vfleet::ais
