// The paper's loop closed: field library -> controller -> boat model. Bounds are stated with
// their reasons; every figure comes from geometry or physics, not from a previous run.

#include "common/vehicle/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "common/core/angles.hpp"
#include "common/field/field.hpp"
#include "common/field/yaml_codec.hpp"

namespace vfleet::vehicle {
namespace {

field::Field Tree(const std::string& text) {
  auto spec = field::ParseFieldYaml(text);
  REQUIRE(spec.ok());
  auto compiled = field::Compile(*spec);
  REQUIRE(compiled.ok());
  return *compiled;
}

std::vector<TrackSample> Simulate(const field::Field& f, const BoatSetup& boat, Pose start,
                                  Environment env, double duration_s) {
  SimOptions options;
  options.duration_s = duration_s;
  auto track = SimulateClosedLoop(f, boat, start, env, options);
  REQUIRE(track.ok());
  return *track;
}

Environment WindFrom(double from_deg, double speed_mps) {
  Environment env;
  env.wind = Wind{DegToRad(from_deg), speed_mps};
  return env;
}

// The paper's circle (1) + (2), enlarged to a 50 m radius; it turns clockwise.
const char* const kCircle50 =
    "{scale: {k: 50, of: {add: [{attract_circle: {rho: 0.5, r0: 1}}, circular]}}}";
constexpr double kRadius = 50.0;

double Radius(const TrackSample& s) { return std::hypot(s.x_m, s.y_m); }

// Clockwise angle swept around the origin over the samples with t >= from_s, in turns.
double ClockwiseTurns(const std::vector<TrackSample>& track, double from_s) {
  double swept = 0.0;
  for (std::size_t i = 1; i < track.size(); ++i) {
    if (track[i - 1].t_s < from_s) continue;
    const double a0 = std::atan2(track[i - 1].y_m, track[i - 1].x_m);
    const double a1 = std::atan2(track[i].y_m, track[i].x_m);
    swept -= WrapPi(a1 - a0);
  }
  return swept / (2.0 * kPi);
}

struct ErrorStats {
  double max_abs = 0.0;
  double rms = 0.0;
};
template <typename F>
ErrorStats Stats(const std::vector<TrackSample>& track, double from_s, F error) {
  ErrorStats st;
  double sum2 = 0.0;
  int n = 0;
  for (const auto& s : track) {
    if (s.t_s < from_s) continue;
    const double e = error(s);
    st.max_abs = std::max(st.max_abs, std::abs(e));
    sum2 += e * e;
    ++n;
  }
  st.rms = std::sqrt(sum2 / n);
  return st;
}

bool Identical(const TrackSample& a, const TrackSample& b) {
  return a.t_s == b.t_s && a.x_m == b.x_m && a.y_m == b.y_m && a.heading_rad == b.heading_rad &&
         a.speed_mps == b.speed_mps && a.desired_heading_rad == b.desired_heading_rad &&
         a.field_x == b.field_x && a.field_y == b.field_y && a.rudder_rad == b.rudder_rad &&
         a.sheet_rad == b.sheet_rad && a.sail_rad == b.sail_rad && a.thrust_n == b.thrust_n &&
         a.steering_rad == b.steering_rad && a.wind_from_rad == b.wind_from_rad &&
         a.wind_speed_mps == b.wind_speed_mps;
}

// A beat to a goal dead upwind (wind from the north at 2 m/s, goal due north of the start) under
// `project` on the point field, measured until the boat is within 10 m of the goal. "In the
// cone" means a heading within 43 deg of the wind: 2 deg less than the cone, since the boat sails
// on its edge.
struct BeatStats {
  double reached_s = -1.0;
  int tacks = 0;  // changes of the side the wind is on, counted outside the cone
  double in_cone_fraction = 0.0;
  double longest_spell_s = 0.0;  // longest time inside the cone in one go
};

BeatStats Beat(const SailboatSetup& setup, double goal_y, double duration_s) {
  const Environment env = WindFrom(90.0, 2.0);
  const field::Field f =
      Tree("{project: {wind_from_deg: 90, half_angle_deg: 45, of: {shift: {x: 0, y: " +
           std::to_string(goal_y) + ", of: attract_point_long}}}}");
  const auto track = Simulate(f, setup, Pose{0.0, 0.0, 0.0}, env, duration_s);
  const double cone = DegToRad(45.0 - 2.0);
  const double dt = track[1].t_s - track[0].t_s;
  BeatStats beat;
  int in_cone = 0, samples = 0, previous_side = 0;
  double spell_s = 0.0;
  for (const auto& s : track) {
    if (std::hypot(s.x_m, s.y_m - goal_y) < 10.0) {
      beat.reached_s = s.t_s;
      break;
    }
    ++samples;
    const double off_wind = WrapPi(s.heading_rad - env.wind.from_rad);
    if (std::abs(off_wind) < cone) {
      ++in_cone;
      spell_s += dt;
      beat.longest_spell_s = std::max(beat.longest_spell_s, spell_s);
    } else {
      spell_s = 0.0;
      const int side = off_wind > 0.0 ? 1 : -1;
      if (previous_side != 0 && side != previous_side) ++beat.tacks;
      previous_side = side;
    }
  }
  beat.in_cone_fraction = static_cast<double>(in_cone) / samples;
  return beat;
}

}  // namespace

TEST_CASE("closed loop: the motorboat converges onto the 50 m circle and goes round clockwise",
          "[closed_loop][motorboat]") {
  const auto track = Simulate(Tree(kCircle50), DefaultBoatSetup(VesselKind::kMotorboat),
                              Pose{100.0, 0.0, DegToRad(90.0)}, Environment{}, 900.0);
  // Near the circle the field tilts inward by only about rho e / R rad (0.57 deg per metre of
  // radial error e), so every degree of heading lag in the steady turn (yaw damping, sideslip)
  // costs nearly two metres: the boat settles a little outside. 3 m bounds a lag of 1.7 deg.
  const ErrorStats st =
      Stats(track, 600.0, [](const TrackSample& s) { return Radius(s) - kRadius; });
  CHECK(st.max_abs < 3.0);
  CHECK(std::abs(Radius(track[200]) - kRadius) > 10.0);  // it did start far off (t = 100 s)
  // 600 s at the field's speed on the circle (|f| = r / 50, so ~1.07 m/s) is ~1.9 laps.
  CHECK(ClockwiseTurns(track, 300.0) > 1.5);
}

TEST_CASE("closed loop: the motorboat follows a rotated, shifted line to within half a metre",
          "[closed_loop][motorboat]") {
  const double phi = DegToRad(30.0);
  const Eigen::Vector2d origin(20.0, -10.0);
  const auto track = Simulate(
      Tree("{shift: {x: 20, y: -10, of: {rotate: {deg: 30, of: {add: [attract_line, go_x]}}}}}"),
      DefaultBoatSetup(VesselKind::kMotorboat), Pose{0.0, 80.0, DegToRad(-90.0)}, Environment{},
      400.0);
  const auto cross_track = [&](const TrackSample& s) {
    const Eigen::Vector2d d = Eigen::Vector2d(s.x_m, s.y_m) - origin;
    return -std::sin(phi) * d.x() + std::cos(phi) * d.y();
  };
  // Close to the line the field turns the boat toward it at about e / 50 rad, so the error decays
  // with time constant 50 m / 1.2 m/s = 42 s: from ~80 m, under 0.5 m after 300 s needs no
  // more than that; a straight line needs no steady lag.
  CHECK(std::abs(cross_track(track.front())) > 70.0);
  const ErrorStats st = Stats(track, 300.0, cross_track);
  CHECK(st.max_abs < 0.5);
  const TrackSample& last = track.back();
  CHECK(std::abs(WrapPi(last.heading_rad - phi)) < DegToRad(1.0));
  CHECK(last.speed_mps == Approx(MotorboatControllerParams{}.cruise_speed_mps).epsilon(0.01));
}

TEST_CASE("closed loop: a sailboat reaching along a line settles where its leeway is compensated",
          "[closed_loop][sailboat]") {
  // The line runs east, the wind blows from the north. Leeway (§1.2: p1 a) pushes the boat south
  // at 0.2 m/s, so over ground it only runs along the line if it heads up by asin(p1 a / v);
  // the line field points that way at e = -50 tan(tan(that angle)). The test predicts the offset
  // from the measured speed and checks the track against it.
  const Environment env = WindFrom(90.0, 2.0);
  const auto track =
      Simulate(Tree("{add: [attract_line, go_x]}"), DefaultBoatSetup(VesselKind::kSailboat),
               Pose{0.0, 60.0, 0.0}, env, 400.0);
  const TrackSample& last = track.back();
  const double drift = SailboatParams{}.p1 * env.wind.speed_mps;
  const double expected_e = -50.0 * std::tan(std::tan(std::asin(drift / last.speed_mps)));
  const ErrorStats st =
      Stats(track, 250.0, [&](const TrackSample& s) { return s.y_m - expected_e; });
  CHECK(st.max_abs < 0.3);
  CHECK(std::abs(last.y_m) < 6.0);
  CHECK(last.speed_mps > 1.5);  // a beam reach in 2 m/s of wind
  CHECK(last.x_m > 500.0);
}

TEST_CASE("closed loop: a sailboat follows the circle, tacking through its upwind arc",
          "[closed_loop][sailboat]") {
  // A sailboat cannot follow the 90-degree arc where the circle's tangent is in the no-go cone
  // (going clockwise with the wind from the north: the west side). `project` sends it along
  // the cone's edge instead, and a straight close-hauled leg across a 90-degree arc of a 50 m
  // circle ends up to R (sqrt 2 - 1) = 21 m outside it, plus the tack's overshoot; after the
  // tack the field brings it back over the next half lap. The bounds allow for that: 30 m at
  // worst, 12 m rms, and on the east side (x > 35 m, a half lap after the tack) 8 m.
  const Environment env = WindFrom(90.0, 2.0);
  const auto track = Simulate(
      Tree(std::string("{project: {wind_from_deg: 90, half_angle_deg: 45, of: ") + kCircle50 +
           "}}"),
      DefaultBoatSetup(VesselKind::kSailboat), Pose{100.0, 0.0, DegToRad(-90.0)}, env, 900.0);
  const auto radial = [](const TrackSample& s) { return Radius(s) - kRadius; };
  const ErrorStats all = Stats(track, 300.0, radial);
  CHECK(all.max_abs < 30.0);
  CHECK(all.rms < 12.0);
  double east_max = 0.0;
  for (const auto& s : track) {
    if (s.t_s >= 300.0 && s.x_m > 35.0) east_max = std::max(east_max, std::abs(radial(s)));
  }
  CHECK(east_max < 8.0);
  CHECK(ClockwiseTurns(track, 300.0) > 3.0);
}

TEST_CASE("closed loop: a sailboat beats to a goal dead upwind by tacking, default 30 s legs",
          "[closed_loop][sailboat]") {
  // Goal 500 m upwind. Close-hauled the boat makes about 4 m/s at 45 deg to the wind, less
  // 0.2 m/s of leeway: ~2.6 m/s toward the goal, so ~200 s plus the tacks; with 30 s legs that is
  // several tacks. A tack keeps the heading in the cone ~8 s, so with legs of L s the share of
  // time in the cone is about 8 / (8 + L): 21 % here, bound 30 %.
  const BeatStats beat = Beat(SailboatSetup{}, 500.0, 600.0);
  INFO("reached at " << beat.reached_s << " s, tacks " << beat.tacks << ", time in the no-go cone "
                     << 100.0 * beat.in_cone_fraction << " %, longest spell "
                     << beat.longest_spell_s << " s");
  CHECK(beat.reached_s > 0.0);
  CHECK(beat.reached_s < 400.0);
  CHECK(beat.tacks >= 5);
  CHECK(beat.in_cone_fraction < 0.30);
  CHECK(beat.longest_spell_s < 15.0);
}

TEST_CASE("closed loop: with 60 s legs the sailboat beats upwind spending little time head to wind",
          "[closed_loop][sailboat]") {
  // As above with 800 m to go and legs of at least 60 s: 8 / (8 + 60) = 12 %, bound 20 %.
  SailboatSetup setup;
  setup.controller.min_leg_s = 60.0;
  const BeatStats beat = Beat(setup, 800.0, 600.0);
  INFO("reached at " << beat.reached_s << " s, tacks " << beat.tacks << ", time in the no-go cone "
                     << 100.0 * beat.in_cone_fraction << " %, longest spell "
                     << beat.longest_spell_s << " s");
  CHECK(beat.reached_s > 0.0);
  CHECK(beat.tacks >= 4);
  CHECK(beat.in_cone_fraction < 0.20);
  CHECK(beat.longest_spell_s < 15.0);
}

TEST_CASE("closed loop: without tack hysteresis the sailboat tacks in place and gets nowhere",
          "[closed_loop][sailboat]") {
  // Why SailboatControllerParams::min_leg_s exists: the projected field changes tack on the
  // line through the goal and steers toward it from both sides.
  SailboatSetup setup;
  setup.controller.min_leg_s = 0.0;
  const auto track = Simulate(Tree("{project: {wind_from_deg: 90, half_angle_deg: 45, of: {shift: "
                                   "{x: 0, y: 500, of: attract_point_long}}}}"),
                              setup, Pose{0.0, 0.0, 0.0}, WindFrom(90.0, 2.0), 600.0);
  CHECK(track.back().y_m < 100.0);
}

TEST_CASE("closed loop: live project_wind keeps set-points out of the gusty wind's no-go cone",
          "[closed_loop][sailboat]") {
  // The loop hands the measured (true, gusty) wind to live nodes. With `project_wind` every
  // set-point then lies on or outside the cone about the wind of that moment; a fixed `project`
  // about the mean wind does not, as the wind swings by its gusts (8 deg standard deviation).
  Environment env = WindFrom(90.0, 3.0);
  env.gusts.speed_std_mps = 0.5;
  env.gusts.direction_std_rad = DegToRad(8.0);
  env.gusts.time_constant_s = 20.0;
  env.gusts.seed = 7;
  const auto worst_inside = [&](const char* projection) {
    const auto track = Simulate(Tree(std::string("{") + projection +
                                     ", of: {shift: {x: 0, y: 500, of: attract_point_long}}}}"),
                                SailboatSetup{}, Pose{0.0, 0.0, 0.0}, env, 400.0);
    double worst = 0.0;  // how far inside the momentary cone a set-point went, rad
    for (const auto& s : track) {
      const double off = std::abs(WrapPi(s.desired_heading_rad - s.wind_from_rad));
      worst = std::max(worst, DegToRad(45.0) - off);
    }
    const TrackSample& last = track.back();
    return std::make_pair(worst, std::hypot(last.x_m, last.y_m - 500.0));
  };
  const auto live = worst_inside("project_wind: {half_angle_deg: 45");
  const auto fixed = worst_inside("project: {wind_from_deg: 90, half_angle_deg: 45");
  CHECK(live.first < 1e-9);
  CHECK(fixed.first > DegToRad(5.0));
  CHECK(live.second < 20.0);  // and it still gets to the goal
}

TEST_CASE("closed loop: identical inputs give bit-identical tracks, gusts included",
          "[closed_loop][determinism]") {
  Environment env = WindFrom(60.0, 3.0);
  env.gusts.speed_std_mps = 0.6;
  env.gusts.direction_std_rad = DegToRad(8.0);
  env.gusts.seed = 42;
  env.current_mps = Eigen::Vector2d(0.1, -0.05);
  const field::Field f = Tree(
      std::string("{project: {wind_from_deg: 60, half_angle_deg: 45, of: ") + kCircle50 + "}}");
  for (VesselKind kind : {VesselKind::kSailboat, VesselKind::kMotorboat}) {
    const auto a = Simulate(f, DefaultBoatSetup(kind), Pose{80.0, 10.0, 1.0}, env, 300.0);
    const auto b = Simulate(f, DefaultBoatSetup(kind), Pose{80.0, 10.0, 1.0}, env, 300.0);
    REQUIRE(a.size() == b.size());
    bool same = true;
    for (std::size_t i = 0; i < a.size(); ++i) same = same && Identical(a[i], b[i]);
    INFO(KindName(kind));
    CHECK(same);
  }
}

TEST_CASE("closed loop: another gust seed gives another sailboat track",
          "[closed_loop][determinism]") {
  Environment env = WindFrom(60.0, 3.0);
  env.gusts.speed_std_mps = 0.6;
  env.gusts.direction_std_rad = DegToRad(8.0);
  const field::Field f = Tree(kCircle50);
  env.gusts.seed = 1;
  const auto a =
      Simulate(f, DefaultBoatSetup(VesselKind::kSailboat), Pose{80.0, 10.0, 1.0}, env, 300.0);
  env.gusts.seed = 2;
  const auto b =
      Simulate(f, DefaultBoatSetup(VesselKind::kSailboat), Pose{80.0, 10.0, 1.0}, env, 300.0);
  CHECK(std::hypot(a.back().x_m - b.back().x_m, a.back().y_m - b.back().y_m) > 1.0);
  CHECK(a.back().wind_speed_mps != b.back().wind_speed_mps);
}

TEST_CASE("closed loop: halving the integration step moves a 10-minute sailboat track by < 0.5 m",
          "[closed_loop][sailboat]") {
  // Checks the step documented in SailboatParams: RK4 at 0.05 s is converged for this model.
  const field::Field f = Tree(
      std::string("{project: {wind_from_deg: 90, half_angle_deg: 45, of: ") + kCircle50 + "}}");
  SailboatSetup coarse;
  SailboatSetup fine;
  fine.model.integration_step_s = 0.025;
  const Environment env = WindFrom(90.0, 2.0);
  const auto a = Simulate(f, coarse, Pose{70.0, 0.0, DegToRad(-90.0)}, env, 600.0);
  const auto b = Simulate(f, fine, Pose{70.0, 0.0, DegToRad(-90.0)}, env, 600.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::hypot(a[i].x_m - b[i].x_m, a[i].y_m - b[i].y_m));
  }
  CHECK(worst < 0.5);
}

TEST_CASE("closed loop: halving the integration step moves a motorboat track by < 5 cm",
          "[closed_loop][motorboat]") {
  // Checks the step documented in MotorboatParams, with a start that forces a full-lock turn
  // (the stiffest yaw dynamics) onto a 10 m circle.
  const field::Field f =
      Tree("{scale: {k: 10, of: {add: [{attract_circle: {rho: 0.5, r0: 1}}, circular]}}}");
  MotorboatSetup coarse;
  MotorboatSetup fine;
  fine.model.integration_step_s = 0.025;
  const auto a = Simulate(f, coarse, Pose{30.0, 0.0, 0.0}, Environment{}, 300.0);
  const auto b = Simulate(f, fine, Pose{30.0, 0.0, 0.0}, Environment{}, 300.0);
  double worst = 0.0, tightest = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::hypot(a[i].x_m - b[i].x_m, a[i].y_m - b[i].y_m));
    tightest = std::max(tightest, std::abs(a[i].steering_rad));
  }
  CHECK(tightest == Approx(MotorboatParams{}.steering_limit_rad));
  CHECK(worst < 0.05);
}

TEST_CASE("closed loop: samples start at the start pose and come every sample period",
          "[closed_loop]") {
  SimOptions options;
  options.duration_s = 10.0;
  options.sample_period_s = 0.5;
  auto track = SimulateClosedLoop(Tree("go_x"), DefaultBoatSetup(VesselKind::kMotorboat),
                                  Pose{3.0, 4.0, 0.5}, Environment{}, options);
  REQUIRE(track.ok());
  REQUIRE(track->size() == 21);
  CHECK(track->front().x_m == 3.0);
  CHECK(track->front().heading_rad == 0.5);
  CHECK(track->back().t_s == Approx(10.0));
  CHECK((*track)[7].t_s == Approx(3.5));
  for (const auto& s : *track) CHECK(s.rudder_rad == 0.0);  // a motorboat has none
  CHECK(track->back().thrust_n > 0.0);
}

TEST_CASE("closed loop: invalid options are reported by name, all at once", "[closed_loop]") {
  SimOptions options;
  options.duration_s = 0.0;
  options.control_period_s = std::nan("");
  Environment env;
  env.wind.speed_mps = -2.0;
  auto track =
      SimulateClosedLoop(Tree("go_x"), DefaultBoatSetup(VesselKind::kSailboat), Pose{}, env, options);
  REQUIRE_FALSE(track.ok());
  const std::string text = ToString(track.errors());
  CHECK_THAT(text, Catch::Contains("duration_s"));
  CHECK_THAT(text, Catch::Contains("control_period_s"));
  CHECK_THAT(text, Catch::Contains("wind"));
}

}  // namespace vfleet::vehicle
