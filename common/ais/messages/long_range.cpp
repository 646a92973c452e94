#include "common/ais/messages/long_range.hpp"

namespace vfleet::ais {

Result<LongRangeReport> DecodeLongRange(const Bits& bits) {
  const MessageHeader header = ReadHeader(bits);
  if (auto error = CheckLength(bits, header.type, kLongRangeMinBits, kLongRangeMaxBits)) return *error;
  LongRangeReport m;
  m.header = header;
  m.position_accurate = bits.Flag(38);
  m.raim = bits.Flag(39);
  m.nav_status = static_cast<NavigationStatus>(bits.Unsigned(40, 4));
  m.raw.lon = bits.Signed(44, 18);
  m.raw.lat = bits.Signed(62, 17);
  m.raw.speed = bits.Unsigned(79, 6);
  m.raw.course = bits.Unsigned(85, 9);
  m.position_not_current = bits.Flag(94);
  m.position = PositionFrom(m.raw.lon, m.raw.lat, 600.0);
  if (m.raw.speed < 63) m.speed_knots = static_cast<double>(m.raw.speed);
  if (m.raw.course < 360) m.course_compass_deg = static_cast<double>(m.raw.course);
  return m;
}

}  // namespace vfleet::ais
