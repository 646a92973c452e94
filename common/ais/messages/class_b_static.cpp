#include "common/ais/messages/class_b_static.hpp"

namespace vfleet::ais {

bool IsAuxiliaryCraft(std::uint32_t mmsi) noexcept { return mmsi / 10000000U == 98U; }

std::uint32_t ClassBStaticPart(const Bits& bits) noexcept { return bits.Unsigned(38, 2); }

Result<ClassBStaticA> DecodeClassBStaticA(const Bits& bits) {
  const MessageHeader header = ReadHeader(bits);
  if (auto error = CheckLength(bits, header.type, kClassBStaticAMinBits, kClassBStaticAMaxBits)) {
    return *error;
  }
  return ClassBStaticA{header, CleanText(bits.RawText(40, 20))};
}

Result<ClassBStaticB> DecodeClassBStaticB(const Bits& bits) {
  const MessageHeader header = ReadHeader(bits);
  if (auto error = CheckLength(bits, header.type, kClassBStaticBBits)) return *error;
  ClassBStaticB m;
  m.header = header;
  m.ship_type = static_cast<std::uint8_t>(bits.Unsigned(40, 8));
  m.vendor_id = CleanText(bits.RawText(48, 7));
  m.unit_model = static_cast<std::uint8_t>(bits.Unsigned(66, 4));
  m.serial_number = bits.Unsigned(70, 20);
  m.callsign = CleanText(bits.RawText(90, 7));
  if (IsAuxiliaryCraft(header.mmsi)) {
    m.mothership_mmsi = bits.Unsigned(132, 30);
  } else {
    m.dimensions = ReadDimensions(bits, 132);
  }
  return m;
}

}  // namespace vfleet::ais
