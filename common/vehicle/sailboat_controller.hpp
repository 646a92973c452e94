#pragma once
// The sailboat's low-level controller: the paper's section 3, step 4 ("the low-level controller
// sets the maximum sail angle and the rudder angle proportionally to the heading error"), with
// the rudder and sheet laws of Jaulin & Le Bars' line follower (docs/models.md §1.4,
// steps 10-12). The desired heading is the field vector's direction: the field, not this
// controller, keeps it out of the no-go zone (the `project` operation).
//
// One addition, tack hysteresis. A memoryless field that steers a sailboat upwind must switch
// tacks on some curve, and on both tacks it heads for that curve (or it would never tack), so
// the boat would tack again as soon as a tack is done and spend its time head to wind (in
// simulation: 45 tacks in 10 minutes and no progress at all). §1.4 step 2's tack variable q
// prevents this for a line; here, without a line, the hysteresis is in time: once a tack has
// settled (heading within 10 degrees of the new close-hauled course), the boat sails that leg
// for at least `min_leg_s` before it tacks again, staying close-hauled on its tack meanwhile.
// A tack the field asks for after a longer leg (a circle's upwind arc) is obeyed at once, and
// set-points off the no-go cone are always followed at once, so reaching and running are
// unaffected. A tack is a switch from close-hauled on one side of the wind to close-hauled on
// the other; "close-hauled" means a set-point within no_go_half_angle_rad (+1 degree) of the
// wind's from-direction, which is where the field's `project` puts its vectors.

#include <limits>

#include <Eigen/Core>

#include "common/core/angles.hpp"
#include "common/vehicle/sailboat_model.hpp"
#include "common/vehicle/wind.hpp"

namespace vfleet::vehicle {

struct SailboatControllerParams {
  double rudder_max_rad = kPi / 4.0;  // delta_r^max of §1.4 (the ports' value)
  // Half angle of the no-go cone the field projects onto (the tree's `project` half_angle_deg);
  // a set-point within this (plus 1 degree of slack) of the wind's from-direction counts as a
  // close-hauled request for the tack hysteresis.
  double no_go_half_angle_rad = kPi / 4.0;
  // Shortest leg between two tacks; 0 tacks whenever the field asks, once the last tack has
  // settled. A tack takes the default boat about 10 s, so 30 s legs keep it tacking about a
  // fifth of the time on a long beat; longer legs tack less but stray farther from the direct
  // course.
  double min_leg_s = 30.0;
};

struct SailboatCommand {
  SailboatInput input;               // rudder and sheet opening for the model
  double desired_heading_rad = 0.0;  // the heading the rudder law steered to
};

// §1.4 steps 10-11: proportional to sin(theta - theta_bar) while the error is under 90 degrees,
// full rudder beyond (so the boat never turns the long way round). Positive rudder turns
// clockwise, so a boat left (CCW) of its set-point gets positive rudder.
double RudderLaw(double heading_rad, double desired_heading_rad, double rudder_max_rad) noexcept;

// §1.4 step 12: delta_s^max = (pi/4) (cos(psi - theta_bar) + 1), psi the direction the wind
// blows toward: sheet closed (0) head to wind, opened to pi/2 running before it.
double SheetLaw(const Wind& wind, double desired_heading_rad) noexcept;

class SailboatController {
 public:
  explicit SailboatController(SailboatControllerParams params = {});

  // One control tick: field vector at the boat, the boat's state, the measured true wind and
  // the time (for the tack interval). A zero field vector holds the current heading.
  SailboatCommand Update(const Eigen::Vector2d& field_vector, const SailboatState& state,
                         const Wind& wind, double t_s) noexcept;

  const SailboatControllerParams& params() const noexcept { return params_; }
  // The tack the boat is holding: +1 with the wind on the side that puts the boat CCW of the
  // wind's from-direction, -1 the other, 0 before the first close-hauled request.
  int tack() const noexcept { return tack_; }

 private:
  double HoldTack(double desired_rad, double heading_rad, const Wind& wind, double t_s) noexcept;

  SailboatControllerParams params_;
  int tack_ = 0;
  bool tack_in_progress_ = false;
  // When the current leg began (the last tack settled); before any tack, minus infinity, so
  // the first tack may come at once.
  double leg_start_s_ = -std::numeric_limits<double>::infinity();
};

}  // namespace vfleet::vehicle
