#include "services/ais/gpsd_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <type_traits>

#include "common/ais/messages/codes.hpp"

namespace vfleet::ais_cli {
namespace {

using namespace vfleet::ais;

constexpr double kLatLonUnits = 600000.0;  // 1/10000 minute
constexpr double kLongRangeUnits = 600.0;  // 1/10 minute

Json Header(const MessageHeader& h) {
  Json j;
  j["class"] = "AIS";
  j["type"] = h.type;
  j["repeat"] = h.repeat;
  j["mmsi"] = h.mmsi;
  j["scaled"] = true;
  return j;
}

// gpsd writes "not available" dimensions as zeros, which is also what was transmitted.
void PutDimensions(Json& j, const std::optional<Dimensions>& d) {
  const Dimensions v = d.value_or(Dimensions{});
  j["to_bow"] = v.to_bow_m;
  j["to_stern"] = v.to_stern_m;
  j["to_port"] = v.to_port_m;
  j["to_starboard"] = v.to_starboard_m;
}

void PutShipType(Json& j, std::uint8_t code) {
  j["shiptype"] = code;
  j["shiptype_text"] = std::string(ShipTypeText(code));
}

void PutEpfd(Json& j, std::uint8_t code) {
  j["epfd"] = code;
  j["epfd_text"] = std::string(EpfdText(code));
}

void PutLonLat(Json& j, std::int32_t lon, std::int32_t lat) {
  j["lon"] = Rounded(lon / kLatLonUnits, 6);
  j["lat"] = Rounded(lat / kLatLonUnits, 6);
}

Json TurnJson(std::int32_t raw, bool keep_sign) {
  if (raw == -128) return "nan";
  if (raw == -127) return "fastleft";
  if (raw == 127) return "fastright";
  const double root = raw / 4.733;
  // gpsd squares the indicator value and so loses the direction of the turn.
  const double magnitude = Rounded(root * root, 0);
  return keep_sign && raw < 0 ? -magnitude : magnitude;
}

Json ClassASpeedJson(std::uint32_t raw) {
  if (raw == 1023) return "nan";
  if (raw == 1022) return "fast";
  return Rounded(raw / 10.0, 1);
}

void PutClassBKinematics(Json& j, const ClassBKinematics& k) {
  // Unlike types 1-3, gpsd prints class B speed as a number even when it is 1023 (102.3).
  j["speed"] = Rounded(k.raw.speed / 10.0, 1);
  j["accuracy"] = k.position_accurate;
  PutLonLat(j, k.raw.lon, k.raw.lat);
  j["course"] = Rounded(k.raw.course / 10.0, 1);
  j["heading"] = k.raw.heading;
  j["second"] = k.raw.second;
}

std::string Eta(const StaticVoyageData::Raw& r) {
  char text[32];
  std::snprintf(text, sizeof text, "%02u-%02uT%02u:%02uZ", r.eta_month, r.eta_day, r.eta_hour,
                r.eta_minute);
  return text;
}

Json Convert(const ClassAPositionReport& m, const GpsdJsonOptions& o) {
  Json j = Header(m.header);
  const auto status = static_cast<std::uint8_t>(m.nav_status);
  j["status"] = status;
  j["status_text"] = std::string(NavigationStatusText(status));
  j["turn"] = TurnJson(m.raw.turn, o.signed_turn);
  j["speed"] = ClassASpeedJson(m.raw.speed);
  j["accuracy"] = m.position_accurate;
  PutLonLat(j, m.raw.lon, m.raw.lat);
  j["course"] = Rounded(m.raw.course / 10.0, 1);
  j["heading"] = m.raw.heading;
  j["second"] = m.raw.second;
  j["maneuver"] = m.maneuver;
  j["raim"] = m.raim;
  j["radio"] = m.radio;
  return j;
}

Json Convert(const StaticVoyageData& m, const GpsdJsonOptions&) {
  Json j = Header(m.header);
  j["imo"] = m.imo.value_or(0);
  j["ais_version"] = m.ais_version;
  j["callsign"] = m.callsign;
  j["shipname"] = m.name;
  PutShipType(j, m.ship_type);
  PutDimensions(j, m.dimensions);
  PutEpfd(j, m.epfd);
  j["eta"] = Eta(m.raw);
  j["draught"] = Rounded(m.draught_m.value_or(0.0), 1);
  j["destination"] = m.destination;
  j["dte"] = m.dte ? 1 : 0;
  return j;
}

Json Convert(const ClassBPositionReport& m, const GpsdJsonOptions&) {
  Json j = Header(m.header);
  j["reserved"] = m.reserved;
  PutClassBKinematics(j, m.kinematics);
  j["regional"] = m.regional;
  j["cs"] = m.carrier_sense;
  j["display"] = m.has_display;
  j["dsc"] = m.has_dsc;
  j["band"] = m.whole_band;
  j["msg22"] = m.accepts_message_22;
  j["raim"] = m.raim;
  j["radio"] = m.radio;
  return j;
}

Json Convert(const ClassBExtendedReport& m, const GpsdJsonOptions&) {
  Json j = Header(m.header);
  j["reserved"] = m.reserved;
  PutClassBKinematics(j, m.kinematics);
  j["regional"] = m.regional;
  j["shipname"] = m.name;
  PutShipType(j, m.ship_type);
  PutDimensions(j, m.dimensions);
  PutEpfd(j, m.epfd);
  j["raim"] = m.raim;
  j["dte"] = m.dte ? 1 : 0;
  j["assigned"] = m.assigned;
  return j;
}

Json Convert(const AidToNavigationReport& m, const GpsdJsonOptions&) {
  Json j = Header(m.header);
  j["aid_type"] = m.aid_type;
  j["aid_type_text"] = std::string(AidTypeText(m.aid_type));
  j["name"] = m.name;
  PutLonLat(j, m.raw.lon, m.raw.lat);
  j["accuracy"] = m.position_accurate;
  PutDimensions(j, m.dimensions);
  PutEpfd(j, m.epfd);
  j["second"] = m.raw.second;
  j["regional"] = m.regional;
  j["off_position"] = m.off_position;
  j["raim"] = m.raim;
  j["virtual_aid"] = m.virtual_aid;
  return j;
}

Json Convert(const LongRangeReport& m, const GpsdJsonOptions&) {
  Json j = Header(m.header);
  // gpsd prints this type's status as its text and the position to one decimal only.
  j["status"] = std::string(NavigationStatusText(static_cast<std::uint8_t>(m.nav_status)));
  j["accuracy"] = m.position_accurate;
  j["lon"] = Rounded(m.raw.lon / kLongRangeUnits, 1);
  j["lat"] = Rounded(m.raw.lat / kLongRangeUnits, 1);
  j["speed"] = m.raw.speed;
  j["course"] = m.raw.course;
  j["raim"] = m.raim;
  j["gnss"] = m.position_not_current;
  return j;
}

void PutPartB(Json& j, const ClassBStaticB& b) {
  PutShipType(j, b.ship_type);
  j["vendorid"] = b.vendor_id;
  j["model"] = b.unit_model;
  j["serial"] = b.serial_number;
  j["callsign"] = b.callsign;
  if (b.mothership_mmsi) {
    j["mothership_mmsi"] = *b.mothership_mmsi;
  } else {
    PutDimensions(j, b.dimensions);
  }
}

std::string ChannelText(char c) { return c == '\0' ? std::string() : std::string(1, c); }

Json OriginJson(const Provenance& p) {
  Json o;
  o["lines"] = p.lines;
  o["talker"] = p.talker;
  o["own_ship"] = p.own_ship;
  o["channel"] = ChannelText(p.channel);
  o["source"] = p.source ? Json(*p.source) : Json(nullptr);
  o["unix_time"] = p.unix_time ? Json(*p.unix_time) : Json(nullptr);
  return o;
}

}  // namespace

std::string DumpLine(const Json& json) {
  return json.dump(-1, ' ', false, Json::error_handler_t::replace);
}

double Rounded(double value, int decimals) {
  if (!std::isfinite(value)) return value;
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return std::strtod(text, nullptr);
}

std::optional<Json> GpsdJsonWriter::PartA(const ClassBStaticA& a, PendingA& pending) {
  const auto same = [&](const ClassBStaticA& p) { return p.header.mmsi == a.header.mmsi; };
  pending.erase(std::remove_if(pending.begin(), pending.end(), same), pending.end());
  if (pending.size() == kPendingPartA) pending.erase(pending.begin());
  pending.push_back(a);
  if (options_.type24 != Type24Mode::kSplit) return std::nullopt;
  Json j = Header(a.header);
  j["part"] = "A";
  j["shipname"] = a.name;
  return j;
}

std::optional<Json> GpsdJsonWriter::PartB(const ClassBStaticB& b, PendingA& pending) {
  const auto it = std::find_if(pending.begin(), pending.end(),
                               [&](const ClassBStaticA& p) { return p.header.mmsi == b.header.mmsi; });
  if (it == pending.end()) {
    if (options_.type24 != Type24Mode::kSplit) return std::nullopt;
    Json j = Header(b.header);
    j["part"] = "B";
    PutPartB(j, b);
    return j;
  }
  // One A serves one B, as in gpsd: a repeated B is a half again.
  Json j = Header(b.header);
  j["shipname"] = it->name;
  PutPartB(j, b);
  pending.erase(it);
  return j;
}

std::optional<Json> GpsdJsonWriter::Convert(const DecodedMessage& decoded) {
  const char channel = decoded.provenance.channel;
  PendingA& pending = channel == 'B' || channel == '2' ? pending_a_channel_b_ : pending_a_channel_a_;
  std::optional<Json> out = std::visit(
      [&](const auto& m) -> std::optional<Json> {
        using T = std::decay_t<decltype(m)>;
        if constexpr (std::is_same_v<T, ClassBStaticA>) {
          return PartA(m, pending);
        } else if constexpr (std::is_same_v<T, ClassBStaticB>) {
          return PartB(m, pending);
        } else if constexpr (std::is_same_v<T, UnsupportedMessage>) {
          return std::nullopt;
        } else {
          return vfleet::ais_cli::Convert(m, options_);
        }
      },
      decoded.message);
  if (out && options_.origin) (*out)["origin"] = OriginJson(decoded.provenance);
  return out;
}

}  // namespace vfleet::ais_cli
