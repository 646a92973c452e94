#include "common/vehicle/sailboat_controller.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "common/core/angles.hpp"
#include "common/vehicle/sailboat_model.hpp"

namespace vfleet::vehicle {
namespace {

const Wind kNorthWind{DegToRad(90.0), 2.0};

Eigen::Vector2d Toward(double deg) { return {std::cos(DegToRad(deg)), std::sin(DegToRad(deg))}; }

SailboatState At(double heading_deg) {
  SailboatState s;
  s.heading_rad = DegToRad(heading_deg);
  s.speed_mps = 2.0;
  return s;
}

}  // namespace

TEST_CASE("rudder law: proportional to sin(theta - theta_bar), positive when left of the set-point",
          "[sailboat][controller]") {
  const double max = kPi / 4.0;
  // Heading 20 deg CCW of the set-point: turn clockwise, which is positive rudder here.
  CHECK(RudderLaw(DegToRad(30.0), DegToRad(10.0), max) == Approx(max * std::sin(DegToRad(20.0))));
  CHECK(RudderLaw(DegToRad(-10.0), DegToRad(10.0), max) == Approx(-max * std::sin(DegToRad(20.0))));
  CHECK(RudderLaw(1.0, 1.0, max) == 0.0);
}

TEST_CASE("rudder law: full rudder the short way round beyond 90 degrees of error",
          "[sailboat][controller]") {
  const double max = kPi / 4.0;
  CHECK(RudderLaw(DegToRad(120.0), 0.0, max) == max);
  CHECK(RudderLaw(DegToRad(-120.0), 0.0, max) == -max);
  // Across the +-pi seam: a set-point of -170 deg is 20 deg CCW of a heading of 170 deg, so the
  // boat must turn CCW, which is negative rudder.
  CHECK(RudderLaw(DegToRad(170.0), DegToRad(-170.0), max) ==
        Approx(-max * std::sin(DegToRad(20.0))));
}

TEST_CASE("sheet law: closed head to wind, pi/4 on a beam reach, pi/2 running",
          "[sailboat][controller]") {
  CHECK(SheetLaw(kNorthWind, DegToRad(90.0)) == Approx(0.0).margin(1e-12));
  CHECK(SheetLaw(kNorthWind, 0.0) == Approx(kPi / 4.0));
  CHECK(SheetLaw(kNorthWind, kPi) == Approx(kPi / 4.0));
  CHECK(SheetLaw(kNorthWind, DegToRad(-90.0)) == Approx(kPi / 2.0));
}

TEST_CASE("the sailboat controller steers to the field vector's direction",
          "[sailboat][controller]") {
  SailboatController controller;
  const SailboatCommand cmd = controller.Update(Toward(-30.0) * 7.0, At(0.0), kNorthWind, 0.0);
  CHECK(cmd.desired_heading_rad == Approx(DegToRad(-30.0)));
  CHECK(cmd.input.rudder_rad > 0.0);  // the set-point is clockwise of the heading
  CHECK(cmd.input.sheet_rad == Approx(SheetLaw(kNorthWind, DegToRad(-30.0))));
}

TEST_CASE("a zero field vector makes the sailboat hold its heading", "[sailboat][controller]") {
  SailboatController controller;
  const SailboatCommand cmd = controller.Update(Eigen::Vector2d::Zero(), At(25.0), kNorthWind, 0.0);
  CHECK(cmd.desired_heading_rad == Approx(DegToRad(25.0)));
  CHECK(cmd.input.rudder_rad == Approx(0.0).margin(1e-15));
}

TEST_CASE("the controlled sailboat turns onto its set-point from either side",
          "[sailboat][controller]") {
  // Signs end to end: rudder law + model. A wrong sign anywhere would turn it away.
  for (double start_deg : {60.0, -60.0, 170.0}) {
    SailboatState s = At(start_deg);
    SailboatModel boat(SailboatParams{}, s, WindModel(kNorthWind));
    SailboatController controller;
    for (int k = 0; k < 600; ++k) {
      const SailboatCommand cmd =
          controller.Update(Toward(0.0), boat.state(), boat.wind(), boat.time_s());
      boat.Step(0.1, cmd.input);
    }
    INFO("start " << start_deg << " deg");
    CHECK(std::abs(boat.state().heading_rad) < DegToRad(1.0));
  }
}

TEST_CASE("tack hysteresis: a second tack waits until the leg has lasted min_leg_s",
          "[sailboat][controller]") {
  SailboatControllerParams params;
  params.min_leg_s = 30.0;
  SailboatController controller(params);
  const Eigen::Vector2d ccw_edge = Toward(90.0 + 45.0);  // close-hauled, wind on one side
  const Eigen::Vector2d cw_edge = Toward(90.0 - 45.0);   // close-hauled on the other tack

  // First request: taken at once.
  CHECK(controller.Update(ccw_edge, At(0.0), kNorthWind, 0.0).desired_heading_rad ==
        Approx(DegToRad(135.0)));
  // A tack request right away: also taken (no leg has been sailed yet, nothing to protect).
  CHECK(controller.Update(cw_edge, At(135.0), kNorthWind, 1.0).desired_heading_rad ==
        Approx(DegToRad(45.0)));
  // The tack settles at t = 10 s; the field flips back at once (the boat crossed the line
  // where the field changes tack): the controller keeps the new tack for 30 s from then.
  CHECK(controller.Update(cw_edge, At(45.0), kNorthWind, 10.0).desired_heading_rad ==
        Approx(DegToRad(45.0)));
  for (double t : {11.0, 25.0, 39.9}) {
    INFO("t = " << t);
    CHECK(controller.Update(ccw_edge, At(45.0), kNorthWind, t).desired_heading_rad ==
          Approx(DegToRad(45.0)));
    CHECK(controller.tack() == -1);
  }
  CHECK(controller.Update(ccw_edge, At(45.0), kNorthWind, 40.0).desired_heading_rad ==
        Approx(DegToRad(135.0)));
  CHECK(controller.tack() == +1);
}

TEST_CASE("tack hysteresis never delays a set-point off the no-go cone", "[sailboat][controller]") {
  SailboatController controller;
  controller.Update(Toward(135.0), At(135.0), kNorthWind, 0.0);
  controller.Update(Toward(45.0), At(100.0), kNorthWind, 1.0);  // tacking
  // Mid-tack the field asks for a reach on the first side: followed at once.
  CHECK(controller.Update(Toward(170.0), At(60.0), kNorthWind, 2.0).desired_heading_rad ==
        Approx(DegToRad(170.0)));
  // ... and a run on the other.
  CHECK(controller.Update(Toward(-60.0), At(160.0), kNorthWind, 3.0).desired_heading_rad ==
        Approx(DegToRad(-60.0)));
}

TEST_CASE("with min_leg_s = 0 the controller follows every tack once the last one settled",
          "[sailboat][controller]") {
  SailboatControllerParams params;
  params.min_leg_s = 0.0;
  SailboatController controller(params);
  controller.Update(Toward(135.0), At(135.0), kNorthWind, 0.0);
  CHECK(controller.Update(Toward(45.0), At(135.0), kNorthWind, 0.1).desired_heading_rad ==
        Approx(DegToRad(45.0)));
  CHECK(controller.Update(Toward(135.0), At(45.0), kNorthWind, 0.2).desired_heading_rad ==
        Approx(DegToRad(135.0)));
}

}  // namespace vfleet::vehicle
