#pragma once
// What every message shares: the header, and the field encodings that several messages use
// (positions, speed, course, heading, dimensions). Each conversion turns the "not available"
// codes, and values outside their defined range, into std::nullopt: a consumer never sees 91 deg
// of latitude or a heading of 511.

#include <cstddef>
#include <cstdint>
#include <optional>

#include "common/ais/sixbit.hpp"
#include "common/core/error.hpp"
#include "common/core/local_frame.hpp"

namespace vfleet::ais {

struct MessageHeader {
  std::uint8_t type = 0;    // 1..27
  std::uint8_t repeat = 0;  // times the message has been repeated, 0..3
  std::uint32_t mmsi = 0;   // Maritime Mobile Service Identity, 30 bits
};

inline constexpr std::size_t kHeaderBits = 38;
MessageHeader ReadHeader(const Bits& bits) noexcept;

// The error for a message of `type` whose length is outside [min_bits, max_bits].
std::optional<Error> CheckLength(const Bits& bits, int type, std::size_t min_bits,
                                 std::size_t max_bits = 0);  // 0: no upper bound
std::string MessageWhere(int type);  // "message type 5"

// Positions: `units_per_degree` is 600000 (1/10000 minute) for most messages, 600 for type 27.
std::optional<GeoPoint> PositionFrom(std::int32_t lon_raw, std::int32_t lat_raw,
                                     double units_per_degree) noexcept;

// Speed over ground in 1/10 knot, 10 bits: 1023 = not available, 1022 = 102.2 knots or more.
std::optional<double> SpeedFromTenthKnots(std::uint32_t raw) noexcept;

// Course over ground in 1/10 degree, 12 bits: 3600 = not available, above that undefined.
std::optional<double> CourseFromTenthDegrees(std::uint32_t raw) noexcept;

// True heading in degrees, 9 bits: 511 = not available, 360..510 undefined.
std::optional<double> HeadingFromDegrees(std::uint32_t raw) noexcept;

// UTC second of the report, 6 bits: 60 = not available, 61-63 = positioning system modes.
std::optional<std::uint8_t> SecondFrom(std::uint32_t raw) noexcept;

// Dimensions to the position reference point, in metres. All four zero means "not available";
// a single zero is legitimate (reference point at the bow, or a length-only report).
struct Dimensions {
  std::uint16_t to_bow_m = 0;        // 9 bits; 511 = 511 m or more
  std::uint16_t to_stern_m = 0;      // 9 bits
  std::uint8_t to_port_m = 0;        // 6 bits; 63 = 63 m or more
  std::uint8_t to_starboard_m = 0;   // 6 bits
  double length_m() const noexcept { return static_cast<double>(to_bow_m) + to_stern_m; }
  double beam_m() const noexcept { return static_cast<double>(to_port_m) + to_starboard_m; }
};
// Reads the 30-bit block at `start`.
std::optional<Dimensions> ReadDimensions(const Bits& bits, std::size_t start) noexcept;

}  // namespace vfleet::ais
