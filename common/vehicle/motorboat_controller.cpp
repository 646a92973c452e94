#include "common/vehicle/motorboat_controller.hpp"

#include <algorithm>
#include <cmath>

#include "common/core/angles.hpp"

namespace vfleet::vehicle {

MotorboatController::MotorboatController(MotorboatParams boat, MotorboatControllerParams params)
    : boat_(boat), params_(params) {
  CheckMotorboatParams(boat_);
}

MotorboatCommand MotorboatController::Update(const Eigen::Vector2d& field_vector,
                                             const MotorboatState& state) const noexcept {
  MotorboatCommand cmd;
  cmd.desired_heading_rad = state.heading_rad;
  if (stopped_) return cmd;

  const bool has_direction = field_vector.allFinite() && field_vector.squaredNorm() > 0.0;
  if (has_direction) cmd.desired_heading_rad = std::atan2(field_vector.y(), field_vector.x());
  const double error = WrapPi(cmd.desired_heading_rad - state.heading_rad);

  // Positive steering turns counter-clockwise, the direction of a positive error.
  cmd.input.steering_rad =
      std::clamp(params_.heading_gain * error - params_.yaw_rate_gain * state.yaw_rate_radps,
                 -boat_.steering_limit_rad, boat_.steering_limit_rad);

  const double magnitude = has_direction ? field_vector.norm() : 0.0;
  const double cruise = std::min(params_.speed_per_unit * magnitude, params_.cruise_speed_mps);
  const double turning = std::max(std::cos(error), params_.turning_speed_fraction);
  cmd.desired_speed_mps = cruise * turning;
  cmd.cruise_speed_mps = cruise;

  const double thrust = ThrustForSurge(boat_, cmd.desired_speed_mps) +
                        params_.speed_gain_n_per_mps * (cmd.desired_speed_mps - state.surge_mps);
  // Never below what sustains the turning speed: an outboard steers only with thrust, and
  // reversed thrust would reverse its steering. Above that it slows by coasting.
  const double floor = ThrustForSurge(boat_, cruise * params_.turning_speed_fraction);
  cmd.input.thrust_n = std::clamp(thrust, std::min(floor, boat_.thrust_max_n), boat_.thrust_max_n);
  return cmd;
}

}  // namespace vfleet::vehicle
