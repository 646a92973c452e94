#include "common/vehicle/sailboat_model.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "common/core/angles.hpp"
#include "common/vehicle/sailboat_controller.hpp"

namespace vfleet::vehicle {
namespace {

const Wind kNorthWind{DegToRad(90.0), 2.0};  // blows from the north, toward the south

SailboatState Moving(double heading_rad, double speed_mps) {
  SailboatState s;
  s.heading_rad = heading_rad;
  s.speed_mps = speed_mps;
  return s;
}

// Runs `seconds` holding a constant input, in 0.1 s control periods.
SailboatModel Run(SailboatModel boat, const SailboatInput& input, double seconds) {
  for (int k = 0; k < static_cast<int>(std::lround(seconds / 0.1)); ++k) boat.Step(0.1, input);
  return boat;
}

}  // namespace

TEST_CASE("apparent wind of a boat at rest is the true wind seen from the boat", "[sailboat]") {
  // Heading east with the wind from the north: the wind blows toward the boat's right (-y).
  const ApparentWind ap = ComputeApparentWind(Moving(0.0, 0.0), WindVelocity(kNorthWind));
  CHECK(ap.angle_rad == Approx(-kPi / 2.0));
  CHECK(ap.speed_mps == Approx(2.0));
}

TEST_CASE("apparent wind of a boat sailing into the wind adds both speeds", "[sailboat]") {
  const ApparentWind ap = ComputeApparentWind(Moving(kPi / 2.0, 1.5), WindVelocity(kNorthWind));
  CHECK(std::abs(WrapPi(ap.angle_rad - kPi)) < 1e-12);  // from dead ahead, blowing aft
  CHECK(ap.speed_mps == Approx(3.5));
}

TEST_CASE("sheet law lets the sail flap head to wind: delta_s = pi + psi_ap, no sail force",
          "[sailboat]") {
  const SailboatParams p;
  for (double off_deg : {0.0, 10.0, -20.0}) {
    const SailboatState s = Moving(DegToRad(90.0 + off_deg), 1.0);
    const SailboatInput u{0.0, DegToRad(30.0)};
    const SailboatForces f = ComputeSailboatForces(p, s, u, WindVelocity(kNorthWind));
    // cos(psi_ap) + cos(30 deg) < 0 this close to the wind: the sheet is slack.
    REQUIRE(std::cos(f.apparent.angle_rad) + std::cos(u.sheet_rad) < 0.0);
    CHECK(std::abs(WrapPi(f.sail_rad - (kPi + f.apparent.angle_rad))) < 1e-12);
    CHECK(std::abs(f.sail_force_n) < 1e-9);
  }
}

TEST_CASE("a taut sail on a beam reach drives the boat forward from either side", "[sailboat]") {
  const SailboatParams p;
  for (double heading : {0.0, kPi}) {  // wind on the left, then on the right
    const SailboatState s = Moving(heading, 0.5);
    const SailboatForces f =
        ComputeSailboatForces(p, s, SailboatInput{0.0, kPi / 4.0}, WindVelocity(kNorthWind));
    CHECK(std::abs(f.sail_rad) == Approx(kPi / 4.0));
    CHECK(f.sail_rad * std::sin(f.apparent.angle_rad) < 0.0);  // -sign(sin psi_ap) delta_s^max
    const SailboatState d = SailboatDerivative(p, s, SailboatInput{0.0, kPi / 4.0},
                                               WindVelocity(kNorthWind), Eigen::Vector2d::Zero());
    CHECK(d.speed_mps > 0.0);
  }
}

TEST_CASE("a positive rudder turns the sailboat clockwise, a negative one counter-clockwise",
          "[sailboat]") {
  const SailboatModel start(SailboatParams{}, Moving(0.0, 2.0));
  const SailboatModel right = Run(start, SailboatInput{0.3, 0.0}, 5.0);
  const SailboatModel left = Run(start, SailboatInput{-0.3, 0.0}, 5.0);
  CHECK(right.state().heading_rad < -0.2);
  CHECK(right.state().yaw_rate_radps < 0.0);
  CHECK(right.state().y_m < 0.0);  // heading east, turning right: toward the south
  CHECK(left.state().heading_rad > 0.2);
  CHECK(left.state().heading_rad == Approx(-right.state().heading_rad));
}

TEST_CASE("constant rudder gives the steady yaw rate -(p8 p5 / p3) sin(dr) cos(dr)", "[sailboat]") {
  // Setting omega' = 0 in §1.2 with no wind: p8 p5 v sin dr cos dr = -p3 omega v, for any v > 0.
  // A small angle, because the rudder also brakes (p5 v sin^2 dr): the boat must keep moving.
  const SailboatParams p;
  const double dr = 0.05;
  const SailboatModel boat = Run(SailboatModel(p, Moving(0.0, 2.0)), SailboatInput{dr, 0.0}, 10.0);
  REQUIRE(boat.state().speed_mps > 1.0);
  const double expected = -(p.p8 * p.p5 / p.p3) * std::sin(dr) * std::cos(dr);
  CHECK(boat.state().yaw_rate_radps == Approx(expected).epsilon(1e-3));
}

TEST_CASE("with no wind a sailboat slows to rest as v0 / (1 + p2 v0 t / p9)", "[sailboat]") {
  // §1.2 with a = 0 and a centred rudder: v' = -p2 v^2 / p9, solved in closed form.
  const SailboatParams p;
  const double v0 = 2.0;
  SailboatModel boat(p, Moving(0.3, v0));
  double previous = v0;
  for (int minute = 1; minute <= 60; ++minute) {
    boat = Run(boat, SailboatInput{0.0, 0.5}, 60.0);
    const double t = 60.0 * minute;
    CHECK(boat.state().speed_mps == Approx(v0 / (1.0 + p.p2 * v0 * t / p.p9)).epsilon(1e-6));
    CHECK(boat.state().speed_mps < previous);
    previous = boat.state().speed_mps;
  }
  CHECK(previous < 0.1);
  CHECK(boat.state().heading_rad == Approx(0.3));  // nothing turned it
}

TEST_CASE("on a beam reach the sailboat settles at the speed where sail drive balances drag",
          "[sailboat]") {
  // The expected speed comes from §1.2 solved by hand: heading 0, wind a from the north, sheet
  // pi/4 (§1.4 step 12 on a beam reach), rudder 0. Then psi_ap = atan2(-a, -v), the sail sits at
  // +pi/4, and v' = 0 reads p4 a_ap sin(pi/4 - psi_ap) sin(pi/4) = p2 v^2; bisection finds v.
  const SailboatParams p;
  const double a = kNorthWind.speed_mps;
  const auto balance = [&](double v) {
    const double psi_ap = std::atan2(-a, -v);
    return p.p4 * std::hypot(a, v) * std::sin(kPi / 4.0 - psi_ap) * std::sin(kPi / 4.0) -
           p.p2 * v * v;
  };
  double lo = 0.1, hi = 10.0;
  REQUIRE(balance(lo) > 0.0);
  REQUIRE(balance(hi) < 0.0);
  for (int i = 0; i < 100; ++i) (balance(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
  const double expected = 0.5 * (lo + hi);

  // The controller holds the heading at 0 (the sail's torque would turn the boat otherwise).
  SailboatModel boat(p, Moving(0.0, 0.0), WindModel(kNorthWind));
  SailboatController controller;
  double speed_at_120s = 0.0;
  for (int k = 0; k < 1800; ++k) {
    const SailboatCommand cmd =
        controller.Update(Eigen::Vector2d(1.0, 0.0), boat.state(), boat.wind(), boat.time_s());
    boat.Step(0.1, cmd.input);
    if (k == 1199) speed_at_120s = boat.state().speed_mps;
  }
  CHECK(std::abs(boat.state().heading_rad) < DegToRad(0.1));
  CHECK(boat.state().speed_mps == Approx(expected).epsilon(0.005));
  CHECK(std::abs(boat.state().speed_mps - speed_at_120s) < 1e-3);  // steady
}

TEST_CASE("leeway drift is p1 times the wind and a current carries the boat", "[sailboat]") {
  // A closed sheet (delta_s = 0) at rest: no drive, no turning moment (p6 = p7), so the boat only
  // drifts. In the water's frame the wind is W - c; over ground the boat moves at c + p1 (W - c).
  const SailboatParams p;
  const Eigen::Vector2d current(0.3, 0.1);
  SailboatModel boat(p, Moving(0.0, 0.0), WindModel(kNorthWind), current);
  boat = Run(boat, SailboatInput{0.0, 0.0}, 10.0);
  const Eigen::Vector2d expected = 10.0 * (current + p.p1 * (WindVelocity(kNorthWind) - current));
  CHECK(boat.state().x_m == Approx(expected.x()));
  CHECK(boat.state().y_m == Approx(expected.y()));
  CHECK(boat.state().speed_mps == Approx(0.0).margin(1e-12));
}

TEST_CASE("one long sailboat step equals the same time in short steps", "[sailboat]") {
  const SailboatModel start(SailboatParams{}, Moving(0.5, 1.0), WindModel(kNorthWind));
  SailboatModel once = start;
  SailboatModel many = start;
  const SailboatInput u{0.1, 0.6};
  once.Step(2.0, u);
  for (int i = 0; i < 40; ++i) many.Step(0.05, u);
  CHECK(once.state().x_m == Approx(many.state().x_m).epsilon(1e-12));
  CHECK(once.state().y_m == Approx(many.state().y_m).epsilon(1e-12));
  CHECK(once.state().heading_rad == Approx(many.state().heading_rad).epsilon(1e-12));
  CHECK(once.time_s() == Approx(2.0));
}

TEST_CASE("sailboat parameters that make no sense are rejected by name", "[sailboat]") {
  SailboatParams p;
  p.p9 = 0.0;
  CHECK_THROWS_WITH(CheckSailboatParams(p), Catch::Contains("p9"));
  p = SailboatParams{};
  p.integration_step_s = -0.1;
  CHECK_THROWS_WITH(SailboatModel(p, SailboatState{}), Catch::Contains("integration_step_s"));
}

}  // namespace vfleet::vehicle
