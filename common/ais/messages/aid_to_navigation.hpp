#pragma once
// Type 21: aid-to-navigation report (buoys, beacons, lights, offshore structures; real or
// "virtual", i.e. broadcast for a mark that does not physically exist).

#include <cstdint>
#include <optional>
#include <string>

#include "common/ais/messages/fields.hpp"
#include "common/core/result.hpp"

namespace vfleet::ais {

struct AidToNavigationReport {
  MessageHeader header;
  std::uint8_t aid_type = 0;  // see AidTypeText
  std::string name;           // the 20-character name and its extension, joined
  bool position_accurate = false;
  std::optional<GeoPoint> position;
  std::optional<Dimensions> dimensions;
  std::uint8_t epfd = 0;
  std::optional<std::uint8_t> utc_second;
  bool off_position = false;  // a floating aid off its charted position
  std::uint8_t regional = 0;
  bool raim = false;
  bool virtual_aid = false;
  bool assigned = false;

  struct Raw {
    std::int32_t lon = 0x6791AC0;
    std::int32_t lat = 0x3412140;
    std::uint32_t second = 60;
  } raw;
};

// 272 bits without a name extension; the extension adds up to 88 bits (14 characters).
inline constexpr std::size_t kAidToNavigationMinBits = 272;
inline constexpr std::size_t kAidToNavigationMaxBits = 360;
Result<AidToNavigationReport> DecodeAidToNavigation(const Bits& bits);

}  // namespace vfleet::ais
