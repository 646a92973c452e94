#pragma once
// Decoded AIS traffic as contacts: one per MMSI, in the scenario's local frame (x east, y north,
// metres), with position reports and static reports merged, and aged so that a vessel not heard
// from for a while is marked stale and eventually forgotten.
//
// Angles are in the code's convention (radians, counter-clockwise from east, (-pi, pi]); the
// compass degrees of AIS are converted here, on entry. Speeds are in m/s.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/ais/decoder.hpp"
#include "common/core/local_frame.hpp"

namespace vfleet::ais {

enum class StationClass : std::uint8_t { kUnknown, kClassA, kClassB, kAidToNavigation };

struct Contact {
  std::uint32_t mmsi = 0;
  StationClass station_class = StationClass::kUnknown;
  bool own_ship = false;  // reported by our own transponder (VDO)

  // Kinematics, from the latest position report. Unknown stays unknown: no defaults.
  std::optional<GeoPoint> position_geo;
  std::optional<Eigen::Vector2d> position_m;  // local frame
  bool position_accurate = false;
  bool position_coarse = false;  // from a long-range (type 27) report, 1/10 minute resolution
  std::optional<double> course_rad;   // over ground
  std::optional<double> heading_rad;  // true heading
  std::optional<double> speed_mps;    // over ground
  std::optional<Eigen::Vector2d> velocity_mps;  // from course and speed, when both are known
  std::optional<double> turn_rate_rad_per_s;    // counter-clockwise positive
  std::optional<NavigationStatus> nav_status;

  // Static and voyage data (types 5, 19, 24, 21), merged as it arrives.
  std::string name;
  std::string callsign;
  std::string destination;
  std::optional<std::uint32_t> imo;
  std::optional<std::uint8_t> ship_type;
  std::optional<Dimensions> dimensions;
  std::optional<double> draught_m;
  std::optional<std::uint8_t> aid_type;
  bool virtual_aid = false;
  bool off_position = false;

  // Where and when it was heard.
  std::optional<std::string> source;  // receiving station, when the feed says
  char channel = '\0';
  std::string talker;
  std::uint64_t first_seen_ns = 0;
  std::uint64_t last_seen_ns = 0;
  std::optional<std::uint64_t> last_position_ns;
  std::optional<std::uint64_t> last_static_ns;
  std::size_t reports = 0;
  bool stale = true;  // no position within ContactTableOptions::stale_after_ns
};

struct ContactTableOptions {
  // Twice the longest regular reporting interval (3 min: class A at anchor or moored, class B
  // below 2 knots), so that one lost report does not make a slow vessel flicker stale.
  std::uint64_t stale_after_ns = 360'000'000'000ULL;
  std::uint64_t forget_after_ns = 900'000'000'000ULL;  // nothing at all heard for this long
};

class ContactTable {
 public:
  // Throws std::invalid_argument if forget_after_ns < stale_after_ns (a configuration error).
  ContactTable(LocalFrame frame, ContactTableOptions options = {});

  // Uses message.provenance.received_ns as the time of the report.
  void Apply(const DecodedMessage& message);

  // Recomputes staleness at `now_ns` and forgets contacts silent for longer than
  // forget_after_ns. Returns how many were forgotten.
  std::size_t Age(std::uint64_t now_ns);

  const Contact* Find(std::uint32_t mmsi) const;
  std::vector<Contact> Snapshot() const;  // ordered by MMSI
  std::size_t size() const noexcept { return contacts_.size(); }
  const LocalFrame& frame() const noexcept { return frame_; }

 private:
  struct Kinematics;
  Contact& Touch(const MessageHeader& header, const Provenance& provenance);
  void ApplyKinematics(Contact& c, const Kinematics& k, std::uint64_t now_ns);

  LocalFrame frame_;
  ContactTableOptions options_;
  std::map<std::uint32_t, Contact> contacts_;
};

inline constexpr double kMetresPerSecondPerKnot = 1852.0 / 3600.0;

}  // namespace vfleet::ais
