#pragma once
// Type 5: class A static and voyage related data (two sentences on the wire).

#include <cstdint>
#include <optional>
#include <string>

#include "common/ais/messages/fields.hpp"
#include "common/core/result.hpp"

namespace vfleet::ais {

// Estimated time of arrival, UTC, without a year (the crew enters month, day, hour, minute).
struct Eta {
  std::optional<std::uint8_t> month;   // 1..12
  std::optional<std::uint8_t> day;     // 1..31
  std::optional<std::uint8_t> hour;    // 0..23
  std::optional<std::uint8_t> minute;  // 0..59
};

struct StaticVoyageData {
  MessageHeader header;
  std::uint8_t ais_version = 0;  // 0 = ITU-R M.1371-1, 1 = -3, 2 = -5, 3 = future
  std::optional<std::uint32_t> imo;
  std::string callsign;
  std::string name;
  std::uint8_t ship_type = 0;  // see ShipTypeText; 0 = not available
  std::optional<Dimensions> dimensions;
  std::uint8_t epfd = 0;  // see EpfdText
  Eta eta;
  std::optional<double> draught_m;  // maximum present static draught
  std::string destination;
  bool dte = false;  // the raw bit: false = data terminal ready

  struct Raw {
    std::uint32_t eta_month = 0, eta_day = 0, eta_hour = 24, eta_minute = 60;
  } raw;
};

// 424 bits are defined; many transponders send 420 (the DTE and spare bits left out), so a
// missing DTE bit reads as 0, as zero padding would.
inline constexpr std::size_t kStaticVoyageMinBits = 420;
Result<StaticVoyageData> DecodeStaticVoyage(const Bits& bits);

}  // namespace vfleet::ais
