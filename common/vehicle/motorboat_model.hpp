#pragma once
// A small robot motorboat: a 3-DOF (surge, sway, yaw) surface vessel in Fossen's form
// (docs/models.md §2.1), M nu' + C(nu) nu + D(nu) nu = tau, with one steerable thruster
// (an outboard) at the stern: the paper's "motor thrust and angle" (section 3, step 4).
//
// Why this and not the unicycle of §2.3: the inputs are a force and an angle, as on the real
// boat, so speed and turn rate come out of the physics (a turn needs thrust, the hull skids
// sideways in a turn, a stopped motor coasts to rest) instead of being commanded directly.
// The closed-loop tests then check the controller against dynamics it does not invert.
//
// Hull numbers: Fossen's Otter USV (§2.2), 2 m long, 55 kg: added masses X_u' = -0.1 m,
// Y_v' = -1.5 m, N_r' = -1.7 I_z; linear damping from its time constants (T_sway = T_yaw = 1 s)
// and surge damping 24.4 g / U_max; yaw damping N_r (1 + 10 |r|) r. The mass matrix is taken
// diagonal (CG at the origin). As in the Otter model, the added-mass Munk moment in yaw is
// neglected (with linear damping alone it would make this short, beamy hull directionally
// unstable above about 1 m/s). The Otter's two fixed propellers are replaced by ONE steerable
// thruster with the thrust of one Otter propeller (about 120 N ahead, 67 N astern), which gives
// a top speed of 119.7 / 77.56 = 1.54 m/s: a gentle robot boat.
//
// Sign of the steering angle: delta > 0 swings the thrust so that the boat turns
// COUNTER-CLOCKWISE (yaw rate increases), like the math frame. The thrust acts at
// (-thruster_arm_m, 0) in the body frame along (cos delta, -sin delta): yaw moment
// +arm T sin delta, sway force -T sin delta.

#include <Eigen/Core>

#include "common/core/angles.hpp"

namespace vfleet::vehicle {

struct MotorboatParams {
  double m11_kg = 60.5;                   // surge mass incl. added mass: 55 kg (1 + 0.1)
  double m22_kg = 137.5;                  // sway mass incl. added mass: 55 kg (1 + 1.5)
  double m33_kgm2 = 37.125;               // yaw inertia incl. added: 55 (0.25 * 2 m)^2 (1 + 1.7)
  double surge_damping = 77.56;           // N s/m: 24.4 g / 3.086 m/s (Otter's X_u)
  double surge_quadratic_damping = 0.0;   // N s^2/m^2 (the Otter has none)
  double sway_damping = 137.5;            // N s/m: m22 / T_sway
  double sway_quadratic_damping = 0.0;    // N s^2/m^2
  double yaw_damping = 37.125;            // N m s: m33 / T_yaw
  double yaw_quadratic_damping = 371.25;  // N m s^2: 10 * yaw_damping, the Otter's (1 + 10|r|)
  double thruster_arm_m = 1.0;            // thruster behind the centre of gravity
  double thrust_max_n = 119.7;            // ahead
  double thrust_min_n = -66.7;            // astern
  double steering_limit_rad = kPi / 6.0;  // 30 degrees, a typical outboard's swing
  // RK4 step. The fastest time constant is the yaw rate's, m33 / (d_r + 2 d_rr |r|): 1 s going
  // straight, 0.13 s in the tightest turn (r = 0.35 rad/s). 0.05 s is well inside RK4's
  // stability limit for both, and halving it moves a track by millimetres (tests/unit/vehicle).
  double integration_step_s = 0.05;
};

// Throws std::invalid_argument naming the first bad field.
void CheckMotorboatParams(const MotorboatParams& params);

// The steady surge speed that a constant thrust sustains on a straight course: the root of
// d_u u + d_uu u|u| = thrust. At thrust_max_n it is the boat's top speed.
double SteadySurgeSpeed(const MotorboatParams& params, double thrust_n) noexcept;
// The inverse: the thrust that holds `surge_mps` (unclamped).
double ThrustForSurge(const MotorboatParams& params, double surge_mps) noexcept;

struct MotorboatState {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;     // psi, CCW from east
  double surge_mps = 0.0;       // u, body frame forward, through the water
  double sway_mps = 0.0;        // v, body frame to port
  double yaw_rate_radps = 0.0;  // r, CCW positive
};

struct MotorboatInput {
  double thrust_n = 0.0;      // clamped to [thrust_min_n, thrust_max_n]
  double steering_rad = 0.0;  // clamped to +-steering_limit_rad; POSITIVE TURNS COUNTER-CLOCKWISE
};

MotorboatState MotorboatDerivative(const MotorboatParams& p, const MotorboatState& s,
                                   const MotorboatInput& u,
                                   const Eigen::Vector2d& current_mps) noexcept;

// The boat with its own clock in a uniform current (the hydrodynamics act on the velocity
// through the water; the current only carries the boat). Wind on the hull is neglected.
class MotorboatModel {
 public:
  MotorboatModel(MotorboatParams params, MotorboatState initial,
                 Eigen::Vector2d current_mps = Eigen::Vector2d::Zero());

  // Advances by dt_s holding `input`, in ceil(dt / integration_step) equal RK4 steps; the
  // heading is wrapped to (-pi, pi] afterwards.
  void Step(double dt_s, const MotorboatInput& input) noexcept;

  const MotorboatState& state() const noexcept { return state_; }
  double time_s() const noexcept { return time_s_; }
  // The model's clock starts at t_s instead of 0 (a run taken up midway).
  void StartAt(double t_s) noexcept { time_s_ = t_s; }
  const MotorboatParams& params() const noexcept { return params_; }
  const Eigen::Vector2d& current_mps() const noexcept { return current_mps_; }

 private:
  MotorboatParams params_;
  MotorboatState state_;
  Eigen::Vector2d current_mps_;
  double time_s_ = 0.0;
};

}  // namespace vfleet::vehicle
