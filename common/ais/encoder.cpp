#include "common/ais/encoder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "common/ais/checksum.hpp"

namespace vfleet::ais {
namespace {

// Bits appended most significant first, as the decoders read them.
class BitBuilder {
 public:
  BitBuilder& Unsigned(std::uint64_t value, int width) {
    for (int i = width - 1; i >= 0; --i) bits_.push_back(static_cast<std::uint8_t>((value >> i) & 1U));
    return *this;
  }
  BitBuilder& Signed(std::int64_t value, int width) {
    return Unsigned(static_cast<std::uint64_t>(value) & ((std::uint64_t{1} << width) - 1), width);
  }
  BitBuilder& Flag(bool value) { return Unsigned(value ? 1 : 0, 1); }
  // `chars` six-bit characters, padded with '@'.
  BitBuilder& Text(std::string_view text, std::size_t chars) {
    for (std::size_t i = 0; i < chars; ++i) Unsigned(i < text.size() ? SixBit(text[i]) : 0, 6);
    return *this;
  }
  BitBuilder& Header(const MessageHeader& h) { return Unsigned(h.type, 6).Unsigned(h.repeat, 2).Unsigned(h.mmsi, 30); }
  BitBuilder& Dims(const std::optional<Dimensions>& d) {
    const Dimensions v = d.value_or(Dimensions{});
    return Unsigned(std::min<unsigned>(v.to_bow_m, 511), 9)
        .Unsigned(std::min<unsigned>(v.to_stern_m, 511), 9)
        .Unsigned(std::min<unsigned>(v.to_port_m, 63), 6)
        .Unsigned(std::min<unsigned>(v.to_starboard_m, 63), 6);
  }
  // Longitude then latitude in 1/10000 minute; 181 and 91 degrees when unknown.
  BitBuilder& Position(const std::optional<GeoPoint>& p) {
    const double lon = p ? p->lon_deg : 181.0;
    const double lat = p ? p->lat_deg : 91.0;
    return Signed(std::lround(lon * 600000.0), 28).Signed(std::lround(lat * 600000.0), 27);
  }
  BitBuilder& Speed(const std::optional<double>& knots) {
    return Unsigned(knots ? std::min<long>(std::lround(std::max(*knots, 0.0) * 10.0), 1022) : 1023, 10);
  }
  BitBuilder& Course(const std::optional<double>& deg) {
    return Unsigned(deg ? static_cast<unsigned>(std::lround(Wrap360(*deg) * 10.0)) % 3600 : 3600, 12);
  }
  BitBuilder& Heading(const std::optional<double>& deg) {
    return Unsigned(deg ? static_cast<unsigned>(std::lround(Wrap360(*deg))) % 360 : 511, 9);
  }
  BitBuilder& Second(const std::optional<std::uint8_t>& s) { return Unsigned(s && *s < 60 ? *s : 60, 6); }

  Payload Armour() const {
    Payload out;
    out.fill_bits = static_cast<int>((6 - bits_.size() % 6) % 6);
    std::vector<std::uint8_t> bits = bits_;
    bits.insert(bits.end(), static_cast<std::size_t>(out.fill_bits), 0);
    for (std::size_t i = 0; i < bits.size(); i += 6) {
      unsigned v = 0;
      for (std::size_t j = 0; j < 6; ++j) v = (v << 1) | bits[i + j];
      out.armoured += static_cast<char>(v < 40 ? v + 48 : v + 56);
    }
    return out;
  }

 private:
  static double Wrap360(double deg) {
    const double w = std::fmod(deg, 360.0);
    return w < 0 ? w + 360.0 : w;
  }
  static unsigned SixBit(char c) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
    if (c >= '@' && c <= '_') return static_cast<unsigned>(c - '@');
    if (c >= ' ' && c <= '?') return static_cast<unsigned>(c - ' ' + 32);
    return static_cast<unsigned>('?' - ' ' + 32);
  }
  std::vector<std::uint8_t> bits_;
};

}  // namespace

Payload Encode(const ClassAPositionReport& m) {
  BitBuilder b;
  b.Header(m.header).Unsigned(static_cast<unsigned>(m.nav_status), 4);
  switch (m.turn_kind) {
    case TurnKind::kNotAvailable: b.Signed(-128, 8); break;
    case TurnKind::kFastPort: b.Signed(-127, 8); break;
    case TurnKind::kFastStarboard: b.Signed(127, 8); break;
    case TurnKind::kRate: {
      const double rate = m.rate_of_turn_deg_per_min.value_or(0.0);
      const long code = std::lround(4.733 * std::sqrt(std::abs(rate)));
      b.Signed(std::clamp<long>(rate < 0 ? -code : code, -126, 126), 8);
    }
  }
  b.Speed(m.speed_knots).Flag(m.position_accurate).Position(m.position).Course(m.course_compass_deg);
  b.Heading(m.heading_compass_deg).Second(m.utc_second).Unsigned(m.maneuver, 2).Unsigned(0, 3).Flag(m.raim);
  return b.Unsigned(m.radio, 19).Armour();
}

Payload Encode(const StaticVoyageData& m) {
  BitBuilder b;
  b.Header(m.header).Unsigned(m.ais_version, 2).Unsigned(m.imo.value_or(0), 30).Text(m.callsign, 7).Text(m.name, 20);
  b.Unsigned(m.ship_type, 8).Dims(m.dimensions).Unsigned(m.epfd, 4);
  b.Unsigned(m.eta.month.value_or(0), 4).Unsigned(m.eta.day.value_or(0), 5);
  b.Unsigned(m.eta.hour.value_or(24), 5).Unsigned(m.eta.minute.value_or(60), 6);
  b.Unsigned(m.draught_m ? std::min<long>(std::lround(*m.draught_m * 10.0), 255) : 0, 8);
  return b.Text(m.destination, 20).Flag(m.dte).Unsigned(0, 1).Armour();
}

Payload Encode(const ClassBPositionReport& m) {
  const ClassBKinematics& k = m.kinematics;
  BitBuilder b;
  b.Header(m.header).Unsigned(m.reserved, 8).Speed(k.speed_knots).Flag(k.position_accurate).Position(k.position);
  b.Course(k.course_compass_deg).Heading(k.heading_compass_deg).Second(k.utc_second).Unsigned(m.regional, 2);
  b.Flag(m.carrier_sense).Flag(m.has_display).Flag(m.has_dsc).Flag(m.whole_band).Flag(m.accepts_message_22);
  return b.Flag(m.assigned).Flag(m.raim).Unsigned(m.radio, 20).Armour();
}

Payload Encode(const ClassBStaticA& m) {
  BitBuilder b;
  return b.Header(m.header).Unsigned(0, 2).Text(m.name, 20).Unsigned(0, 8).Armour();
}

Payload Encode(const ClassBStaticB& m) {
  BitBuilder b;
  b.Header(m.header).Unsigned(1, 2).Unsigned(m.ship_type, 8).Text(m.vendor_id.substr(0, 3), 3);
  b.Unsigned(m.unit_model, 4).Unsigned(m.serial_number, 20).Text(m.callsign, 7);
  if (m.mothership_mmsi) {
    b.Unsigned(*m.mothership_mmsi, 30);
  } else {
    b.Dims(m.dimensions);
  }
  return b.Unsigned(0, 6).Armour();
}

std::vector<std::string> ToSentences(const Payload& payload, char channel, int sequence, std::string_view talker) {
  constexpr std::size_t kPerSentence = 60;
  const std::size_t count = std::max<std::size_t>(1, (payload.armoured.size() + kPerSentence - 1) / kPerSentence);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < count; ++i) {
    const bool last = i + 1 == count;
    std::string body = std::string(talker) + "VDM," + std::to_string(count) + "," + std::to_string(i + 1) + "," +
                       (count > 1 ? std::to_string(sequence % 10) : "") + "," + channel + "," +
                       payload.armoured.substr(i * kPerSentence, kPerSentence) + "," +
                       std::to_string(last ? payload.fill_bits : 0);
    out.push_back("!" + body + "*" + FormatHexByte(NmeaChecksum(body)));
  }
  return out;
}

}  // namespace vfleet::ais
