#include "common/ais/messages/aid_to_navigation.hpp"

namespace vfleet::ais {

Result<AidToNavigationReport> DecodeAidToNavigation(const Bits& bits) {
  const MessageHeader header = ReadHeader(bits);
  if (auto error = CheckLength(bits, header.type, kAidToNavigationMinBits, kAidToNavigationMaxBits)) {
    return *error;
  }
  AidToNavigationReport m;
  m.header = header;
  m.aid_type = static_cast<std::uint8_t>(bits.Unsigned(38, 5));
  // The extension continues the name: join the raw characters first, so that padding inside the
  // first 20 characters ends the name and trailing spaces of the first part survive when the
  // extension follows them.
  const std::size_t extension_chars = (bits.size() - kAidToNavigationMinBits) / 6;
  m.name = CleanText(bits.RawText(43, 20) + bits.RawText(272, extension_chars));
  m.position_accurate = bits.Flag(163);
  m.raw.lon = bits.Signed(164, 28);
  m.raw.lat = bits.Signed(192, 27);
  m.position = PositionFrom(m.raw.lon, m.raw.lat, 600000.0);
  m.dimensions = ReadDimensions(bits, 219);
  m.epfd = static_cast<std::uint8_t>(bits.Unsigned(249, 4));
  m.raw.second = bits.Unsigned(253, 6);
  m.utc_second = SecondFrom(m.raw.second);
  m.off_position = bits.Flag(259);
  m.regional = static_cast<std::uint8_t>(bits.Unsigned(260, 8));
  m.raim = bits.Flag(268);
  m.virtual_aid = bits.Flag(269);
  m.assigned = bits.Flag(270);
  return m;
}

}  // namespace vfleet::ais
