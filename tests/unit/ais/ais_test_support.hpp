#pragma once
// Test-side AIS encoder, written independently of the decoder (it builds bit strings field by
// field from ITU-R M.1371's tables and armours them), so that decoding tests compare against
// values put in, not values read back by the code under test.

#include <cstdint>
#include <string>
#include <vector>

#include "common/ais/sixbit.hpp"

namespace vfleet::ais::test {

class BitWriter {
 public:
  BitWriter& U(std::uint64_t value, int width) {
    for (int i = width - 1; i >= 0; --i) bits_ += ((value >> i) & 1U) != 0 ? '1' : '0';
    return *this;
  }
  BitWriter& S(std::int64_t value, int width) {
    const std::uint64_t mask = width >= 64 ? ~0ULL : ((1ULL << width) - 1);
    return U(static_cast<std::uint64_t>(value) & mask, width);
  }
  // Six-bit ASCII, padded with '@' to `chars`.
  BitWriter& Text(const std::string& text, int chars) {
    const std::string table = "@ABCDEFGHIJKLMNOPQRSTUVWXYZ[\\]^_ !\"#$%&'()*+,-./0123456789:;<=>?";
    for (int i = 0; i < chars; ++i) {
      const char c = i < static_cast<int>(text.size()) ? text[static_cast<std::size_t>(i)] : '@';
      U(table.find(c), 6);
    }
    return *this;
  }
  BitWriter& Raw(const std::string& bits) {
    bits_ += bits;
    return *this;
  }
  const std::string& bits() const { return bits_; }
  std::size_t size() const { return bits_.size(); }

 private:
  std::string bits_;
};

struct Armoured {
  std::string payload;
  int fill = 0;
};

inline Armoured Armour(std::string bits) {
  Armoured out;
  out.fill = static_cast<int>((6 - bits.size() % 6) % 6);
  bits.append(static_cast<std::size_t>(out.fill), '0');
  for (std::size_t i = 0; i < bits.size(); i += 6) {
    const int v = std::stoi(bits.substr(i, 6), nullptr, 2);
    out.payload += static_cast<char>(v < 40 ? v + 48 : v + 56);
  }
  return out;
}

inline std::string WithChecksum(const std::string& body) {
  unsigned sum = 0;
  for (char c : body) sum ^= static_cast<unsigned char>(c);
  static const char* hex = "0123456789ABCDEF";
  return "!" + body + "*" + hex[sum >> 4] + hex[sum & 15];
}

inline std::string SingleSentence(const std::string& bits, const std::string& channel = "A",
                                  const std::string& address = "AIVDM") {
  const Armoured a = Armour(bits);
  return WithChecksum(address + ",1,1,," + channel + "," + a.payload + "," + std::to_string(a.fill));
}

inline std::vector<std::string> MultiSentence(const std::string& bits, int sequence,
                                              const std::string& channel = "A",
                                              std::size_t chars_per_fragment = 60) {
  const Armoured a = Armour(bits);
  std::vector<std::string> out;
  const std::size_t n = (a.payload.size() + chars_per_fragment - 1) / chars_per_fragment;
  for (std::size_t i = 0; i < n; ++i) {
    const bool last = i + 1 == n;
    out.push_back(WithChecksum("AIVDM," + std::to_string(n) + "," + std::to_string(i + 1) + "," +
                               std::to_string(sequence) + "," + channel + "," +
                               a.payload.substr(i * chars_per_fragment, chars_per_fragment) + "," +
                               std::to_string(last ? a.fill : 0)));
  }
  return out;
}

inline Bits ToBits(const std::string& bits) {
  const Armoured a = Armour(bits);
  return Bits::FromArmoured(a.payload, a.fill).value();
}

// Field values in transmitted units; defaults are the "not available" codes.
struct Type1Fields {
  int type = 1, repeat = 0;
  std::uint32_t mmsi = 123456789;
  int status = 15, turn = -128, speed = 1023, accuracy = 0;
  std::int64_t lon = 181 * 600000, lat = 91 * 600000;
  int course = 3600, heading = 511, second = 60, maneuver = 0, raim = 0;
  std::uint32_t radio = 0;
};
inline std::string Type1Bits(const Type1Fields& f) {
  return BitWriter()
      .U(static_cast<std::uint64_t>(f.type), 6).U(static_cast<std::uint64_t>(f.repeat), 2).U(f.mmsi, 30)
      .U(static_cast<std::uint64_t>(f.status), 4).S(f.turn, 8).U(static_cast<std::uint64_t>(f.speed), 10)
      .U(static_cast<std::uint64_t>(f.accuracy), 1).S(f.lon, 28).S(f.lat, 27)
      .U(static_cast<std::uint64_t>(f.course), 12).U(static_cast<std::uint64_t>(f.heading), 9)
      .U(static_cast<std::uint64_t>(f.second), 6).U(static_cast<std::uint64_t>(f.maneuver), 2).U(0, 3)
      .U(static_cast<std::uint64_t>(f.raim), 1).U(f.radio, 19)
      .bits();
}

struct Type5Fields {
  std::uint32_t mmsi = 123456789;
  int version = 0;
  std::uint32_t imo = 0;
  std::string callsign, name, destination;
  int ship_type = 0, bow = 0, stern = 0, port = 0, starboard = 0, epfd = 0;
  int month = 0, day = 0, hour = 24, minute = 60, draught = 0, dte = 1;
};
inline std::string Type5Bits(const Type5Fields& f) {
  auto u = [](int v) { return static_cast<std::uint64_t>(v); };
  return BitWriter()
      .U(5, 6).U(0, 2).U(f.mmsi, 30).U(u(f.version), 2).U(f.imo, 30).Text(f.callsign, 7).Text(f.name, 20)
      .U(u(f.ship_type), 8).U(u(f.bow), 9).U(u(f.stern), 9).U(u(f.port), 6).U(u(f.starboard), 6)
      .U(u(f.epfd), 4).U(u(f.month), 4).U(u(f.day), 5).U(u(f.hour), 5).U(u(f.minute), 6)
      .U(u(f.draught), 8).Text(f.destination, 20).U(u(f.dte), 1).U(0, 1)
      .bits();
}

struct Type18Fields {
  std::uint32_t mmsi = 123456789;
  int speed = 1023, accuracy = 0;
  std::int64_t lon = 181 * 600000, lat = 91 * 600000;
  int course = 3600, heading = 511, second = 60;
  int cs = 1, display = 0, dsc = 1, band = 1, msg22 = 1, assigned = 0, raim = 0;
  std::uint32_t radio = 0;
};
inline std::string Type18Bits(const Type18Fields& f) {
  auto u = [](int v) { return static_cast<std::uint64_t>(v); };
  return BitWriter()
      .U(18, 6).U(0, 2).U(f.mmsi, 30).U(0, 8).U(u(f.speed), 10).U(u(f.accuracy), 1).S(f.lon, 28)
      .S(f.lat, 27).U(u(f.course), 12).U(u(f.heading), 9).U(u(f.second), 6).U(0, 2).U(u(f.cs), 1)
      .U(u(f.display), 1).U(u(f.dsc), 1).U(u(f.band), 1).U(u(f.msg22), 1).U(u(f.assigned), 1)
      .U(u(f.raim), 1).U(f.radio, 20)
      .bits();
}

inline std::string Type24ABits(std::uint32_t mmsi, const std::string& name) {
  return BitWriter().U(24, 6).U(0, 2).U(mmsi, 30).U(0, 2).Text(name, 20).bits();
}

inline std::string Type24BBits(std::uint32_t mmsi, int ship_type, const std::string& callsign,
                               int bow, int stern, int port, int starboard) {
  auto u = [](int v) { return static_cast<std::uint64_t>(v); };
  return BitWriter()
      .U(24, 6).U(0, 2).U(mmsi, 30).U(1, 2).U(u(ship_type), 8).Text("ABC", 3).U(7, 4).U(12345, 20)
      .Text(callsign, 7).U(u(bow), 9).U(u(stern), 9).U(u(port), 6).U(u(starboard), 6).U(0, 6)
      .bits();
}

struct Type27Fields {
  std::uint32_t mmsi = 123456789;
  int accuracy = 0, raim = 0, status = 15;
  std::int64_t lon = 181 * 600, lat = 91 * 600;
  int speed = 63, course = 511, gnss = 1;
};
inline std::string Type27Bits(const Type27Fields& f) {
  auto u = [](int v) { return static_cast<std::uint64_t>(v); };
  return BitWriter()
      .U(27, 6).U(0, 2).U(f.mmsi, 30).U(u(f.accuracy), 1).U(u(f.raim), 1).U(u(f.status), 4)
      .S(f.lon, 18).S(f.lat, 17).U(u(f.speed), 6).U(u(f.course), 9).U(u(f.gnss), 1).U(0, 1)
      .bits();
}

}  // namespace vfleet::ais::test
