#include "common/scenario/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "common/config/yaml_reader.hpp"
#include "common/core/angles.hpp"
#include "common/core/number_text.hpp"
#include "common/mission/geometry.hpp"
#include "common/mission/mission_yaml.hpp"
#include "common/msgs/names.hpp"
#include "common/vehicle/vessel.hpp"

namespace vfleet::scenario {
namespace {

using config::MapReader;
using config::Need;

std::string Index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

// Refuses `value` of `key` outside [min, max] (`open_min`: ]min, max]).
void RequireIn(MapReader& r, const std::string& key, double value, double min, double max, const char* unit,
               bool open_min = false) {
  const bool low_ok = open_min ? value > min : value >= min;
  if (low_ok && value <= max) return;
  r.Fail(key, "must be in " + std::string(open_min ? "]" : "[") + ShortNumber(min) + ", " + ShortNumber(max) + "]" +
                  unit + ", got " + ShortNumber(value));
}

// A whole number in [min, max], e.g. a seed or a port (3.5 is no port: refused, not cut to 3).
std::optional<double> WholeNumber(MapReader& r, const std::string& key, double fallback, double min, double max) {
  const double v = r.Number(key, fallback);
  if (v >= min && v <= max && v == std::floor(v)) return v;
  r.Fail(key, "must be a whole number in [" + ShortNumber(min) + ", " + ShortNumber(max) + "], got " + ShortNumber(v));
  return std::nullopt;
}

void RequireNear(MapReader& r, const std::string& key, const Eigen::Vector2d& p) {
  if (std::abs(p.x()) <= kFarthestM && std::abs(p.y()) <= kFarthestM) return;
  r.Fail(key, "(" + ShortNumber(p.x()) + ", " + ShortNumber(p.y()) + ") is more than " + ShortNumber(kFarthestM) +
                  " m from the origin in x or y");
}

// A file a scenario names, relative to the scenario's folder unless absolute.
std::optional<std::string> FileOf(MapReader& r, const std::string& key, const YAML::Node& node,
                                  const std::string& folder) {
  if (!node.IsScalar() || node.Scalar().empty()) {
    r.Fail(key, "expected a file name");
    return std::nullopt;
  }
  return node.Scalar().front() == '/' ? node.Scalar() : folder + "/" + node.Scalar();
}

std::string Folder(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

void ReadClock(const YAML::Node& node, const std::string& path, ClockConfig& c, Errors& errors) {
  if (!node.IsDefined()) return;
  MapReader r(node, path, errors);
  const std::string mode = r.String("mode", "lockstep");
  if (mode == "lockstep") c.mode = msgs::ClockMode::kLockStep;
  else if (mode == "realtime") c.mode = msgs::ClockMode::kRealTime;
  else if (mode == "scaled") c.mode = msgs::ClockMode::kScaled;
  else r.Fail("mode", "expected lockstep, realtime or scaled, got '" + mode + "'");
  c.period_s = r.Number("period_s", c.period_s);
  c.duration_s = r.Number("duration_s", c.duration_s);
  c.speed = r.Number("speed", c.speed);
  c.step_timeout_s = r.Number("step_timeout_s", c.step_timeout_s);
  c.watchdog_s = r.Number("watchdog_s", c.watchdog_s);
  RequireIn(r, "period_s", c.period_s, 0.001, 10, " s");
  RequireIn(r, "duration_s", c.duration_s, 0, kLongestRunS, " s", true);
  RequireIn(r, "speed", c.speed, kSlowestClock, kFastestClock, "");
  RequireIn(r, "step_timeout_s", c.step_timeout_s, 0, kLongestStepTimeoutS, " s", true);
  RequireIn(r, "watchdog_s", c.watchdog_s, 0, 3600, " s", true);
  // A run shorter than one control period has no step: it would "pass" having done nothing.
  if (r.ok() && c.duration_s < c.period_s) {
    r.Fail("duration_s", "is shorter than one control period (period_s " + ShortNumber(c.period_s) + " s), got " +
                             ShortNumber(c.duration_s));
  }
  if (mode == "realtime") c.speed = 1;
  r.Finish();
}

void ReadBoat(const YAML::Node& node, const std::string& path, const std::string& folder, Scenario& s,
              Errors& errors) {
  MapReader r(node, path, errors);
  BoatConfig b;
  b.id = r.String("id", Need::kRequired).value_or("");
  if (r.ok() && !msgs::ValidBoatId(b.id)) r.Fail("id", "'" + b.id + "': " + std::string(msgs::kBoatIdRule));
  const std::string kind = r.String("kind", std::string(vehicle::KindName(b.kind)));
  if (auto parsed = vehicle::ParseVesselKind(kind)) b.kind = *parsed;
  else r.Fail("kind", "expected " + std::string(vehicle::kVesselKindNames) + ", got '" + kind + "'");
  b.length_m = r.Number("length_m", vehicle::DefaultLengthM(b.kind));
  if (!(b.length_m > 0 && b.length_m < 100)) r.Fail("length_m", "must be in ]0, 100[ m");
  b.start_delay_s = r.Number("start_delay_s", 0.0);
  RequireIn(r, "start_delay_s", b.start_delay_s, 0, kLongestRunS, " s");
  b.share_intent = r.Bool("share_intent", true);
  const YAML::Node start = r.Node("start");
  if (start.IsDefined()) {
    MapReader sr(start, r.PathOf("start"), errors);
    b.start = {sr.Number("x", Need::kRequired).value_or(0), sr.Number("y", Need::kRequired).value_or(0)};
    b.heading_rad = DegToRad(sr.Number("heading_deg", 0.0));
    if (sr.ok()) RequireNear(r, "start", b.start);
    sr.Finish();
  } else if (r.ok()) {
    r.Fail("start", "missing ({x, y, heading_deg})");
  }
  const YAML::Node mission = r.Node("mission");
  if (mission.IsScalar()) {
    if (auto file = FileOf(r, "mission", mission, folder)) {
      b.mission_path = *file;
      Result<mission::MissionSpec> m = mission::ParseMissionFile(b.mission_path);
      if (m) b.mission = *m; else errors.insert(errors.end(), m.errors().begin(), m.errors().end());
    }
  } else if (mission.IsDefined()) {
    Result<mission::MissionSpec> m = mission::ParseMission(mission, r.PathOf("mission"));
    if (m) b.mission = *m; else errors.insert(errors.end(), m.errors().begin(), m.errors().end());
  }
  r.Finish();
  s.boats.push_back(std::move(b));
}

void ReadObstacle(const YAML::Node& node, const std::string& path, Scenario& s, Errors& errors) {
  MapReader r(node, path, errors);
  ObstacleConfig o;
  o.id = r.String("id", Need::kRequired).value_or("");
  if (r.ok() && !msgs::ValidId(o.id)) r.Fail("id", "'" + o.id + "': 1 to 11 letters, digits, '_' or '-'");
  o.name = r.String("name", o.id);
  o.radius_m = r.Number("radius_m", 1.0);
  RequireIn(r, "radius_m", o.radius_m, 0, kLargestObstacleM, " m", true);
  if (auto p = r.Node("start"); p.IsDefined()) {
    if (auto v = config::ReadPoint(p, r.PathOf("start"), errors)) {
      o.start = *v;
      RequireNear(r, "start", o.start);
    }
  }
  if (auto v = r.Node("velocity"); v.IsDefined()) {
    MapReader vr(v, r.PathOf("velocity"), errors);
    o.velocity = {vr.Number("x_mps", 0.0), vr.Number("y_mps", 0.0)};
    if (const double speed = std::hypot(o.velocity.x(), o.velocity.y()); speed > kFastestObstacleMps) {
      r.Fail("velocity", "speed " + ShortNumber(speed) + " m/s is above " + ShortNumber(kFastestObstacleMps) + " m/s");
    }
    vr.Finish();
  }
  const YAML::Node wps = r.Node("waypoints");
  if (wps.IsDefined()) {
    if (!wps.IsSequence() || wps.size() < 2) {
      r.Fail("waypoints", "expected a list of two or more {t_s, x, y}");
    } else {
      for (std::size_t i = 0; i < wps.size(); ++i) {
        MapReader wr(wps[i], Index(r.PathOf("waypoints"), i), errors);
        Waypoint w;
        w.t_s = wr.Number("t_s", Need::kRequired).value_or(0);
        w.p = {wr.Number("x", Need::kRequired).value_or(0), wr.Number("y", Need::kRequired).value_or(0)};
        RequireIn(wr, "t_s", w.t_s, -kLongestRunS, kLongestRunS, " s");
        RequireNear(wr, "x", w.p);
        if (!o.waypoints.empty() && !(w.t_s > o.waypoints.back().t_s)) wr.Fail("t_s", "times must increase");
        wr.Finish();
        o.waypoints.push_back(w);
      }
    }
    if (r.Has("start") || r.Has("velocity")) r.Fail("waypoints", "give either start/velocity or waypoints, not both");
  }
  r.Finish();
  s.obstacles.push_back(std::move(o));
}

// A check's time window: from_s no later than to_s (a window the other way round holds no state).
void RequireWindow(MapReader& r, const CheckConfig& c) {
  if (c.from_s > c.to_s) {
    r.Fail("to_s", "must not be before from_s (" + ShortNumber(c.from_s) + " s), got " + ShortNumber(c.to_s));
  }
}

void ReadCheck(const YAML::Node& node, const std::string& path, Scenario& s, Errors& errors) {
  if (!node.IsMap() || node.size() != 1) {
    errors.push_back({path, "expected one check: no_collision, min_separation, phase_reached, inside_area, "
                            "outside_area or radial_error" + config::LineOf(node)});
    return;
  }
  const std::string kind = node.begin()->first.Scalar();
  const std::string sub = path + "." + kind;
  YAML::Node body = node.begin()->second;
  if (body.IsNull()) body = YAML::Node(YAML::NodeType::Map);
  MapReader r(body, sub, errors);
  CheckConfig c;
  if (kind == "no_collision") {
    c.kind = CheckKind::kNoCollision;
    c.name = "no collision";
  } else if (kind == "min_separation") {
    c.kind = CheckKind::kMinSeparation;
    c.min_m = r.Number("min_m", Need::kRequired).value_or(0);
    if (r.Has("min_m")) RequireIn(r, "min_m", c.min_m, 0, 1e6, " m", true);  // a distance: 0 or less always passes
    c.boat = r.String("boat", "");
    c.other = r.String("other", "");
    c.name = "separation >= " + ShortNumber(c.min_m) + " m" + (c.boat.empty() ? "" : " for " + c.boat) +
             (c.other.empty() ? "" : " from " + c.other);
  } else if (kind == "phase_reached") {
    c.kind = CheckKind::kPhaseReached;
    c.boat = r.String("boat", Need::kRequired).value_or("");
    c.phase = r.String("phase", Need::kRequired).value_or("");
    c.before_s = r.Number("before_s", kNoTimeLimitS);
    RequireIn(r, "before_s", c.before_s, 0, kNoTimeLimitS, " s");
    c.name = c.boat + " reaches phase '" + c.phase + "'";
  } else if (kind == "inside_area" || kind == "outside_area") {
    c.kind = kind == "inside_area" ? CheckKind::kInsideArea : CheckKind::kOutsideArea;
    c.boat = r.String("boat", Need::kRequired).value_or("");
    c.polygon = r.Points("polygon", Need::kRequired).value_or(std::vector<Eigen::Vector2d>{});
    c.from_s = r.Number("from_s", 0.0);
    c.to_s = r.Number("to_s", kNoTimeLimitS);
    c.by_m = r.Number("by_m", 0.0);
    c.at_end = r.Bool("at_end", false);
    c.phase = r.String("until_phase", "");
    if (r.ok() && c.polygon.size() < 3) r.Fail("polygon", "needs 3 or more vertices");
    if (r.ok() && c.polygon.size() >= 3) {
      if (const auto fault = mission::PolygonFault(c.polygon)) r.Fail("polygon", *fault);
    }
    RequireWindow(r, c);
    c.name = c.boat + (c.kind == CheckKind::kInsideArea ? " inside" : " outside") + " the area" +
             (c.at_end ? " at the end" : "");
  } else if (kind == "radial_error") {
    c.kind = CheckKind::kRadialError;
    c.boat = r.String("boat", Need::kRequired).value_or("");
    if (auto p = r.Node("centre"); p.IsDefined()) {
      if (auto v = config::ReadPoint(p, r.PathOf("centre"), errors)) c.centre = *v;
    }
    c.radius_m = r.Number("radius_m", Need::kRequired).value_or(0);
    c.max_m = r.Number("max_m", Need::kRequired).value_or(0);
    c.from_s = r.Number("from_s", 0.0);
    c.to_s = r.Number("to_s", kNoTimeLimitS);
    if (r.Has("radius_m")) RequireIn(r, "radius_m", c.radius_m, 0, 1e6, " m", true);
    if (r.Has("max_m")) RequireIn(r, "max_m", c.max_m, 0, 1e6, " m");
    RequireWindow(r, c);
    c.name = c.boat + " within " + ShortNumber(c.max_m) + " m of the circle";
  } else {
    errors.push_back({sub, "unknown check '" + kind + "'"});
    return;
  }
  c.name = r.String("name", c.name);
  r.Finish();
  s.checks.push_back(std::move(c));
}

// The keys of a restart policy, over `p` (the defaults it starts from).
void ReadRestartPolicy(MapReader& r, RestartPolicy& p) {
  const std::string name = r.String("restart", std::string(RestartName(p.restart)));
  if (auto parsed = ParseRestart(name)) p.restart = *parsed;
  else r.Fail("restart", "expected never, on-failure or always, got '" + name + "'");
  if (auto max = WholeNumber(r, "max_restarts", static_cast<double>(p.max_restarts), 0, 1000)) {
    p.max_restarts = static_cast<int>(*max);
  }
  p.backoff_s = r.Number("backoff_s", p.backoff_s);
  p.max_backoff_s = r.Number("max_backoff_s", p.max_backoff_s);
  RequireIn(r, "backoff_s", p.backoff_s, 0, 600, " s");
  RequireIn(r, "max_backoff_s", p.max_backoff_s, p.backoff_s, 3600, " s");
}

void ReadSupervision(const YAML::Node& node, Scenario& s, Errors& errors) {
  if (!node.IsDefined()) return;
  MapReader r(node, "supervision", errors);
  ReadRestartPolicy(r, s.supervision.defaults);
  if (const YAML::Node processes = r.Node("processes"); processes.IsDefined()) {
    if (!processes.IsMap()) {
      r.Fail("processes", "expected a map of PROCESS: {restart, max_restarts, backoff_s, max_backoff_s}");
    } else {
      for (const auto& kv : processes) {
        const std::string name = kv.first.Scalar();
        MapReader pr(kv.second, r.PathOf("processes") + "." + name, errors);
        RestartPolicy p = s.supervision.defaults;
        ReadRestartPolicy(pr, p);
        pr.Finish();
        s.supervision.processes[name] = p;
      }
    }
  }
  r.Finish();
}

}  // namespace

std::string_view RestartName(Restart restart) noexcept {
  switch (restart) {
    case Restart::kNever: return "never";
    case Restart::kOnFailure: return "on-failure";
    case Restart::kAlways: return "always";
  }
  return "?";
}

std::optional<Restart> ParseRestart(std::string_view name) noexcept {
  for (Restart r : {Restart::kNever, Restart::kOnFailure, Restart::kAlways}) {
    if (RestartName(r) == name) return r;
  }
  return std::nullopt;
}

const RestartPolicy& SupervisionConfig::For(const std::string& process) const {
  auto it = processes.find(process);
  return it == processes.end() ? defaults : it->second;
}

Eigen::Vector2d ObstacleConfig::PositionAt(double t) const {
  if (waypoints.empty()) return start + t * velocity;
  if (t <= waypoints.front().t_s) return waypoints.front().p;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    if (t <= waypoints[i].t_s) {
      const Waypoint& a = waypoints[i - 1];
      const Waypoint& b = waypoints[i];
      return a.p + (b.p - a.p) * ((t - a.t_s) / (b.t_s - a.t_s));
    }
  }
  return waypoints.back().p;
}

Eigen::Vector2d ObstacleConfig::VelocityAt(double t) const {
  if (waypoints.empty()) return velocity;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    if (t >= waypoints[i - 1].t_s && t < waypoints[i].t_s) {
      return (waypoints[i].p - waypoints[i - 1].p) / (waypoints[i].t_s - waypoints[i - 1].t_s);
    }
  }
  return Eigen::Vector2d::Zero();
}

const BoatConfig* Scenario::FindBoat(const std::string& id) const {
  for (const auto& b : boats) {
    if (b.id == id) return &b;
  }
  return nullptr;
}

std::vector<std::string> Scenario::BoatIds() const {
  std::vector<std::string> ids;
  for (const auto& b : boats) ids.push_back(b.id);
  return ids;
}

Result<Scenario> LoadScenario(const std::string& path) {
  Errors errors;
  auto root = config::LoadFile(path, errors);
  if (!root) return errors;
  Scenario s;
  s.path = path;
  const std::string folder = Folder(path);
  MapReader r(*root, "", errors);
  s.name = r.String("name", "scenario");
  if (auto o = r.Node("origin"); o.IsDefined()) {
    MapReader orr(o, "origin", errors);
    s.origin = {orr.Number("lat_deg", Need::kRequired).value_or(0), orr.Number("lon_deg", Need::kRequired).value_or(0)};
    if (std::abs(s.origin.lat_deg) > 85) orr.Fail("lat_deg", "must be within +-85 degrees");
    if (std::abs(s.origin.lon_deg) > 180) orr.Fail("lon_deg", "must be within +-180 degrees");
    orr.Finish();
  }
  if (auto w = r.Node("wind"); w.IsDefined()) {
    MapReader wr(w, "wind", errors);
    s.wind.from_rad = DegToRad(wr.Number("from_deg", 0.0));
    s.wind.speed_mps = wr.Number("speed_mps", 0.0);
    s.wind.gust_mps = wr.Number("gust_mps", 0.0);
    if (auto seed = WholeNumber(wr, "seed", 1.0, 0, std::numeric_limits<unsigned>::max())) {
      s.wind.seed = static_cast<unsigned>(*seed);
    }
    RequireIn(wr, "speed_mps", s.wind.speed_mps, 0, vehicle::kStrongestWindMps, " m/s");
    RequireIn(wr, "gust_mps", s.wind.gust_mps, 0, vehicle::kStrongestWindMps, " m/s");
    wr.Finish();
  }
  if (auto c = r.Node("current"); c.IsDefined()) {
    MapReader cr(c, "current", errors);
    s.current_mps = {cr.Number("x_mps", 0.0), cr.Number("y_mps", 0.0)};
    const double speed = std::hypot(s.current_mps.x(), s.current_mps.y());
    if (speed > vehicle::kStrongestCurrentMps) {
      r.Fail("current",
             "speed " + ShortNumber(speed) + " m/s is above " + ShortNumber(vehicle::kStrongestCurrentMps) + " m/s");
    }
    cr.Finish();
  }
  ReadClock(r.Node("clock"), "clock", s.clock, errors);
  if (auto d = r.Number("domain_id", Need::kOptional)) {
    if (*d < 0 || *d > 232 || *d != std::floor(*d)) r.Fail("domain_id", "must be an integer in [0, 232]");
    s.domain_id = static_cast<int>(*d);
  }
  const YAML::Node boats = r.Node("boats");
  if (!boats.IsSequence() || boats.size() == 0) {
    if (r.ok()) r.Fail("boats", "expected a list of one or more boats");
  } else {
    for (std::size_t i = 0; i < boats.size(); ++i) ReadBoat(boats[i], Index("boats", i), folder, s, errors);
    // One fleet state carries every boat; what one host can run is less (docs/dds.md: 120
    // participants per domain and host, the services included).
    if (boats.size() > msgs::kMaxFleet) {
      r.Fail("boats", std::to_string(boats.size()) + " boats: a fleet has at most " + std::to_string(msgs::kMaxFleet));
    }
  }
  if (auto obs = r.Node("obstacles"); obs.IsDefined()) {
    if (!obs.IsSequence()) r.Fail("obstacles", "expected a list");
    else for (std::size_t i = 0; i < obs.size(); ++i) ReadObstacle(obs[i], Index("obstacles", i), s, errors);
  }
  if (auto a = r.Node("ais"); a.IsDefined()) {
    MapReader ar(a, "ais", errors);
    if (auto files = ar.Node("files"); files.IsDefined()) {
      if (!files.IsSequence()) ar.Fail("files", "expected a list of NMEA files");
      else for (std::size_t i = 0; i < files.size(); ++i) {
        if (auto file = FileOf(ar, Index("files", i), files[i], folder)) s.ais.files.push_back(*file);
      }
    }
    if (auto port = WholeNumber(ar, "udp_port", 0.0, 0, 65535)) s.ais.udp_port = static_cast<int>(*port);
    s.ais.stale_after_s = ar.Number("stale_after_s", 60.0);
    RequireIn(ar, "stale_after_s", s.ais.stale_after_s, 0, kLongestStaleAfterS, " s", true);
    if (ar.Has("range_m")) {
      s.ais.range_m = ar.Number("range_m", 0.0);
      RequireIn(ar, "range_m", s.ais.range_m, 0, kFarthestM, " m", true);
    }
    ar.Finish();
  }
  if (auto checks = r.Node("checks"); checks.IsDefined()) {
    if (!checks.IsSequence()) r.Fail("checks", "expected a list");
    else for (std::size_t i = 0; i < checks.size(); ++i) ReadCheck(checks[i], Index("checks", i), s, errors);
  }
  ReadSupervision(r.Node("supervision"), s, errors);
  if (auto plot = r.Node("plot"); plot.IsDefined()) {
    MapReader pr(plot, "plot", errors);
    const YAML::Node e = pr.Node("extent");
    double v[4];
    if (e.IsSequence() && e.size() == 4 && config::ReadFiniteNumber(e[0], v[0]) && config::ReadFiniteNumber(e[1], v[1]) &&
        config::ReadFiniteNumber(e[2], v[2]) && config::ReadFiniteNumber(e[3], v[3]) && v[1] > v[0] && v[3] > v[2]) {
      s.plot_extent = std::array<double, 4>{v[0], v[1], v[2], v[3]};
    } else if (e.IsDefined()) {
      pr.Fail("extent", "expected [xmin, xmax, ymin, ymax] with xmin < xmax, ymin < ymax");
    }
    pr.Finish();
  }
  r.Finish();
  // Ids are keys on the wire and contact names for the boats: each must be unique.
  struct Named {
    std::string id, path;
    YAML::Node node;
  };
  std::vector<Named> named;
  for (const char* list : {"boats", "obstacles"}) {
    const YAML::Node entries = r.Node(list);
    if (!entries.IsSequence()) continue;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const YAML::Node id = entries[i].IsMap() ? entries[i]["id"] : YAML::Node();
      if (id.IsScalar() && !id.Scalar().empty()) named.push_back({id.Scalar(), Index(list, i) + ".id", id});
    }
  }
  for (std::size_t i = 0; i < named.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (named[i].id != named[j].id) continue;
      errors.push_back({named[i].path,
                        "duplicate id '" + named[i].id + "', already " + named[j].path + config::LineOf(named[i].node)});
      break;
    }
  }
  for (std::size_t i = 0; i < s.checks.size(); ++i) {
    const CheckConfig& c = s.checks[i];
    const BoatConfig* boat = c.boat.empty() ? nullptr : s.FindBoat(c.boat);
    if (!c.boat.empty() && !boat) errors.push_back({"checks", "'" + c.name + "' names unknown boat '" + c.boat + "'"});
    if (c.kind == CheckKind::kMinSeparation && !c.other.empty()) {
      const bool ais = !s.ais.files.empty() || s.ais.udp_port != 0;  // whose targets are known only at run time
      const bool known = s.FindBoat(c.other) || std::any_of(s.obstacles.begin(), s.obstacles.end(),
                                                            [&](const ObstacleConfig& o) { return o.id == c.other; });
      if (c.other == c.boat) {
        errors.push_back({Index("checks", i) + ".min_separation.other",
                          "names the boat itself ('" + c.boat + "'): a separation is between two vessels"});
      } else if (!known && !ais) {
        errors.push_back({Index("checks", i) + ".min_separation.other",
                          "names '" + c.other +
                              "', which is no boat or obstacle of the scenario (and no AIS feed "
                              "could report it)"});
      }
    }
    // A phase the boat's mission does not have would only show as a failed check after the run
    // (a boat given no mission here gets one from the shore later: not known yet).
    if (!boat || !boat->mission || c.phase.empty()) continue;
    const auto& phases = boat->mission->phases;
    if (std::none_of(phases.begin(), phases.end(), [&](const mission::PhaseSpec& p) { return p.name == c.phase; })) {
      std::string known;
      for (const auto& p : phases) known += (known.empty() ? "" : ", ") + p.name;
      errors.push_back({Index("checks", i), "'" + c.name + "' names phase '" + c.phase + "', which " + c.boat +
                                                "'s mission '" + boat->mission->name + "' does not have (its phases: " +
                                                known + ")"});
    }
  }
  for (const auto& [process, policy] : s.supervision.processes) {
    const bool known = process == "physics" || process == "ais" || process == "shore" ||
                       (process.rfind("boat-", 0) == 0 && s.FindBoat(process.substr(5)));
    if (!known) {
      errors.push_back({"supervision.processes." + process,
                        "no process of that name (physics, ais, shore, boat-ID of a boat of the scenario)"});
    }
  }
  if (!errors.empty()) {
    InFile(errors, path);
    return errors;
  }
  return s;
}

std::vector<StartOverlap> StartOverlaps(const Scenario& s) {
  std::vector<StartOverlap> out;
  for (std::size_t i = 0; i < s.boats.size(); ++i) {
    const BoatConfig& a = s.boats[i];
    const auto overlap = [&](const std::string& other, const Eigen::Vector2d& at, double size) {
      const double d = (a.start - at).norm();
      if (d < a.length_m / 2 + size) out.push_back({a.id, other, d, a.length_m / 2 + size});
    };
    for (std::size_t j = i + 1; j < s.boats.size(); ++j) {
      overlap(s.boats[j].id, s.boats[j].start, s.boats[j].length_m / 2);
    }
    for (const auto& o : s.obstacles) overlap(o.id, o.PositionAt(0), o.radius_m);
  }
  return out;
}

std::string StartOverlapText(const StartOverlap& o) {
  return o.a + " and " + o.b + " overlap at the start (" + ShortNumber(std::round(o.distance_m * 100) / 100) +
         " m apart, under " + ShortNumber(std::round(o.touching_m * 100) / 100) +
         " m): the run begins with a collision";
}

Result<bool> CheckDuration(const ClockConfig& clock, double duration_s) {
  if (duration_s >= clock.period_s) return true;
  return Error{"--duration", "is shorter than one control period (" + ShortNumber(clock.period_s) + " s), got " +
                                 ShortNumber(duration_s)};
}

Result<bool> OverrideClock(ClockConfig& clock, const std::string& text) {
  const Error wrong{"--clock", "expected lockstep, realtime or scaled:SPEED (e.g. scaled:4), got '" + text + "'"};
  if (text == "lockstep") {
    clock.mode = msgs::ClockMode::kLockStep;
  } else if (text == "realtime") {
    clock.mode = msgs::ClockMode::kRealTime;
    clock.speed = 1;
  } else if (text.rfind("scaled:", 0) == 0) {
    const std::string number = text.substr(7);
    double speed = 0;
    std::size_t used = 0;
    try {
      speed = std::stod(number, &used);
    } catch (const std::exception&) {
      return wrong;
    }
    if (used != number.size() || !(speed >= kSlowestClock && speed <= kFastestClock)) {
      return Error{"--clock", "the speed of '" + text + "' must be a number in [" + ShortNumber(kSlowestClock) + ", " +
                                  ShortNumber(kFastestClock) + "]"};
    }
    clock.mode = msgs::ClockMode::kScaled;
    clock.speed = speed;
  } else {
    return wrong;
  }
  return true;
}

}  // namespace vfleet::scenario
