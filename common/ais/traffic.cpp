#include "common/ais/traffic.hpp"

#include <cmath>
#include <cstdio>

#include "common/ais/encoder.hpp"
#include "common/core/angles.hpp"

namespace vfleet::ais {
namespace {

constexpr double kKnotsPerMps = 3600.0 / 1852.0;
constexpr double kStaticEveryS = 360.0;
constexpr double kMaxTurnRadS = 0.5 * kPi / 180.0;

double CompassDeg(double course_rad) {
  const double deg = 90.0 - course_rad * 180.0 / kPi;
  const double w = std::fmod(deg, 360.0);
  return w < 0 ? w + 360.0 : w;
}

}  // namespace

TrafficSimulator::TrafficSimulator(const TrafficOptions& options)
    : options_(options), frame_(options.origin), random_(options.seed) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  vessels_.resize(options.vessels);
  leg_end_s_.resize(options.vessels);
  for (std::size_t i = 0; i < vessels_.size(); ++i) {
    Vessel& v = vessels_[i];
    v.class_b = unit(random_) < options.class_b_share;
    // MMSIs of two real MIDs (227 France, 338 USA), numbered: distinct, nine digits.
    v.mmsi = static_cast<std::uint32_t>((v.class_b ? 338000000U : 227000000U) + i);
    char name[32];
    std::snprintf(name, sizeof name, "SIM %s %05zu", v.class_b ? "B" : "A", i % 100000);
    v.name = name;
    v.length_m = v.class_b ? 5.0 + 10.0 * unit(random_) : 20.0 + 180.0 * unit(random_);
    v.beam_m = v.length_m / 5.0;
    const double top = v.class_b ? std::min(options.max_speed_mps, 8.0) : options.max_speed_mps;
    v.speed_mps = options.min_speed_mps + (top - options.min_speed_mps) * unit(random_);
    const double r = options.radius_m * std::sqrt(unit(random_));
    const double a = 2 * kPi * unit(random_);
    v.p0 = options.centre_m + r * Eigen::Vector2d(std::cos(a), std::sin(a));
    v.course0_rad = WrapPi(2 * kPi * unit(random_));
    v.turn_rad_s = kMaxTurnRadS * (2 * unit(random_) - 1);
    leg_end_s_[i] = kLegS * (0.5 + unit(random_));
    due_.push({PositionInterval(v) * unit(random_), i, false});
    due_.push({kStaticEveryS * unit(random_), i, true});
  }
}

double TrafficSimulator::CourseAt(const Vessel& v, double t_s) const noexcept {
  return v.course0_rad + v.turn_rad_s * (t_s - v.t0);
}

Eigen::Vector2d TrafficSimulator::PositionAt(std::size_t i, double t_s) const {
  const Vessel& v = vessels_[i];
  const double dt = t_s - v.t0;
  if (std::abs(v.turn_rad_s) < 1e-12) {
    return v.p0 + v.speed_mps * dt * Eigen::Vector2d(std::cos(v.course0_rad), std::sin(v.course0_rad));
  }
  const double c1 = CourseAt(v, t_s);
  const double r = v.speed_mps / v.turn_rad_s;
  return v.p0 + r * Eigen::Vector2d(std::sin(c1) - std::sin(v.course0_rad), std::cos(v.course0_rad) - std::cos(c1));
}

void TrafficSimulator::NewLeg(Vessel& v, double t_s) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t i = static_cast<std::size_t>(&v - vessels_.data());
  const Eigen::Vector2d p = PositionAt(i, t_s);
  v.course0_rad = WrapPi(CourseAt(v, t_s));
  v.p0 = p;
  v.t0 = t_s;
  v.turn_rad_s = kMaxTurnRadS * (2 * unit(random_) - 1);
  const Eigen::Vector2d home = options_.centre_m - p;
  if (home.norm() > options_.radius_m) {
    // Outside the circle: head back in, within 30 degrees of the centre, on a straight leg.
    v.course0_rad = WrapPi(std::atan2(home.y(), home.x()) + (unit(random_) - 0.5) * kPi / 3);
    v.turn_rad_s = 0;
  }
  leg_end_s_[i] = t_s + kLegS * (0.5 + unit(random_));
}

double TrafficSimulator::PositionInterval(const Vessel& v) const noexcept {
  if (v.class_b) return 30.0;
  return v.speed_mps * kKnotsPerMps < 14.0 ? 10.0 / 3.0 : 2.0;
}

void TrafficSimulator::Report(Vessel& v, const Due& due, std::vector<TimedSentence>& out) {
  const std::size_t i = due.vessel;
  const char channel = channel_b_ ? 'B' : 'A';
  channel_b_ = !channel_b_;
  const MessageHeader header{static_cast<std::uint8_t>(0), 0, v.mmsi};
  const auto to_bow = static_cast<std::uint16_t>(std::lround(v.length_m * 0.6));
  const auto to_stern = static_cast<std::uint16_t>(std::lround(v.length_m) - to_bow);
  const auto to_side = static_cast<std::uint8_t>(std::lround(v.beam_m / 2));
  const Dimensions dims{to_bow, to_stern, to_side, to_side};
  std::vector<Payload> payloads;
  if (due.static_report && !v.class_b) {
    StaticVoyageData m;
    m.header = header;
    m.header.type = 5;
    m.callsign = "F" + std::to_string(i % 100000);
    m.name = v.name;
    m.ship_type = 70;  // cargo
    m.dimensions = dims;
    m.epfd = 1;
    m.draught_m = 2.0 + v.length_m / 40.0;
    m.destination = "BREST";
    payloads.push_back(Encode(m));
  } else if (due.static_report) {
    ClassBStaticA a;
    a.header = header;
    a.header.type = 24;
    a.name = v.name;
    payloads.push_back(Encode(a));
    ClassBStaticB b;
    b.header = a.header;
    b.ship_type = 37;  // pleasure craft
    b.vendor_id = "VFL";
    b.callsign = "N" + std::to_string(i % 100000);
    b.dimensions = dims;
    payloads.push_back(Encode(b));
  } else {
    const GeoPoint geo = frame_.ToGeo(PositionAt(i, due.t_s));
    const double course = CompassDeg(CourseAt(v, due.t_s));
    const auto second = static_cast<std::uint8_t>(static_cast<long>(std::floor(due.t_s)) % 60);
    if (v.class_b) {
      ClassBPositionReport m;
      m.header = header;
      m.header.type = 18;
      m.kinematics.speed_knots = v.speed_mps * kKnotsPerMps;
      m.kinematics.position = geo;
      m.kinematics.course_compass_deg = course;
      m.kinematics.heading_compass_deg = course;
      m.kinematics.utc_second = second;
      m.carrier_sense = true;
      payloads.push_back(Encode(m));
    } else {
      ClassAPositionReport m;
      m.header = header;
      m.header.type = 1;
      m.nav_status = NavigationStatus::kUnderWayUsingEngine;
      m.turn_kind = TurnKind::kRate;
      m.rate_of_turn_deg_per_min = -v.turn_rad_s * 180.0 / kPi * 60.0;  // AIS: positive to starboard
      m.speed_knots = v.speed_mps * kKnotsPerMps;
      m.position = geo;
      m.course_compass_deg = course;
      m.heading_compass_deg = course;
      m.utc_second = second;
      payloads.push_back(Encode(m));
    }
  }
  for (const Payload& p : payloads) {
    const std::vector<std::string> sentences = ToSentences(p, channel, sequence_);
    if (sentences.size() > 1) sequence_ = (sequence_ + 1) % 10;
    for (const auto& s : sentences) out.push_back({due.t_s, s});
  }
}

std::vector<TimedSentence> TrafficSimulator::Until(double t_s) {
  std::vector<TimedSentence> out;
  while (!due_.empty() && due_.top().t_s <= t_s) {
    const Due due = due_.top();
    due_.pop();
    Vessel& v = vessels_[due.vessel];
    while (leg_end_s_[due.vessel] <= due.t_s) NewLeg(v, leg_end_s_[due.vessel]);
    Report(v, due, out);
    due_.push({due.t_s + (due.static_report ? kStaticEveryS : PositionInterval(v)), due.vessel, due.static_report});
  }
  return out;
}

}  // namespace vfleet::ais
