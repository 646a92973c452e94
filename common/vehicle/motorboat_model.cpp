#include "common/vehicle/motorboat_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/core/angles.hpp"
#include "common/vehicle/rk4.hpp"

namespace vfleet::vehicle {
namespace {

void Require(bool ok, const char* name, const char* rule) {
  if (!ok) throw std::invalid_argument(std::string("MotorboatParams.") + name + " " + rule);
}
bool Positive(double v) { return std::isfinite(v) && v > 0.0; }
bool NonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

using Vec6 = Eigen::Matrix<double, 6, 1>;

Vec6 Pack(const MotorboatState& s) {
  Vec6 v;
  v << s.x_m, s.y_m, s.heading_rad, s.surge_mps, s.sway_mps, s.yaw_rate_radps;
  return v;
}
MotorboatState Unpack(const Vec6& v) { return {v[0], v[1], v[2], v[3], v[4], v[5]}; }

}  // namespace

void CheckMotorboatParams(const MotorboatParams& p) {
  Require(Positive(p.m11_kg), "m11_kg", "must be finite and > 0");
  Require(Positive(p.m22_kg), "m22_kg", "must be finite and > 0");
  Require(Positive(p.m33_kgm2), "m33_kgm2", "must be finite and > 0");
  Require(Positive(p.surge_damping), "surge_damping", "must be finite and > 0");
  Require(NonNegative(p.surge_quadratic_damping), "surge_quadratic_damping", "must be >= 0");
  Require(Positive(p.sway_damping), "sway_damping", "must be finite and > 0");
  Require(NonNegative(p.sway_quadratic_damping), "sway_quadratic_damping", "must be >= 0");
  Require(Positive(p.yaw_damping), "yaw_damping", "must be finite and > 0");
  Require(NonNegative(p.yaw_quadratic_damping), "yaw_quadratic_damping", "must be >= 0");
  Require(Positive(p.thruster_arm_m), "thruster_arm_m", "must be finite and > 0");
  Require(Positive(p.thrust_max_n), "thrust_max_n", "must be finite and > 0");
  Require(std::isfinite(p.thrust_min_n) && p.thrust_min_n <= 0.0, "thrust_min_n", "must be <= 0");
  Require(Positive(p.steering_limit_rad) && p.steering_limit_rad < kPi / 2.0, "steering_limit_rad",
          "must be in (0, pi/2)");
  Require(Positive(p.integration_step_s), "integration_step_s", "must be finite and > 0");
}

double SteadySurgeSpeed(const MotorboatParams& p, double thrust_n) noexcept {
  // d_u u + d_uu u|u| = T is odd in u, so solve for |T| and restore the sign.
  const double t = std::abs(thrust_n);
  const double a = p.surge_quadratic_damping;
  const double b = p.surge_damping;
  // Written as 2T / (b + sqrt(b^2 + 4aT)) so that a = 0 needs no special case.
  const double u = 2.0 * t / (b + std::sqrt(b * b + 4.0 * a * t));
  return std::copysign(u, thrust_n);
}

double ThrustForSurge(const MotorboatParams& p, double surge_mps) noexcept {
  return p.surge_damping * surge_mps + p.surge_quadratic_damping * surge_mps * std::abs(surge_mps);
}

MotorboatState MotorboatDerivative(const MotorboatParams& p, const MotorboatState& s,
                                   const MotorboatInput& in,
                                   const Eigen::Vector2d& current_mps) noexcept {
  const double thrust = std::clamp(in.thrust_n, p.thrust_min_n, p.thrust_max_n);
  const double delta = std::clamp(in.steering_rad, -p.steering_limit_rad, p.steering_limit_rad);
  const double u = s.surge_mps;
  const double v = s.sway_mps;
  const double r = s.yaw_rate_radps;
  const double c = std::cos(s.heading_rad);
  const double sn = std::sin(s.heading_rad);

  // tau: the thruster's force and moment about the CG (see the header for the geometry).
  const double x_force = thrust * std::cos(delta);
  const double y_force = -thrust * std::sin(delta);
  const double n_moment = p.thruster_arm_m * thrust * std::sin(delta);

  // §2.1 with diagonal M: C(nu) nu = (-m22 v r, m11 u r, 0), the yaw entry being the Munk moment
  // that the Otter model neglects (header).
  MotorboatState d;
  d.x_m = c * u - sn * v + current_mps.x();
  d.y_m = sn * u + c * v + current_mps.y();
  d.heading_rad = r;
  d.surge_mps = (x_force + p.m22_kg * v * r - p.surge_damping * u -
                 p.surge_quadratic_damping * u * std::abs(u)) /
                p.m11_kg;
  d.sway_mps = (y_force - p.m11_kg * u * r - p.sway_damping * v -
                p.sway_quadratic_damping * v * std::abs(v)) /
               p.m22_kg;
  d.yaw_rate_radps =
      (n_moment - p.yaw_damping * r - p.yaw_quadratic_damping * r * std::abs(r)) / p.m33_kgm2;
  return d;
}

MotorboatModel::MotorboatModel(MotorboatParams params, MotorboatState initial,
                               Eigen::Vector2d current_mps)
    : params_(params), state_(initial), current_mps_(current_mps) {
  CheckMotorboatParams(params_);
  if (!Pack(initial).allFinite())
    throw std::invalid_argument("MotorboatModel: initial state must be finite");
  if (!current_mps_.allFinite())
    throw std::invalid_argument("MotorboatModel: current must be finite");
  state_.heading_rad = WrapPi(state_.heading_rad);
}

void MotorboatModel::Step(double dt_s, const MotorboatInput& input) noexcept {
  if (!(dt_s > 0.0)) return;
  const auto derivative = [&](double, const Vec6& x) {
    return Pack(MotorboatDerivative(params_, Unpack(x), input, current_mps_));
  };
  const Vec6 x = Rk4Integrate(derivative, time_s_, Pack(state_), dt_s, params_.integration_step_s);
  time_s_ += dt_s;
  state_ = Unpack(x);
  state_.heading_rad = WrapPi(state_.heading_rad);
}

}  // namespace vfleet::vehicle
