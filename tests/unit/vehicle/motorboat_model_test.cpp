#include "common/vehicle/motorboat_model.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "common/core/angles.hpp"

namespace vfleet::vehicle {
namespace {

MotorboatModel Run(MotorboatModel boat, const MotorboatInput& input, double seconds) {
  for (int k = 0; k < static_cast<int>(std::lround(seconds / 0.1)); ++k) boat.Step(0.1, input);
  return boat;
}

MotorboatState Heading(double heading_rad, double surge_mps = 0.0) {
  MotorboatState s;
  s.heading_rad = heading_rad;
  s.surge_mps = surge_mps;
  return s;
}

}  // namespace

TEST_CASE("full thrust ahead brings the motorboat to its top speed thrust_max / surge_damping",
          "[motorboat]") {
  const MotorboatParams p;
  const MotorboatModel boat =
      Run(MotorboatModel(p, Heading(0.0)), MotorboatInput{p.thrust_max_n, 0.0}, 30.0);
  const double top = p.thrust_max_n / p.surge_damping;  // linear damping only by default
  CHECK(top == Approx(1.543).epsilon(1e-3));            // the documented 1.54 m/s
  CHECK(boat.state().surge_mps == Approx(top).epsilon(1e-6));
  CHECK(SteadySurgeSpeed(p, p.thrust_max_n) == Approx(top));
  CHECK(boat.state().y_m == Approx(0.0).margin(1e-9));  // straight ahead
  CHECK(boat.state().x_m > 40.0);
}

TEST_CASE("with quadratic surge damping the top speed solves d_u u + d_uu u^2 = T", "[motorboat]") {
  MotorboatParams p;
  p.surge_quadratic_damping = 30.0;
  const double a = p.surge_quadratic_damping, b = p.surge_damping, t = p.thrust_max_n;
  const double expected = (-b + std::sqrt(b * b + 4.0 * a * t)) / (2.0 * a);
  const MotorboatModel boat = Run(MotorboatModel(p, Heading(1.0)), MotorboatInput{t, 0.0}, 30.0);
  CHECK(boat.state().surge_mps == Approx(expected).epsilon(1e-6));
  CHECK(SteadySurgeSpeed(p, t) == Approx(expected).epsilon(1e-12));
  CHECK(ThrustForSurge(p, expected) == Approx(t));
}

TEST_CASE("surge follows thrust as a first-order lag with time constant m11 / d_u", "[motorboat]") {
  // Straight ahead the surge equation is linear: u(t) = u_top (1 - exp(-t d_u / m11)).
  const MotorboatParams p;
  const double tau = p.m11_kg / p.surge_damping;
  MotorboatModel boat(p, Heading(0.0));
  boat.Step(tau, MotorboatInput{p.thrust_max_n, 0.0});
  const double top = p.thrust_max_n / p.surge_damping;
  CHECK(boat.state().surge_mps == Approx(top * (1.0 - std::exp(-1.0))).epsilon(1e-6));
}

TEST_CASE("positive steering turns the motorboat counter-clockwise, negative clockwise",
          "[motorboat]") {
  const MotorboatParams p;
  const MotorboatModel start(p, Heading(0.0, 1.0));
  const MotorboatModel left = Run(start, MotorboatInput{80.0, 0.3}, 3.0);
  const MotorboatModel right = Run(start, MotorboatInput{80.0, -0.3}, 3.0);
  CHECK(left.state().yaw_rate_radps > 0.0);
  CHECK(left.state().heading_rad > 0.3);
  CHECK(left.state().y_m > 0.0);  // heading east and turning left: toward the north
  CHECK(right.state().heading_rad == Approx(-left.state().heading_rad));
  CHECK(right.state().y_m == Approx(-left.state().y_m));
}

TEST_CASE("steering without thrust does not turn the motorboat", "[motorboat]") {
  // An outboard steers the thrust, not the water: at rest with the motor idle nothing happens.
  const MotorboatModel boat =
      Run(MotorboatModel(MotorboatParams{}, Heading(0.7)), MotorboatInput{0.0, 0.5}, 5.0);
  CHECK(boat.state().heading_rad == 0.7);
  CHECK(boat.state().x_m == 0.0);
}

TEST_CASE("with the motor stopped the boat coasts to rest as exp(-t d_u / m11)", "[motorboat]") {
  const MotorboatParams p;
  const MotorboatModel boat = Run(MotorboatModel(p, Heading(0.0, 1.5)), MotorboatInput{}, 5.0);
  CHECK(boat.state().surge_mps ==
        Approx(1.5 * std::exp(-5.0 * p.surge_damping / p.m11_kg)).epsilon(1e-6));
  // The distance coasted is the integral, u0 m11 / d_u (1 - exp(-t d_u / m11)).
  const double tau = p.m11_kg / p.surge_damping;
  CHECK(boat.state().x_m == Approx(1.5 * tau * (1.0 - std::exp(-5.0 / tau))).epsilon(1e-6));
}

TEST_CASE("thrust astern drives the motorboat backwards at the astern limit's speed",
          "[motorboat]") {
  const MotorboatParams p;
  const MotorboatModel boat =
      Run(MotorboatModel(p, Heading(0.0)), MotorboatInput{-1000.0, 0.0}, 30.0);
  CHECK(boat.state().surge_mps == Approx(p.thrust_min_n / p.surge_damping).epsilon(1e-6));
  CHECK(boat.state().x_m < -20.0);
}

TEST_CASE("thrust and steering beyond their limits act as the limits", "[motorboat]") {
  const MotorboatParams p;
  const MotorboatModel start(p, Heading(0.2, 0.5));
  const MotorboatModel over = Run(start, MotorboatInput{1e6, 3.0}, 4.0);
  const MotorboatModel at = Run(start, MotorboatInput{p.thrust_max_n, p.steering_limit_rad}, 4.0);
  CHECK(over.state().x_m == at.state().x_m);
  CHECK(over.state().heading_rad == at.state().heading_rad);
}

TEST_CASE("a current carries the motorboat without turning it", "[motorboat]") {
  const Eigen::Vector2d current(0.2, -0.1);
  const MotorboatModel boat =
      Run(MotorboatModel(MotorboatParams{}, Heading(1.0), current), MotorboatInput{}, 10.0);
  CHECK(boat.state().x_m == Approx(2.0));
  CHECK(boat.state().y_m == Approx(-1.0));
  CHECK(boat.state().heading_rad == 1.0);
}

TEST_CASE("motorboat parameters that make no sense are rejected by name", "[motorboat]") {
  MotorboatParams p;
  p.m22_kg = -1.0;
  CHECK_THROWS_WITH(CheckMotorboatParams(p), Catch::Contains("m22_kg"));
  p = MotorboatParams{};
  p.steering_limit_rad = 2.0;
  CHECK_THROWS_WITH(MotorboatModel(p, MotorboatState{}), Catch::Contains("steering_limit_rad"));
}

}  // namespace vfleet::vehicle
