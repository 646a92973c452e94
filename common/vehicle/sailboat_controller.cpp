#include "common/vehicle/sailboat_controller.hpp"

#include <cmath>

namespace vfleet::vehicle {
namespace {

// The field's projection puts vectors exactly on the cone's edges; rounding in the rotations
// of the tree can land them a hair inside or outside. One degree is far above that and far below
// any meaningful reach.
constexpr double kEdgeSlackRad = kPi / 180.0;
constexpr double kSettledRad = 10.0 * kPi / 180.0;

}  // namespace

double RudderLaw(double heading_rad, double desired_heading_rad, double rudder_max_rad) noexcept {
  const double error = heading_rad - desired_heading_rad;
  if (std::cos(error) >= 0.0) return rudder_max_rad * std::sin(error);
  return std::sin(error) >= 0.0 ? rudder_max_rad : -rudder_max_rad;
}

double SheetLaw(const Wind& wind, double desired_heading_rad) noexcept {
  return (kPi / 4.0) * (std::cos(TowardRad(wind) - desired_heading_rad) + 1.0);
}

SailboatController::SailboatController(SailboatControllerParams params) : params_(params) {}

double SailboatController::HoldTack(double desired_rad, double heading_rad, const Wind& wind,
                                    double t_s) noexcept {
  // A tack ends, and the new leg starts, when the heading is out of the no-go cone on the new
  // tack's side, or within kSettledRad of its edge (close-hauled or any freer course: the
  // field may have asked for a reach meanwhile).
  if (tack_in_progress_ &&
      tack_ * WrapPi(heading_rad - wind.from_rad) >= params_.no_go_half_angle_rad - kSettledRad) {
    tack_in_progress_ = false;
    leg_start_s_ = t_s;
  }
  const double off_wind = WrapPi(desired_rad - wind.from_rad);
  // Dead upwind belongs to the CCW side, as in the field's `project`.
  const int side = off_wind >= 0.0 ? +1 : -1;
  const bool close_hauled = std::abs(off_wind) <= params_.no_go_half_angle_rad + kEdgeSlackRad;
  if (!close_hauled || tack_ == 0 || side == tack_) {
    tack_ = side;
    return desired_rad;
  }
  if (!tack_in_progress_ && t_s - leg_start_s_ >= params_.min_leg_s) {
    tack_ = side;
    tack_in_progress_ = true;
    return desired_rad;
  }
  return WrapPi(wind.from_rad + tack_ * params_.no_go_half_angle_rad);
}

SailboatCommand SailboatController::Update(const Eigen::Vector2d& field_vector,
                                           const SailboatState& state, const Wind& wind,
                                           double t_s) noexcept {
  const bool has_direction = field_vector.allFinite() && field_vector.squaredNorm() > 0.0;
  const double wanted =
      has_direction ? std::atan2(field_vector.y(), field_vector.x()) : state.heading_rad;
  SailboatCommand cmd;
  cmd.desired_heading_rad = HoldTack(wanted, state.heading_rad, wind, t_s);
  cmd.input.rudder_rad =
      RudderLaw(state.heading_rad, cmd.desired_heading_rad, params_.rudder_max_rad);
  cmd.input.sheet_rad = SheetLaw(wind, cmd.desired_heading_rad);
  return cmd;
}

}  // namespace vfleet::vehicle
