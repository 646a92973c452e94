#include "common/vehicle/motorboat_controller.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "common/core/angles.hpp"
#include "common/vehicle/motorboat_model.hpp"

namespace vfleet::vehicle {
namespace {

Eigen::Vector2d Toward(double deg, double magnitude = 1.0) {
  return magnitude * Eigen::Vector2d(std::cos(DegToRad(deg)), std::sin(DegToRad(deg)));
}

MotorboatState At(double heading_deg, double surge_mps = 1.0) {
  MotorboatState s;
  s.heading_rad = DegToRad(heading_deg);
  s.surge_mps = surge_mps;
  return s;
}

}  // namespace

TEST_CASE("motorboat steering is positive (counter-clockwise) for a set-point to the left",
          "[motorboat][controller]") {
  const MotorboatController controller{MotorboatParams{}};
  CHECK(controller.Update(Toward(10.0), At(0.0)).input.steering_rad > 0.0);
  CHECK(controller.Update(Toward(-10.0), At(0.0)).input.steering_rad < 0.0);
  // Across the +-pi seam the short way: from 170 deg to -170 deg is 20 deg to the left.
  CHECK(controller.Update(Toward(-170.0), At(170.0)).input.steering_rad > 0.0);
}

TEST_CASE("motorboat steering is proportional to the heading error, then saturates",
          "[motorboat][controller]") {
  const MotorboatParams boat;
  const MotorboatController controller{boat};
  const double gain = controller.params().heading_gain;
  CHECK(controller.Update(Toward(5.0), At(0.0)).input.steering_rad == Approx(gain * DegToRad(5.0)));
  CHECK(controller.Update(Toward(90.0), At(0.0)).input.steering_rad == boat.steering_limit_rad);
  CHECK(controller.Update(Toward(-150.0), At(0.0)).input.steering_rad == -boat.steering_limit_rad);
}

TEST_CASE("motorboat speed follows the field's magnitude up to the cruise speed",
          "[motorboat][controller]") {
  const MotorboatController controller{MotorboatParams{}};
  const MotorboatControllerParams& p = controller.params();
  CHECK(controller.Update(Toward(0.0, 0.5), At(0.0)).desired_speed_mps ==
        Approx(0.5 * p.speed_per_unit));
  CHECK(controller.Update(Toward(0.0, 15.0), At(0.0)).desired_speed_mps == p.cruise_speed_mps);
  // Turning hard it slows down, but keeps enough thrust to steer.
  const MotorboatCommand turning = controller.Update(Toward(120.0, 15.0), At(0.0));
  CHECK(turning.desired_speed_mps == Approx(p.turning_speed_fraction * p.cruise_speed_mps));
  CHECK(turning.input.thrust_n > 0.0);
}

TEST_CASE("motorboat thrust holds the desired speed in the model", "[motorboat][controller]") {
  const MotorboatParams boat;
  const MotorboatController controller{boat};
  MotorboatModel model(boat, At(0.0, 0.0));
  for (int k = 0; k < 300; ++k)
    model.Step(0.1, controller.Update(Toward(0.0, 0.8), model.state()).input);
  CHECK(model.state().surge_mps == Approx(0.8).epsilon(1e-3));
}

TEST_CASE("the controlled motorboat reaches its cruise speed and steers onto the set-point",
          "[motorboat][controller]") {
  const MotorboatParams boat;
  const MotorboatController controller{boat};
  for (double start_deg : {0.0, 90.0, -135.0, 179.0}) {
    MotorboatModel model(boat, At(start_deg, 0.0));
    for (int k = 0; k < 600; ++k)
      model.Step(0.1, controller.Update(Toward(-20.0, 10.0), model.state()).input);
    INFO("start " << start_deg << " deg");
    CHECK(std::abs(WrapPi(model.state().heading_rad - DegToRad(-20.0))) < DegToRad(0.5));
    CHECK(model.state().surge_mps == Approx(controller.params().cruise_speed_mps).epsilon(1e-3));
  }
}

TEST_CASE("motor stop: zero thrust and centred steering, and the boat coasts to rest",
          "[motorboat][controller]") {
  const MotorboatParams boat;
  MotorboatController controller{boat};
  controller.Stop();
  REQUIRE(controller.stopped());
  const MotorboatCommand cmd = controller.Update(Toward(45.0, 10.0), At(0.0, 1.2));
  CHECK(cmd.input.thrust_n == 0.0);
  CHECK(cmd.input.steering_rad == 0.0);
  MotorboatModel model(boat, At(0.0, 1.2));
  for (int k = 0; k < 300; ++k)
    model.Step(0.1, controller.Update(Toward(45.0, 10.0), model.state()).input);
  CHECK(model.state().surge_mps < 1e-6);
  controller.Start();
  CHECK(controller.Update(Toward(45.0, 10.0), model.state()).input.thrust_n > 0.0);
}

TEST_CASE("a zero field vector asks the motorboat for no speed and the current heading",
          "[motorboat][controller]") {
  const MotorboatController controller{MotorboatParams{}};
  const MotorboatCommand cmd = controller.Update(Eigen::Vector2d::Zero(), At(33.0, 0.0));
  CHECK(cmd.desired_speed_mps == 0.0);
  CHECK(cmd.desired_heading_rad == Approx(DegToRad(33.0)));
  CHECK(cmd.input.thrust_n == 0.0);
  CHECK(cmd.input.steering_rad == 0.0);
}

}  // namespace vfleet::vehicle
