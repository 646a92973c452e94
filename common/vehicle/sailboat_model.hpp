#pragma once
// Jaulin's 5-state sailboat (docs/models.md §1.1-1.2, variant A, the roblib textbook model):
// state (x, y, theta, v, omega), inputs rudder delta_r and sheet opening delta_s^max.
//
// Deviations from §1.2, each identical to it for v >= 0 (a boat making headway):
//  - forward drag p2 v|v| instead of p2 v^2, and yaw damping p3 omega |v| instead of p3 omega v,
//    so a boat pushed astern (possible for a moment in a tack) is braked instead of accelerated;
//  - a uniform water current c: the equations hold in the water's frame, so the position
//    derivative gains c and the wind felt in that frame (apparent wind, drift) is the true wind
//    minus c. With c = 0 this is §1.1-1.2 exactly.
// The actuators are ideal (no rate limit) and clamped to their physical limits.

#include <Eigen/Core>

#include "common/core/angles.hpp"
#include "common/vehicle/wind.hpp"

namespace vfleet::vehicle {

// Parameters of §1.2, numbered as there (the roblib template's p0..p9 shifted by one); the
// defaults are the template's values, used unchanged by most public ports. SI units.
struct SailboatParams {
  double p1 = 0.1;       // drift coefficient: leeway velocity = p1 * wind velocity
  double p2 = 1.0;       // tangential (forward) friction, kg/m
  double p3 = 6000.0;    // angular friction, kg m
  double p4 = 1000.0;    // sail lift, kg/s
  double p5 = 2000.0;    // rudder lift, kg/s
  double p6 = 1.0;       // lever: mast to the sail's centre of effort, m
  double p7 = 1.0;       // lever along the boom: mast to the sail's centre of effort, m
  double p8 = 2.0;       // lever: rudder to the centre of gravity, m
  double p9 = 300.0;     // mass, kg
  double p10 = 10000.0;  // moment of inertia, kg m^2

  double rudder_limit_rad = kPi / 4.0;  // |delta_r| clamp (the §1.4 ports' delta_r^max)
  double sheet_limit_rad = kPi / 2.0;   // delta_s^max clamp: the boom cannot pass abeam
  // RK4 step. The fastest mode is the yaw rate's, time constant p10 / (p3 v) (about 0.4 s at
  // 4 m/s with the defaults); 0.05 s resolves it with margin, and halving it changes a
  // 10-minute track by far less than a metre (tests/unit/vehicle).
  double integration_step_s = 0.05;
};

// Throws std::invalid_argument naming the first bad field (non-finite, or a mass, inertia,
// limit or step that is not positive).
void CheckSailboatParams(const SailboatParams& params);

struct SailboatState {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;     // theta, CCW from east
  double speed_mps = 0.0;       // v, forward speed through the water
  double yaw_rate_radps = 0.0;  // omega, CCW positive
};

struct SailboatInput {
  double rudder_rad = 0.0;  // delta_r; POSITIVE TURNS CLOCKWISE (omega decreases), §1.2 "Signs"
  double sheet_rad = 0.0;   // delta_s^max in [0, sheet_limit_rad]: how far the sail may swing
};

// §1.1: the wind felt on board, in the boat frame (x forward, y to port).
struct ApparentWind {
  double angle_rad = 0.0;  // psi_ap: direction the apparent wind blows TOWARD, boat frame
  double speed_mps = 0.0;  // a_ap
};

// wind_velocity_mps: the air's velocity relative to the water (world frame).
ApparentWind ComputeApparentWind(const SailboatState& s,
                                 const Eigen::Vector2d& wind_velocity_mps) noexcept;

// §1.2 sheet law: the sail angle delta_s (boat frame, wrapped to (-pi, pi]) that a sheet opening
// allows in this apparent wind. Slack sheet (cos psi_ap + cos delta_s^max < 0): the sail flaps
// in line with the wind, delta_s = pi + psi_ap, and carries no force. Taut: the sail lies on the
// lee side at the limit, delta_s = -sign(sin psi_ap) delta_s^max; dead downwind (sin psi_ap = 0)
// it goes to the negative side, an arbitrary but fixed choice.
double SailAngle(double apparent_angle_rad, double sheet_rad) noexcept;

// Everything §1.2 computes on the way to the derivative; for logging and for tests.
struct SailboatForces {
  ApparentWind apparent;
  double sail_rad = 0.0;        // delta_s
  double sail_force_n = 0.0;    // fs = p4 a_ap sin(delta_s - psi_ap)
  double rudder_force_n = 0.0;  // fr = p5 v sin(delta_r)
  double rudder_rad = 0.0;      // delta_r after clamping
};
SailboatForces ComputeSailboatForces(const SailboatParams& p, const SailboatState& s,
                                     const SailboatInput& u,
                                     const Eigen::Vector2d& wind_velocity_mps) noexcept;

// The state's time derivative (§1.2 with the deviations above). `current_mps` is the water's
// velocity over ground; `wind_velocity_mps` the air's velocity over ground.
SailboatState SailboatDerivative(const SailboatParams& p, const SailboatState& s,
                                 const SailboatInput& u, const Eigen::Vector2d& wind_velocity_mps,
                                 const Eigen::Vector2d& current_mps) noexcept;

// The boat in its environment (wind, current) with its own clock. Deterministic: the same
// construction and the same sequence of Step() calls give bit-identical states.
class SailboatModel {
 public:
  SailboatModel(SailboatParams params, SailboatState initial, WindModel wind = WindModel(),
                Eigen::Vector2d current_mps = Eigen::Vector2d::Zero());

  // Advances by dt_s >= 0 holding `input`, in n = ceil(dt / integration_step) equal RK4 steps.
  // The heading is wrapped to (-pi, pi] afterwards.
  void Step(double dt_s, const SailboatInput& input);

  const SailboatState& state() const noexcept { return state_; }
  double time_s() const noexcept { return time_s_; }
  // The model's clock, and its wind's, start at t_s >= 0 instead of 0 (a run taken up midway).
  void StartAt(double t_s);
  const SailboatParams& params() const noexcept { return params_; }
  // The true wind now (what an ideal anemometer corrected for the boat's motion reads).
  Wind wind() const noexcept { return wind_.At(time_s_); }
  const Eigen::Vector2d& current_mps() const noexcept { return current_mps_; }
  // The forces at the current state for `input`, e.g. to log the sail angle.
  SailboatForces Forces(const SailboatInput& input) const noexcept;

 private:
  SailboatParams params_;
  SailboatState state_;
  WindModel wind_;
  Eigen::Vector2d current_mps_;
  double time_s_ = 0.0;
};

}  // namespace vfleet::vehicle
