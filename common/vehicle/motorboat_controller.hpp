#pragma once
// The motorboat's low-level controller: the paper's section 3, step 4 for the motorboat, "the
// motor thrust and angle" from the field vector. Steering: proportional to the heading error,
// with yaw-rate damping, saturated. Speed: proportional to the field's magnitude (so a field
// that fades to zero at a goal brings the boat to rest there), capped at a cruise speed and
// reduced while the heading error is large, so the boat turns tight instead of swinging wide.
// Thrust: the nominal model's steady thrust for that speed plus a proportional correction,
// never less than what sustains the turning speed (an outboard steers only with thrust on, and
// reversed thrust would reverse its steering): the boat slows by coasting.

#include <Eigen/Core>

#include "common/vehicle/motorboat_model.hpp"

namespace vfleet::vehicle {

struct MotorboatControllerParams {
  double heading_gain = 2.0;      // steering rad per rad of heading error
  double yaw_rate_gain = 0.3;     // steering rad per rad/s of yaw rate (damping)
  double speed_per_unit = 1.0;    // desired m/s per unit of field magnitude
  double cruise_speed_mps = 1.2;  // cap, below the default boat's 1.54 m/s top speed
  // Fraction of the speed kept when the heading error is 90 degrees or more; in between it
  // goes as cos(error). Not zero: an outboard steers only with thrust on.
  double turning_speed_fraction = 0.3;
  double speed_gain_n_per_mps = 150.0;  // thrust N per m/s of surge error
};

struct MotorboatCommand {
  MotorboatInput input;
  double desired_heading_rad = 0.0;
  double desired_speed_mps = 0.0;
  double cruise_speed_mps = 0.0;  // what desired_speed_mps becomes once on the desired heading
};

class MotorboatController {
 public:
  // `boat` is the controller's nominal model: its limits and the thrust-speed curve.
  explicit MotorboatController(MotorboatParams boat, MotorboatControllerParams params = {});

  // One control tick. A zero (or non-finite) field vector asks for no speed and holds heading.
  MotorboatCommand Update(const Eigen::Vector2d& field_vector,
                          const MotorboatState& state) const noexcept;

  // Motor stop: while stopped, Update() returns zero thrust and centred steering (the boat
  // coasts to rest), e.g. once a mission is over so that the boat can be picked up.
  void Stop() noexcept { stopped_ = true; }
  void Start() noexcept { stopped_ = false; }
  bool stopped() const noexcept { return stopped_; }

  const MotorboatControllerParams& params() const noexcept { return params_; }

 private:
  MotorboatParams boat_;
  MotorboatControllerParams params_;
  bool stopped_ = false;
};

}  // namespace vfleet::vehicle
