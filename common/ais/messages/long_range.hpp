#pragma once
// Type 27: long-range position report, for satellite reception: coarse position (1/10 minute),
// whole knots and degrees.

#include <cstdint>
#include <optional>

#include "common/ais/messages/codes.hpp"
#include "common/ais/messages/fields.hpp"
#include "common/core/result.hpp"

namespace vfleet::ais {

struct LongRangeReport {
  MessageHeader header;
  bool position_accurate = false;
  bool raim = false;
  NavigationStatus nav_status = NavigationStatus::kNotDefined;
  std::optional<GeoPoint> position;
  std::optional<double> speed_knots;         // 0..62; 63 = not available
  std::optional<double> course_compass_deg;  // 0..359; 511 = not available
  // The raw bit: true = the position is not the current GNSS position (M.1371-5; "latency over
  // 5 s" in -4).
  bool position_not_current = false;

  struct Raw {
    std::int32_t lon = 181 * 600;
    std::int32_t lat = 91 * 600;
    std::uint32_t speed = 63;
    std::uint32_t course = 511;
  } raw;
};

inline constexpr std::size_t kLongRangeMinBits = 96;
// Some stations pad it to a full slot.
inline constexpr std::size_t kLongRangeMaxBits = 168;
Result<LongRangeReport> DecodeLongRange(const Bits& bits);

}  // namespace vfleet::ais
