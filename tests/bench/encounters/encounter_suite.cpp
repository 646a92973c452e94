#include "tests/bench/encounters/encounter_suite.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "common/core/angles.hpp"
#include "common/mission/mission_yaml.hpp"

namespace vfleet::bench {
namespace {

constexpr double kCruiseMotor = 1.2;  // the motorboat's cruise through the water (a fleet boat's line)
// More than the boat's stopping distance plus its turning diameter: the motorboat coasts to rest
// from 1.2 m/s in 0.9 m (m11 u / X_u) and circles in 7.1 m at the tightest (vfleet-field sim on
// a 1 m circle field); a sailboat cannot stop, and its tightest circle in 5 m/s of wind wanders
// over 18 x 21 m (README, "Predictive avoidance").
constexpr double kEscapeRoom = 30.0;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The mission of a boat that follows the line through (x, y) at course `deg`.
mission::MissionSpec LineMission(const std::string& name, double x, double y, double deg, bool sailboat, Avoidance a) {
  const std::string repel = "{repel_contacts: {k: 80, range_m: 60}}";
  const std::string avoid = a == Avoidance::kReactive
                                ? repel
                                : "{colregs: {deg: 45, of: {predict_contacts: {horizon_s: 60, of: " + repel + "}}}}";
  const std::string line = "{shift: {x: " + Num(x) + ", y: " + Num(y) + ", of: {rotate: {deg: " + Num(deg) +
                           ", of: {add: [attract_line, go_x]}}}}}";
  std::string field = "{add: [" + line + ", " + avoid + "]}";
  // The predictive sailboat also picks the tack that opens the distance (project_wind open_tack_s).
  if (sailboat) {
    field = std::string("{project_wind: {half_angle_deg: 45") + (a == Avoidance::kReactive ? "" : ", open_tack_s: 60") +
            ", of: " + field + "}}";
  }
  const std::string text = "{name: " + name + ", phases: [{name: go, field: " + field + "}]}";
  Result<mission::MissionSpec> m = mission::ParseMission(YAML::Load(text), name);
  if (!m) throw std::logic_error(ToString(m.errors()) + " in " + text);
  return std::move(m).value();
}

scenario::Scenario World(const Encounter& e, double duration_s) {
  scenario::Scenario s;
  s.name = "encounter-" + std::to_string(e.index);
  s.wind.from_rad = e.wind_from_rad;
  s.wind.speed_mps = e.wind_mps;
  s.wind.seed = static_cast<unsigned>(e.index + 1);
  s.clock.mode = msgs::ClockMode::kLockStep;
  s.clock.duration_s = duration_s;
  return s;
}

scenario::BoatConfig Boat(const std::string& id, vehicle::VesselKind kind, Eigen::Vector2d start, double course_rad,
                          mission::MissionSpec mission) {
  scenario::BoatConfig b;
  b.id = id;
  b.kind = kind;
  b.start = start;
  b.heading_rad = course_rad;
  b.length_m = kBoatLength;
  b.mission = std::move(mission);
  return b;
}

bool Sailable(double course_rad, double wind_from_rad) {
  return std::abs(std::remainder(course_rad - wind_from_rad, 2 * kPi)) > DegToRad(60);
}

}  // namespace

std::string_view AvoidanceName(Avoidance a) noexcept {
  switch (a) {
    case Avoidance::kReactive: return "reactive";
    case Avoidance::kPredictive: return "predictive";
    case Avoidance::kPredictiveNoIntent: return "predictive, no intent";
  }
  return "?";
}

std::string Encounter::Geometry() const {
  std::string out;
  for (const auto& o : others) out += (out.empty() ? "" : "+") + o.geometry + (o.fleet_boat ? "(boat)" : "");
  return out;
}

scenario::Scenario AloneScenario(const Encounter& e, double duration_s) {
  scenario::Scenario s = World(e, duration_s);
  const bool sail = e.kind == vehicle::VesselKind::kSailboat;
  s.boats.push_back(Boat("own", e.kind, {0, 0}, 0, LineMission("own", 0, 0, 0, sail, Avoidance::kReactive)));
  return s;
}

scenario::Scenario EncounterScenario(const Encounter& e, Avoidance a, double duration_s) {
  scenario::Scenario s = World(e, duration_s);
  const bool sail = e.kind == vehicle::VesselKind::kSailboat;
  s.boats.push_back(Boat("own", e.kind, {0, 0}, 0, LineMission("own", 0, 0, 0, sail, a)));
  for (const auto& o : e.others) {
    const double course = std::atan2(o.velocity.y(), o.velocity.x());
    if (o.fleet_boat) {
      const bool other_sail = o.kind == vehicle::VesselKind::kSailboat;
      s.boats.push_back(Boat(o.id, o.kind, o.start, course,
                             LineMission(o.id, o.start.x(), o.start.y(), RadToDeg(course), other_sail, a)));
    } else {
      scenario::ObstacleConfig ob;
      ob.id = o.id;
      ob.name = o.id;
      ob.radius_m = o.radius_m;
      ob.start = o.start;
      ob.velocity = o.velocity;
      s.obstacles.push_back(ob);
    }
  }
  return s;
}

Encounter DrawBoat(std::uint64_t seed, int index) {
  std::mt19937_64 rng(seed * 1000003u + static_cast<std::uint64_t>(index));
  std::uniform_real_distribution<double> u(0, 1);
  Encounter e;
  e.index = index;
  e.kind = u(rng) < 0.5 ? vehicle::VesselKind::kMotorboat : vehicle::VesselKind::kSailboat;
  e.wind_mps = 3 + 4 * u(rng);
  do {
    e.wind_from_rad = std::remainder(2 * kPi * u(rng), 2 * kPi);
  } while (e.kind == vehicle::VesselKind::kSailboat && !Sailable(0.0, e.wind_from_rad));
  return e;
}

void DrawOthers(std::uint64_t seed, Encounter& e, const std::vector<TrackPoint>& alone) {
  if (alone.size() < 2) throw std::logic_error("the unobstructed run has no track");
  std::mt19937_64 rng((seed * 1000003u + static_cast<std::uint64_t>(e.index)) ^ 0x9e3779b97f4a7c15ull);
  std::uniform_real_distribution<double> u(0, 1);
  auto between = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  const double arrival = alone.back().t_s;
  const double r = u(rng);
  const int count = r < 0.5 ? 1 : r < 0.8 ? 2 : 3;
  static const char* kGeometries[] = {"head-on", "crossing-starboard", "crossing-port", "overtaking", "overtaken"};
  e.escapable = true;
  for (int k = 0; k < count; ++k) {
    Other o;
    o.id = "other" + std::to_string(k + 1);
    o.geometry = kGeometries[std::uniform_int_distribution<int>(0, 4)(rng)];
    // Where the boat would be: somewhere from a sixth to four fifths of its unobstructed run.
    const double t_meet = between(arrival / 6, arrival * 0.8);
    const TrackPoint* at = &alone.front();
    for (const auto& pt : alone) {
      if (pt.t_s > t_meet) break;
      at = &pt;
    }
    const double own_speed = std::max(at->v.norm(), 0.3);
    const double own_course = std::atan2(at->v.y(), at->v.x());
    double course = own_course, ratio = 1;
    if (o.geometry == "head-on") {
      course += kPi + DegToRad(between(-10, 10));
      ratio = between(0.3, 1.5);
    } else if (o.geometry == "crossing-starboard" || o.geometry == "crossing-port") {
      const double side = o.geometry == "crossing-starboard" ? 1.0 : -1.0;  // from starboard it heads to port
      course += side * DegToRad(between(45, 135));
      ratio = between(0.3, 1.5);
    } else if (o.geometry == "overtaking") {
      course += DegToRad(between(-10, 10));
      ratio = between(0.2, 0.6);
    } else {
      course += DegToRad(between(-10, 10));
      ratio = between(1.2, 1.5);
    }
    // One in four crossing or head-on others is a fleet boat of the same kind when it can sail
    // its line: its speed is its own, so the ratio is what the models make of it.
    const bool may_be_boat = o.geometry != "overtaking" && o.geometry != "overtaken";
    if (may_be_boat && u(rng) < 0.25 &&
        (e.kind == vehicle::VesselKind::kMotorboat || Sailable(course, e.wind_from_rad))) {
      o.fleet_boat = true;
      o.kind = e.kind;
      ratio = e.kind == vehicle::VesselKind::kMotorboat ? kCruiseMotor / own_speed : 1.0;
    }
    o.radius_m = o.fleet_boat ? kBoatLength / 2 : between(1, 4);
    o.speed_ratio = ratio;
    o.meet_t_s = t_meet;
    o.velocity = ratio * own_speed * Eigen::Vector2d(std::cos(course), std::sin(course));
    // Aimed at the boat's unobstructed position, give or take the two hulls' size.
    const Eigen::Vector2d normal(-std::sin(course), std::cos(course));
    const Eigen::Vector2d meet = at->p + normal * between(-1, 1) * (o.radius_m + kBoatLength / 2 + 2);
    o.start = meet - o.velocity * t_meet;
    const double clearance = o.start.norm() - o.radius_m - kBoatLength / 2;
    if (ratio > 1.0 || clearance < kEscapeRoom) e.escapable = false;
    e.others.push_back(o);
  }
}

}  // namespace vfleet::bench
