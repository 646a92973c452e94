#pragma once
// The enumerated codes of ITU-R M.1371 that several messages share, with their descriptions.
// The descriptions are worded as gpsd words them, so that decoded output can be compared with
// gpsdecode's "*_text" fields string for string.

#include <cstdint>
#include <string_view>

namespace vfleet::ais {

// Navigational status (types 1-3 and 27), 4 bits; 15 = not defined.
enum class NavigationStatus : std::uint8_t {
  kUnderWayUsingEngine = 0,
  kAtAnchor = 1,
  kNotUnderCommand = 2,
  kRestrictedManoeuvrability = 3,
  kConstrainedByDraught = 4,
  kMoored = 5,
  kAground = 6,
  kEngagedInFishing = 7,
  kUnderWaySailing = 8,
  kNotDefined = 15,  // 9-14 are reserved; they keep their number
};
std::string_view NavigationStatusText(std::uint8_t code) noexcept;

// Type of ship and cargo (types 5, 19, 24B), 8 bits; 0 = not available.
std::string_view ShipTypeText(std::uint8_t code) noexcept;

// Type of electronic position fixing device (types 5, 19, 21), 4 bits; 0 = undefined.
std::string_view EpfdText(std::uint8_t code) noexcept;

// Type of aid to navigation (type 21), 5 bits; 0 = not specified.
std::string_view AidTypeText(std::uint8_t code) noexcept;

}  // namespace vfleet::ais
