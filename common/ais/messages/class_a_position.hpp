#pragma once
// Types 1, 2 and 3: the class A position report (scheduled, assigned, or in reply to an
// interrogation; the content is the same).

#include <cstdint>
#include <optional>

#include "common/ais/messages/codes.hpp"
#include "common/ais/messages/fields.hpp"
#include "common/core/result.hpp"

namespace vfleet::ais {

// How the rate of turn was reported. Only kRate carries a number; kFastPort/kFastStarboard mean
// "turning faster than 5 deg per 30 s" from a ship without a rate-of-turn indicator.
enum class TurnKind : std::uint8_t { kNotAvailable, kRate, kFastPort, kFastStarboard };

struct ClassAPositionReport {
  MessageHeader header;
  NavigationStatus nav_status = NavigationStatus::kNotDefined;
  TurnKind turn_kind = TurnKind::kNotAvailable;
  // AIS sign convention: positive to starboard (clockwise seen from above).
  std::optional<double> rate_of_turn_deg_per_min;
  std::optional<double> speed_knots;  // 102.2 means "102.2 knots or more"
  bool position_accurate = false;     // better than 10 m (DGNSS)
  std::optional<GeoPoint> position;
  std::optional<double> course_compass_deg;   // over ground, clockwise from true north
  std::optional<double> heading_compass_deg;  // true heading
  std::optional<std::uint8_t> utc_second;
  std::uint8_t maneuver = 0;  // special manoeuvre indicator: 0 n/a, 1 none, 2 engaged
  bool raim = false;
  std::uint32_t radio = 0;  // communication state, 19 bits (fewer if cut), not interpreted

  // The transmitted integers, for lossless output (gpsd prints them as they are).
  struct Raw {
    std::int32_t turn = -128;
    std::uint32_t speed = 1023;
    std::int32_t lon = 0x6791AC0;
    std::int32_t lat = 0x3412140;
    std::uint32_t course = 3600;
    std::uint32_t heading = 511;
    std::uint32_t second = 60;
  } raw;
};

inline constexpr std::size_t kClassAPositionBits = 168;
// Some receivers send 163-167 bits (wrong fill bits on a full message): every navigation field is
// there, only the communication state is cut. Those are accepted, with `radio` holding the bits
// that remain, as gpsd does, so that both decoders agree on which reports exist.
inline constexpr std::size_t kClassAPositionMinBits = 163;
Result<ClassAPositionReport> DecodeClassAPosition(const Bits& bits);

}  // namespace vfleet::ais
