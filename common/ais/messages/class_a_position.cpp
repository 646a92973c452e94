#include "common/ais/messages/class_a_position.hpp"

#include <algorithm>

namespace vfleet::ais {

Result<ClassAPositionReport> DecodeClassAPosition(const Bits& bits) {
  const MessageHeader header = ReadHeader(bits);
  if (auto error = CheckLength(bits, header.type, kClassAPositionMinBits)) return *error;

  ClassAPositionReport m;
  m.header = header;
  m.nav_status = static_cast<NavigationStatus>(bits.Unsigned(38, 4));
  m.raw.turn = bits.Signed(42, 8);
  m.raw.speed = bits.Unsigned(50, 10);
  m.position_accurate = bits.Flag(60);
  m.raw.lon = bits.Signed(61, 28);
  m.raw.lat = bits.Signed(89, 27);
  m.raw.course = bits.Unsigned(116, 12);
  m.raw.heading = bits.Unsigned(128, 9);
  m.raw.second = bits.Unsigned(137, 6);
  m.maneuver = static_cast<std::uint8_t>(bits.Unsigned(143, 2));
  m.raim = bits.Flag(148);
  m.radio = bits.Unsigned(149, std::min<std::size_t>(19, bits.size() - 149));

  switch (m.raw.turn) {
    case -128: m.turn_kind = TurnKind::kNotAvailable; break;
    case -127: m.turn_kind = TurnKind::kFastPort; break;
    case 127: m.turn_kind = TurnKind::kFastStarboard; break;
    default: {
      // The indicator sends 4.733 * sqrt(rate in deg/min), signed.
      const double root = m.raw.turn / 4.733;
      m.turn_kind = TurnKind::kRate;
      m.rate_of_turn_deg_per_min = m.raw.turn < 0 ? -root * root : root * root;
    }
  }
  m.speed_knots = SpeedFromTenthKnots(m.raw.speed);
  m.position = PositionFrom(m.raw.lon, m.raw.lat, 600000.0);
  m.course_compass_deg = CourseFromTenthDegrees(m.raw.course);
  m.heading_compass_deg = HeadingFromDegrees(m.raw.heading);
  m.utc_second = SecondFrom(m.raw.second);
  return m;
}

}  // namespace vfleet::ais
