#include "common/ais/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "common/core/angles.hpp"

namespace vfleet::ais {

// What the different position reports have in common, in AIS units.
struct ContactTable::Kinematics {
  std::optional<GeoPoint> position;
  bool accurate = false;
  bool coarse = false;
  std::optional<double> course_compass_deg;
  std::optional<double> heading_compass_deg;
  std::optional<double> speed_knots;
  std::optional<double> rate_of_turn_deg_per_min;  // positive to starboard
  std::optional<NavigationStatus> nav_status;
};

ContactTable::ContactTable(LocalFrame frame, ContactTableOptions options)
    : frame_(std::move(frame)), options_(options) {
  if (options_.forget_after_ns < options_.stale_after_ns) {
    throw std::invalid_argument("contacts: forget_after (" + std::to_string(options_.forget_after_ns) +
                                " ns) must not be shorter than stale_after (" +
                                std::to_string(options_.stale_after_ns) + " ns)");
  }
}

Contact& ContactTable::Touch(const MessageHeader& header, const Provenance& provenance) {
  auto [it, inserted] = contacts_.try_emplace(header.mmsi);
  Contact& c = it->second;
  if (inserted) {
    c.mmsi = header.mmsi;
    c.first_seen_ns = provenance.received_ns;
  }
  c.last_seen_ns = std::max(c.last_seen_ns, provenance.received_ns);
  c.own_ship = c.own_ship || provenance.own_ship;
  if (provenance.source) c.source = provenance.source;
  c.channel = provenance.channel;
  c.talker = provenance.talker;
  ++c.reports;
  return c;
}

void ContactTable::ApplyKinematics(Contact& c, const Kinematics& k, std::uint64_t now_ns) {
  // A coarse long-range fix must not overwrite a precise one that is still fresh.
  const bool fresh_precise = c.last_position_ns && !c.position_coarse &&
                             now_ns - std::min(now_ns, *c.last_position_ns) <= options_.stale_after_ns;
  if (k.coarse && fresh_precise) return;

  if (k.position) {
    c.position_geo = k.position;
    c.position_m = frame_.ToLocal(*k.position);
    c.position_accurate = k.accurate;
    c.position_coarse = k.coarse;
    c.last_position_ns = now_ns;
  }
  // The latest report is the truth: a value it says is unavailable becomes unknown.
  c.course_rad.reset();
  c.heading_rad.reset();
  c.speed_mps.reset();
  c.velocity_mps.reset();
  c.turn_rate_rad_per_s.reset();
  if (k.course_compass_deg) c.course_rad = CompassDegToMathRad(*k.course_compass_deg);
  if (k.heading_compass_deg) c.heading_rad = CompassDegToMathRad(*k.heading_compass_deg);
  if (k.speed_knots) c.speed_mps = *k.speed_knots * kMetresPerSecondPerKnot;
  if (c.speed_mps && c.course_rad) {
    c.velocity_mps = Eigen::Vector2d(std::cos(*c.course_rad), std::sin(*c.course_rad)) * *c.speed_mps;
  }
  // Starboard (clockwise) is negative in the math frame.
  if (k.rate_of_turn_deg_per_min) c.turn_rate_rad_per_s = -DegToRad(*k.rate_of_turn_deg_per_min) / 60.0;
  if (k.nav_status) c.nav_status = k.nav_status;
  c.stale = !c.last_position_ns;
}

void ContactTable::Apply(const DecodedMessage& decoded) {
  const Provenance& prov = decoded.provenance;
  const std::uint64_t now = prov.received_ns;
  std::visit(
      [&](const auto& m) {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, UnsupportedMessage>) {
          return;
        } else {
          Contact& c = Touch(m.header, prov);
          if constexpr (std::is_same_v<T, ClassAPositionReport>) {
            c.station_class = StationClass::kClassA;
            ApplyKinematics(c, {m.position, m.position_accurate, false, m.course_compass_deg,
                                m.heading_compass_deg, m.speed_knots, m.rate_of_turn_deg_per_min,
                                m.nav_status},
                            now);
          } else if constexpr (std::is_same_v<T, ClassBPositionReport>) {
            c.station_class = StationClass::kClassB;
            const auto& k = m.kinematics;
            ApplyKinematics(c, {k.position, k.position_accurate, false, k.course_compass_deg,
                                k.heading_compass_deg, k.speed_knots, std::nullopt, std::nullopt},
                            now);
          } else if constexpr (std::is_same_v<T, ClassBExtendedReport>) {
            c.station_class = StationClass::kClassB;
            const auto& k = m.kinematics;
            ApplyKinematics(c, {k.position, k.position_accurate, false, k.course_compass_deg,
                                k.heading_compass_deg, k.speed_knots, std::nullopt, std::nullopt},
                            now);
            if (!m.name.empty()) c.name = m.name;
            if (m.ship_type != 0) c.ship_type = m.ship_type;
            if (m.dimensions) c.dimensions = m.dimensions;
            c.last_static_ns = now;
          } else if constexpr (std::is_same_v<T, LongRangeReport>) {
            ApplyKinematics(c, {m.position, m.position_accurate, true, m.course_compass_deg,
                                std::nullopt, m.speed_knots, std::nullopt, m.nav_status},
                            now);
          } else if constexpr (std::is_same_v<T, AidToNavigationReport>) {
            c.station_class = StationClass::kAidToNavigation;
            if (m.position) {
              c.position_geo = m.position;
              c.position_m = frame_.ToLocal(*m.position);
              c.position_accurate = m.position_accurate;
              c.position_coarse = false;
              c.last_position_ns = now;
            }
            if (!m.name.empty()) c.name = m.name;
            if (m.dimensions) c.dimensions = m.dimensions;
            c.aid_type = m.aid_type;
            c.virtual_aid = m.virtual_aid;
            c.off_position = m.off_position;
            c.last_static_ns = now;
            c.stale = !c.last_position_ns;
          } else if constexpr (std::is_same_v<T, StaticVoyageData>) {
            c.station_class = StationClass::kClassA;
            if (!m.name.empty()) c.name = m.name;
            if (!m.callsign.empty()) c.callsign = m.callsign;
            if (!m.destination.empty()) c.destination = m.destination;
            if (m.imo) c.imo = m.imo;
            if (m.ship_type != 0) c.ship_type = m.ship_type;
            if (m.dimensions) c.dimensions = m.dimensions;
            if (m.draught_m) c.draught_m = m.draught_m;
            c.last_static_ns = now;
          } else if constexpr (std::is_same_v<T, ClassBStaticA>) {
            if (c.station_class == StationClass::kUnknown) c.station_class = StationClass::kClassB;
            if (!m.name.empty()) c.name = m.name;
            c.last_static_ns = now;
          } else if constexpr (std::is_same_v<T, ClassBStaticB>) {
            if (c.station_class == StationClass::kUnknown) c.station_class = StationClass::kClassB;
            if (!m.callsign.empty()) c.callsign = m.callsign;
            if (m.ship_type != 0) c.ship_type = m.ship_type;
            if (m.dimensions) c.dimensions = m.dimensions;
            c.last_static_ns = now;
          }
        }
      },
      decoded.message);
}

std::size_t ContactTable::Age(std::uint64_t now_ns) {
  std::size_t forgotten = 0;
  for (auto it = contacts_.begin(); it != contacts_.end();) {
    Contact& c = it->second;
    const std::uint64_t silent = now_ns > c.last_seen_ns ? now_ns - c.last_seen_ns : 0;
    if (silent > options_.forget_after_ns) {
      it = contacts_.erase(it);
      ++forgotten;
      continue;
    }
    c.stale = !c.last_position_ns ||
              (now_ns > *c.last_position_ns && now_ns - *c.last_position_ns > options_.stale_after_ns);
    ++it;
  }
  return forgotten;
}

const Contact* ContactTable::Find(std::uint32_t mmsi) const {
  const auto it = contacts_.find(mmsi);
  return it == contacts_.end() ? nullptr : &it->second;
}

std::vector<Contact> ContactTable::Snapshot() const {
  std::vector<Contact> out;
  out.reserve(contacts_.size());
  for (const auto& [mmsi, c] : contacts_) out.push_back(c);
  return out;
}

}  // namespace vfleet::ais
