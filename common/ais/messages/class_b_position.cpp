#include "common/ais/messages/class_b_position.hpp"

namespace vfleet::ais {
namespace {

ClassBKinematics ReadKinematics(const Bits& bits) {
  ClassBKinematics k;
  k.raw.speed = bits.Unsigned(46, 10);
  k.position_accurate = bits.Flag(56);
  k.raw.lon = bits.Signed(57, 28);
  k.raw.lat = bits.Signed(85, 27);
  k.raw.course = bits.Unsigned(112, 12);
  k.raw.heading = bits.Unsigned(124, 9);
  k.raw.second = bits.Unsigned(133, 6);
  k.speed_knots = SpeedFromTenthKnots(k.raw.speed);
  k.position = PositionFrom(k.raw.lon, k.raw.lat, 600000.0);
  k.course_compass_deg = CourseFromTenthDegrees(k.raw.course);
  k.heading_compass_deg = HeadingFromDegrees(k.raw.heading);
  k.utc_second = SecondFrom(k.raw.second);
  return k;
}

}  // namespace

Result<ClassBPositionReport> DecodeClassBPosition(const Bits& bits) {
  const MessageHeader header = ReadHeader(bits);
  if (auto error = CheckLength(bits, header.type, kClassBPositionBits)) return *error;
  ClassBPositionReport m;
  m.header = header;
  m.reserved = static_cast<std::uint8_t>(bits.Unsigned(38, 8));
  m.kinematics = ReadKinematics(bits);
  m.regional = static_cast<std::uint8_t>(bits.Unsigned(139, 2));
  m.carrier_sense = bits.Flag(141);
  m.has_display = bits.Flag(142);
  m.has_dsc = bits.Flag(143);
  m.whole_band = bits.Flag(144);
  m.accepts_message_22 = bits.Flag(145);
  m.assigned = bits.Flag(146);
  m.raim = bits.Flag(147);
  m.radio = bits.Unsigned(148, 20);
  return m;
}

Result<ClassBExtendedReport> DecodeClassBExtended(const Bits& bits) {
  const MessageHeader header = ReadHeader(bits);
  if (auto error = CheckLength(bits, header.type, kClassBExtendedBits)) return *error;
  ClassBExtendedReport m;
  m.header = header;
  m.reserved = static_cast<std::uint8_t>(bits.Unsigned(38, 8));
  m.kinematics = ReadKinematics(bits);
  m.regional = static_cast<std::uint8_t>(bits.Unsigned(139, 4));
  m.name = CleanText(bits.RawText(143, 20));
  m.ship_type = static_cast<std::uint8_t>(bits.Unsigned(263, 8));
  m.dimensions = ReadDimensions(bits, 271);
  m.epfd = static_cast<std::uint8_t>(bits.Unsigned(301, 4));
  m.raim = bits.Flag(305);
  m.dte = bits.Flag(306);
  m.assigned = bits.Flag(307);
  return m;
}

}  // namespace vfleet::ais
