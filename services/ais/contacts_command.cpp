#include "services/ais/contacts_command.hpp"

#include <ostream>

#include <nlohmann/json.hpp>

#include "common/ais/decoder.hpp"
#include "common/core/angles.hpp"
#include "services/ais/gpsd_json.hpp"
#include "services/ais/input.hpp"
#include "services/ais/summary.hpp"

namespace vfleet::ais_cli {
namespace {

const char* ClassName(ais::StationClass c) {
  switch (c) {
    case ais::StationClass::kClassA: return "A";
    case ais::StationClass::kClassB: return "B";
    case ais::StationClass::kAidToNavigation: return "AtoN";
    case ais::StationClass::kUnknown: break;
  }
  return "unknown";
}

template <typename T, typename F>
Json OrNull(const std::optional<T>& v, F f) {
  return v ? Json(f(*v)) : Json(nullptr);
}

Json ContactJson(const ais::Contact& c, std::uint64_t now_ns) {
  const auto deg = [](double rad) { return RadToDeg(rad); };
  const auto same = [](auto v) { return v; };
  Json j;
  j["mmsi"] = c.mmsi;
  j["class"] = ClassName(c.station_class);
  j["own_ship"] = c.own_ship;
  j["name"] = c.name;
  j["callsign"] = c.callsign;
  j["ship_type"] = OrNull(c.ship_type, same);
  j["x_m"] = OrNull(c.position_m, [](const Eigen::Vector2d& p) { return p.x(); });
  j["y_m"] = OrNull(c.position_m, [](const Eigen::Vector2d& p) { return p.y(); });
  j["lat_deg"] = OrNull(c.position_geo, [](const GeoPoint& p) { return p.lat_deg; });
  j["lon_deg"] = OrNull(c.position_geo, [](const GeoPoint& p) { return p.lon_deg; });
  j["position_coarse"] = c.position_coarse;
  j["course_deg"] = OrNull(c.course_rad, deg);
  j["heading_deg"] = OrNull(c.heading_rad, deg);
  j["speed_mps"] = OrNull(c.speed_mps, same);
  j["turn_rate_deg_per_s"] = OrNull(c.turn_rate_rad_per_s, deg);
  j["nav_status"] = OrNull(c.nav_status, [](ais::NavigationStatus s) { return static_cast<int>(s); });
  j["length_m"] = OrNull(c.dimensions, [](const ais::Dimensions& d) { return d.length_m(); });
  j["beam_m"] = OrNull(c.dimensions, [](const ais::Dimensions& d) { return d.beam_m(); });
  j["destination"] = c.destination;
  j["source"] = OrNull(c.source, same);
  j["channel"] = c.channel == '\0' ? std::string() : std::string(1, c.channel);
  j["reports"] = c.reports;
  j["position_age_s"] = OrNull(c.last_position_ns, [&](std::uint64_t t) {
    return now_ns > t ? static_cast<double>(now_ns - t) * 1e-9 : 0.0;
  });
  j["stale"] = c.stale;
  return j;
}

}  // namespace

int RunContacts(const ContactsOptions& options, std::ostream& out, std::ostream& err) {
  std::string open_error;
  auto input = Input::Open(options.input, open_error);
  if (!input) {
    err << "vfleet-ais contacts: cannot read " << open_error << '\n';
    return 2;
  }
  ais::Decoder decoder(options.reassembly);
  ais::ContactTable table(LocalFrame(options.origin), options.table);
  const auto apply = [&](const ais::FeedResult& result) {
    for (const auto& m : result.messages) table.Apply(m);
    if (!options.quiet) PrintRejections(result.rejections, err);
  };
  std::string line;
  std::size_t number = 0;
  while (ReadBoundedLine(input->stream(), line, ais::kMaxLineLength + 1)) {
    apply(decoder.Feed(line, ++number, MonotonicNowNs()));
  }
  apply(decoder.Finish());

  const std::uint64_t now = MonotonicNowNs();
  table.Age(now);
  const auto contacts = table.Snapshot();
  for (const auto& c : contacts) out << DumpLine(ContactJson(c, now)) << '\n';
  out.flush();
  PrintSummary("contacts", input->name(), decoder.statistics(),
               std::to_string(contacts.size()) + " contacts printed", err);
  if (!out) {
    err << "vfleet-ais contacts: cannot write the output\n";
    return 1;
  }
  return 0;
}

}  // namespace vfleet::ais_cli
