// The vessel interface (common/vehicle/vessel.hpp): each kind's hull and helm are exactly its
// model and controller, reading only its own fields of the kind-free records; the names, the
// halt and the unattended hull.
#include <catch2/catch.hpp>

#include "common/core/angles.hpp"
#include "common/vehicle/vessel.hpp"

namespace vfleet::vehicle {
namespace {

HullState At(double x, double y, double heading, double surge = 0.0) {
  HullState s;
  s.x_m = x;
  s.y_m = y;
  s.heading_rad = heading;
  s.surge_mps = surge;
  return s;
}

Environment Sea() {
  Environment e;
  e.wind = Wind{DegToRad(90), 4.0};
  e.gusts.speed_std_mps = 0.5;
  e.current_mps = {0.1, -0.05};
  return e;
}

TEST_CASE("vessel kinds have one name each, and parse from it", "[vehicle][vessel]") {
  CHECK(ParseVesselKind("sailboat") == VesselKind::kSailboat);
  CHECK(ParseVesselKind("motorboat") == VesselKind::kMotorboat);
  CHECK_FALSE(ParseVesselKind("Sailboat").has_value());
  CHECK_FALSE(ParseVesselKind("").has_value());
  for (VesselKind k : {VesselKind::kSailboat, VesselKind::kMotorboat}) {
    CHECK(ParseVesselKind(KindName(k)) == k);
    CHECK(KindOf(DefaultBoatSetup(k)) == k);
    CHECK(MakeHull(DefaultBoatSetup(k), HullState{}, Environment{})->kind() == k);
    CHECK(MakeHelm(DefaultBoatSetup(k))->kind() == k);
    CHECK(DefaultLengthM(k) > 0);
  }
}

TEST_CASE("a sailboat hull is Jaulin's model, and reads only the rudder and the sheet", "[vehicle][vessel]") {
  const SailboatSetup setup;
  const Environment sea = Sea();
  auto hull = MakeHull(setup, At(3, 4, 0.5, 1.0), sea);
  auto noisy = MakeHull(setup, At(3, 4, 0.5, 1.0), sea);
  SailboatModel model(setup.model, SailboatState{3, 4, 0.5, 1.0, 0}, WindModel(sea.wind, sea.gusts), sea.current_mps);
  Actuation a;
  a.rudder_rad = 0.2;
  a.sheet_rad = 0.7;
  Actuation other_fields = a;
  other_fields.thrust_n = 100;
  other_fields.steering_rad = -0.4;
  other_fields.motor_on = false;
  for (int i = 0; i < 200; ++i) {
    hull->Step(0.1, a);
    noisy->Step(0.1, other_fields);
    model.Step(0.1, SailboatInput{0.2, 0.7});
  }
  const HullState s = hull->state();
  CHECK(s.x_m == model.state().x_m);
  CHECK(s.y_m == model.state().y_m);
  CHECK(s.heading_rad == model.state().heading_rad);
  CHECK(s.surge_mps == model.state().speed_mps);
  CHECK(s.sway_mps == 0);
  CHECK(noisy->state().x_m == s.x_m);
  CHECK(noisy->state().yaw_rate_radps == s.yaw_rate_radps);
  CHECK(hull->TrueWind(20.0).speed_mps == model.wind().speed_mps);
  const ActuatorReadings r = hull->Readings(Actuation{1.5, 3.0, 0, 0, true});
  CHECK(r.rudder_rad == Approx(setup.model.rudder_limit_rad));  // clamped as the hull takes it
  CHECK(r.sheet_rad == Approx(setup.model.sheet_limit_rad));
}

TEST_CASE("a motorboat hull is the 3-DOF model, and motor_on false cuts the thrust", "[vehicle][vessel]") {
  const MotorboatSetup setup;
  const Environment sea = Sea();
  auto hull = MakeHull(setup, At(0, 0, 0), sea);
  auto off = MakeHull(setup, At(0, 0, 0), sea);
  MotorboatModel model(setup.model, MotorboatState{}, sea.current_mps);
  Actuation a;
  a.thrust_n = 80;
  a.steering_rad = 0.2;
  a.rudder_rad = 0.5;  // a sailboat's field: ignored
  Actuation stopped = a;
  stopped.motor_on = false;
  for (int i = 0; i < 100; ++i) {
    hull->Step(0.1, a);
    off->Step(0.1, stopped);
    model.Step(0.1, MotorboatInput{80, 0.2});
  }
  CHECK(hull->state().x_m == model.state().x_m);
  CHECK(hull->state().sway_mps == model.state().sway_mps);
  CHECK(hull->state().sway_mps != 0);  // a turning motorboat skids
  // No thrust: only the current moves it, 0.1 m/s east and 0.05 south for 10 s.
  CHECK(off->state().x_m == Approx(1.0).margin(1e-9));
  CHECK(off->state().y_m == Approx(-0.5).margin(1e-9));
}

TEST_CASE("each helm is its kind's controller, and Halt stops driving and holds the heading", "[vehicle][vessel]") {
  const Wind wind{DegToRad(90), 4.0};
  const Eigen::Vector2d field(3.0, 1.0);
  SECTION("sailboat") {
    const SailboatSetup setup;
    auto helm = MakeHelm(setup);
    SailboatController controller(setup.controller);
    const HullState s = At(0, 0, 0.3, 1.5);
    const HelmOutput out = helm->Steer(field, s, wind, 10.0);
    const SailboatCommand cmd = controller.Update(field, SailboatState{0, 0, 0.3, 1.5, 0}, wind, 10.0);
    CHECK(out.actuation.rudder_rad == cmd.input.rudder_rad);
    CHECK(out.actuation.sheet_rad == cmd.input.sheet_rad);
    CHECK(out.desired_heading_rad == cmd.desired_heading_rad);
    const HelmOutput halt = helm->Halt(s);
    CHECK(halt.actuation.rudder_rad == 0);
    CHECK(halt.actuation.sheet_rad == 0);  // the sail on the centreline
    CHECK(halt.desired_heading_rad == 0.3);
    // It intends its desired heading at the speed it has: a sailboat cannot choose its speed.
    const double d = cmd.desired_heading_rad;
    CHECK(out.intended_velocity.isApprox(1.5 * Eigen::Vector2d(std::cos(d), std::sin(d))));
    CHECK(halt.intended_velocity == Eigen::Vector2d::Zero());
  }
  SECTION("motorboat") {
    const MotorboatSetup setup;
    auto helm = MakeHelm(setup);
    const MotorboatController controller(setup.model, setup.controller);
    const HullState s = At(0, 0, 0.3, 0.8);
    const HelmOutput out = helm->Steer(field, s, wind, 10.0);
    MotorboatState ms;
    ms.heading_rad = 0.3;
    ms.surge_mps = 0.8;
    const MotorboatCommand cmd = controller.Update(field, ms);
    CHECK(out.actuation.thrust_n == cmd.input.thrust_n);
    CHECK(out.actuation.steering_rad == cmd.input.steering_rad);
    CHECK(out.actuation.motor_on);
    const HelmOutput halt = helm->Halt(s);
    CHECK_FALSE(halt.actuation.motor_on);
    CHECK(halt.actuation.thrust_n == 0);
    CHECK(halt.actuation.steering_rad == 0);
    CHECK(halt.desired_heading_rad == 0.3);
    // It intends its desired heading at the speed it asks for once on it: the field's magnitude
    // (3.2) capped at the 1.2 m/s cruise, not the slower speed of the turn it is in.
    CHECK(cmd.desired_speed_mps < 1.2);
    const double d = std::atan2(1.0, 3.0);
    CHECK(out.intended_velocity.isApprox(1.2 * Eigen::Vector2d(std::cos(d), std::sin(d))));
    CHECK(halt.intended_velocity == Eigen::Vector2d::Zero());
  }
}

TEST_CASE("an unattended hull has its motor stopped and its sheet eased out", "[vehicle][vessel]") {
  const Actuation a = UnattendedActuation();
  CHECK_FALSE(a.motor_on);
  CHECK(a.thrust_n == 0);
  CHECK(a.sheet_rad == Approx(kPi / 2));
  CHECK(a.rudder_rad == 0);
}

}  // namespace
}  // namespace vfleet::vehicle

namespace vfleet::vehicle {
namespace {

// What a restarted physics relies on: a hull made at step n from the state a hull reached there
// goes on exactly as that hull does (the gusts included), whatever the step.
TEST_CASE("a hull started at a later time from the state reached there goes on exactly alike", "[vehicle][vessel]") {
  Environment sea = Sea();
  sea.gusts.direction_std_rad = 0.03;
  sea.gusts.seed = 2013;
  const double dt = 0.1;
  Actuation a;
  a.rudder_rad = 0.05;
  a.sheet_rad = 0.6;
  a.thrust_n = 40;
  a.steering_rad = 0.05;
  a.motor_on = true;
  for (VesselKind kind : {VesselKind::kSailboat, VesselKind::kMotorboat}) {
    const BoatSetup setup = DefaultBoatSetup(kind);
    std::unique_ptr<Hull> through = MakeHull(setup, At(0, 0, 0.3, 1.0), sea);
    std::vector<std::unique_ptr<Hull>> restarted;  // one started every 97 steps, and at 2784
    double worst = 0;
    for (int n = 1; n <= 3000; ++n) {
      through->Step(dt, a);
      for (auto& r : restarted) {
        r->Step(dt, a);
        const HullState p = through->state();
        const HullState q = r->state();
        worst = std::max({worst, std::abs(p.x_m - q.x_m), std::abs(p.y_m - q.y_m), std::abs(p.surge_mps - q.surge_mps),
                          std::abs(p.heading_rad - q.heading_rad), std::abs(p.yaw_rate_radps - q.yaw_rate_radps)});
      }
      if (n % 97 == 0 || n == 2784) restarted.push_back(MakeHull(setup, through->state(), sea, static_cast<double>(n) * dt));
    }
    INFO(KindName(kind));
    CHECK(worst < 1e-9);
  }
}

}  // namespace
}  // namespace vfleet::vehicle
