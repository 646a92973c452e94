#include "common/ais/messages/fields.hpp"

#include <cmath>
#include <string>

namespace vfleet::ais {

MessageHeader ReadHeader(const Bits& bits) noexcept {
  return MessageHeader{static_cast<std::uint8_t>(bits.Unsigned(0, 6)),
                       static_cast<std::uint8_t>(bits.Unsigned(6, 2)), bits.Unsigned(8, 30)};
}

std::string MessageWhere(int type) { return "message type " + std::to_string(type); }

std::optional<Error> CheckLength(const Bits& bits, int type, std::size_t min_bits, std::size_t max_bits) {
  if (bits.size() < min_bits) {
    return Error{MessageWhere(type), std::to_string(bits.size()) + " bits, needs at least " +
                                         std::to_string(min_bits)};
  }
  if (max_bits != 0 && bits.size() > max_bits) {
    return Error{MessageWhere(type), std::to_string(bits.size()) + " bits, at most " +
                                         std::to_string(max_bits) + " are defined"};
  }
  return std::nullopt;
}

std::optional<GeoPoint> PositionFrom(std::int32_t lon_raw, std::int32_t lat_raw,
                                     double units_per_degree) noexcept {
  const double lon = lon_raw / units_per_degree;
  const double lat = lat_raw / units_per_degree;
  // Also rejects the "not available" codes, 181 and 91 degrees.
  if (std::fabs(lat) > 90.0 || std::fabs(lon) > 180.0) return std::nullopt;
  return GeoPoint{lat, lon};
}

std::optional<double> SpeedFromTenthKnots(std::uint32_t raw) noexcept {
  if (raw >= 1023) return std::nullopt;
  return raw / 10.0;
}

std::optional<double> CourseFromTenthDegrees(std::uint32_t raw) noexcept {
  if (raw >= 3600) return std::nullopt;
  return raw / 10.0;
}

std::optional<double> HeadingFromDegrees(std::uint32_t raw) noexcept {
  if (raw >= 360) return std::nullopt;
  return static_cast<double>(raw);
}

std::optional<std::uint8_t> SecondFrom(std::uint32_t raw) noexcept {
  if (raw >= 60) return std::nullopt;
  return static_cast<std::uint8_t>(raw);
}

std::optional<Dimensions> ReadDimensions(const Bits& bits, std::size_t start) noexcept {
  Dimensions d;
  d.to_bow_m = static_cast<std::uint16_t>(bits.Unsigned(start, 9));
  d.to_stern_m = static_cast<std::uint16_t>(bits.Unsigned(start + 9, 9));
  d.to_port_m = static_cast<std::uint8_t>(bits.Unsigned(start + 18, 6));
  d.to_starboard_m = static_cast<std::uint8_t>(bits.Unsigned(start + 24, 6));
  if (d.to_bow_m == 0 && d.to_stern_m == 0 && d.to_port_m == 0 && d.to_starboard_m == 0) {
    return std::nullopt;
  }
  return d;
}

}  // namespace vfleet::ais
