#pragma once
// Types 18 and 19: class B position reports. 19 (extended) adds name, ship type and dimensions
// and is sent by class B "SO" units and in reply to interrogations.

#include <cstdint>
#include <optional>
#include <string>

#include "common/ais/messages/fields.hpp"
#include "common/core/result.hpp"

namespace vfleet::ais {

// The fields both reports share, at the same bit offsets.
struct ClassBKinematics {
  std::optional<double> speed_knots;
  bool position_accurate = false;
  std::optional<GeoPoint> position;
  std::optional<double> course_compass_deg;
  std::optional<double> heading_compass_deg;
  std::optional<std::uint8_t> utc_second;

  struct Raw {
    std::uint32_t speed = 1023;
    std::int32_t lon = 0x6791AC0;
    std::int32_t lat = 0x3412140;
    std::uint32_t course = 3600;
    std::uint32_t heading = 511;
    std::uint32_t second = 60;
  } raw;
};

struct ClassBPositionReport {
  MessageHeader header;
  std::uint8_t reserved = 0;  // 8 bits for regional applications
  ClassBKinematics kinematics;
  std::uint8_t regional = 0;  // 2 bits
  bool carrier_sense = false;  // "CS" unit (SOTDMA otherwise)
  bool has_display = false;
  bool has_dsc = false;
  bool whole_band = false;  // can use the whole marine band
  bool accepts_message_22 = false;
  bool assigned = false;
  bool raim = false;
  std::uint32_t radio = 0;  // 20 bits, not interpreted
};

struct ClassBExtendedReport {
  MessageHeader header;
  std::uint8_t reserved = 0;
  ClassBKinematics kinematics;
  std::uint8_t regional = 0;  // 4 bits
  std::string name;
  std::uint8_t ship_type = 0;
  std::optional<Dimensions> dimensions;
  std::uint8_t epfd = 0;
  bool raim = false;
  bool dte = false;  // raw bit: false = data terminal ready
  bool assigned = false;
};

inline constexpr std::size_t kClassBPositionBits = 168;
inline constexpr std::size_t kClassBExtendedBits = 312;
Result<ClassBPositionReport> DecodeClassBPosition(const Bits& bits);
Result<ClassBExtendedReport> DecodeClassBExtended(const Bits& bits);

}  // namespace vfleet::ais
