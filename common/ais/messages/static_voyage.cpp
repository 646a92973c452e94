#include "common/ais/messages/static_voyage.hpp"

namespace vfleet::ais {

Result<StaticVoyageData> DecodeStaticVoyage(const Bits& bits) {
  const MessageHeader header = ReadHeader(bits);
  if (auto error = CheckLength(bits, header.type, kStaticVoyageMinBits)) return *error;

  StaticVoyageData m;
  m.header = header;
  m.ais_version = static_cast<std::uint8_t>(bits.Unsigned(38, 2));
  if (const std::uint32_t imo = bits.Unsigned(40, 30); imo != 0) m.imo = imo;
  m.callsign = CleanText(bits.RawText(70, 7));
  m.name = CleanText(bits.RawText(112, 20));
  m.ship_type = static_cast<std::uint8_t>(bits.Unsigned(232, 8));
  m.dimensions = ReadDimensions(bits, 240);
  m.epfd = static_cast<std::uint8_t>(bits.Unsigned(270, 4));
  m.raw.eta_month = bits.Unsigned(274, 4);
  m.raw.eta_day = bits.Unsigned(278, 5);
  m.raw.eta_hour = bits.Unsigned(283, 5);
  m.raw.eta_minute = bits.Unsigned(288, 6);
  if (m.raw.eta_month >= 1 && m.raw.eta_month <= 12) m.eta.month = static_cast<std::uint8_t>(m.raw.eta_month);
  if (m.raw.eta_day >= 1 && m.raw.eta_day <= 31) m.eta.day = static_cast<std::uint8_t>(m.raw.eta_day);
  if (m.raw.eta_hour <= 23) m.eta.hour = static_cast<std::uint8_t>(m.raw.eta_hour);
  if (m.raw.eta_minute <= 59) m.eta.minute = static_cast<std::uint8_t>(m.raw.eta_minute);
  if (const std::uint32_t draught = bits.Unsigned(294, 8); draught != 0) m.draught_m = draught / 10.0;
  m.destination = CleanText(bits.RawText(302, 20));
  m.dte = bits.Flag(422);
  return m;
}

}  // namespace vfleet::ais
