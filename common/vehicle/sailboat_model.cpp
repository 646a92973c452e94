#include "common/vehicle/sailboat_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/vehicle/rk4.hpp"

namespace vfleet::vehicle {
namespace {

void RequirePositive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string("SailboatParams.") + name +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}
void RequireFinite(double value, const char* name) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("SailboatParams.") + name + " must be finite");
  }
}

using Vec5 = Eigen::Matrix<double, 5, 1>;

Vec5 Pack(const SailboatState& s) {
  Vec5 v;
  v << s.x_m, s.y_m, s.heading_rad, s.speed_mps, s.yaw_rate_radps;
  return v;
}
SailboatState Unpack(const Vec5& v) { return {v[0], v[1], v[2], v[3], v[4]}; }

}  // namespace

void CheckSailboatParams(const SailboatParams& p) {
  RequireFinite(p.p1, "p1");
  RequireFinite(p.p2, "p2");
  RequireFinite(p.p3, "p3");
  RequireFinite(p.p4, "p4");
  RequireFinite(p.p5, "p5");
  RequireFinite(p.p6, "p6");
  RequireFinite(p.p7, "p7");
  RequireFinite(p.p8, "p8");
  RequirePositive(p.p9, "p9");
  RequirePositive(p.p10, "p10");
  RequirePositive(p.rudder_limit_rad, "rudder_limit_rad");
  RequirePositive(p.sheet_limit_rad, "sheet_limit_rad");
  RequirePositive(p.integration_step_s, "integration_step_s");
}

ApparentWind ComputeApparentWind(const SailboatState& s,
                                 const Eigen::Vector2d& wind_velocity_mps) noexcept {
  // §1.1 written with the wind vector W = a (cos psi, sin psi): its components along and across
  // the hull are a cos(psi - theta) and a sin(psi - theta).
  const double c = std::cos(s.heading_rad);
  const double sn = std::sin(s.heading_rad);
  const double along = c * wind_velocity_mps.x() + sn * wind_velocity_mps.y() - s.speed_mps;
  const double across = -sn * wind_velocity_mps.x() + c * wind_velocity_mps.y();
  return {std::atan2(across, along), std::hypot(along, across)};
}

double SailAngle(double apparent_angle_rad, double sheet_rad) noexcept {
  if (std::cos(apparent_angle_rad) + std::cos(sheet_rad) < 0.0) {
    return WrapPi(kPi + apparent_angle_rad);
  }
  return std::sin(apparent_angle_rad) < 0.0 ? sheet_rad : -sheet_rad;
}

SailboatForces ComputeSailboatForces(const SailboatParams& p, const SailboatState& s,
                                     const SailboatInput& u,
                                     const Eigen::Vector2d& wind_velocity_mps) noexcept {
  SailboatForces f;
  f.apparent = ComputeApparentWind(s, wind_velocity_mps);
  f.rudder_rad = std::clamp(u.rudder_rad, -p.rudder_limit_rad, p.rudder_limit_rad);
  const double sheet = std::clamp(u.sheet_rad, 0.0, p.sheet_limit_rad);
  f.sail_rad = SailAngle(f.apparent.angle_rad, sheet);
  f.sail_force_n = p.p4 * f.apparent.speed_mps * std::sin(f.sail_rad - f.apparent.angle_rad);
  f.rudder_force_n = p.p5 * s.speed_mps * std::sin(f.rudder_rad);
  return f;
}

SailboatState SailboatDerivative(const SailboatParams& p, const SailboatState& s,
                                 const SailboatInput& u, const Eigen::Vector2d& wind_velocity_mps,
                                 const Eigen::Vector2d& current_mps) noexcept {
  const Eigen::Vector2d wind_over_water = wind_velocity_mps - current_mps;
  const SailboatForces f = ComputeSailboatForces(p, s, u, wind_over_water);
  const double v = s.speed_mps;
  SailboatState d;
  d.x_m = v * std::cos(s.heading_rad) + p.p1 * wind_over_water.x() + current_mps.x();
  d.y_m = v * std::sin(s.heading_rad) + p.p1 * wind_over_water.y() + current_mps.y();
  d.heading_rad = s.yaw_rate_radps;
  d.speed_mps = (f.sail_force_n * std::sin(f.sail_rad) - f.rudder_force_n * std::sin(f.rudder_rad) -
                 p.p2 * v * std::abs(v)) /
                p.p9;
  d.yaw_rate_radps =
      (f.sail_force_n * (p.p6 - p.p7 * std::cos(f.sail_rad)) -
       p.p8 * f.rudder_force_n * std::cos(f.rudder_rad) - p.p3 * s.yaw_rate_radps * std::abs(v)) /
      p.p10;
  return d;
}

void SailboatModel::StartAt(double t_s) {
  wind_.AdvanceTo(t_s);
  time_s_ = t_s;
}

SailboatModel::SailboatModel(SailboatParams params, SailboatState initial, WindModel wind,
                             Eigen::Vector2d current_mps)
    : params_(params), state_(initial), wind_(std::move(wind)), current_mps_(current_mps) {
  CheckSailboatParams(params_);
  if (!(std::isfinite(initial.x_m) && std::isfinite(initial.y_m) &&
        std::isfinite(initial.heading_rad) && std::isfinite(initial.speed_mps) &&
        std::isfinite(initial.yaw_rate_radps))) {
    throw std::invalid_argument("SailboatModel: initial state must be finite");
  }
  if (!current_mps_.allFinite())
    throw std::invalid_argument("SailboatModel: current must be finite");
  state_.heading_rad = WrapPi(state_.heading_rad);
}

void SailboatModel::Step(double dt_s, const SailboatInput& input) {
  if (!(dt_s > 0.0)) return;
  wind_.AdvanceTo(time_s_ + dt_s);
  const auto derivative = [&](double t, const Vec5& x) {
    return Pack(
        SailboatDerivative(params_, Unpack(x), input, WindVelocity(wind_.At(t)), current_mps_));
  };
  const Vec5 x = Rk4Integrate(derivative, time_s_, Pack(state_), dt_s, params_.integration_step_s);
  time_s_ += dt_s;
  state_ = Unpack(x);
  state_.heading_rad = WrapPi(state_.heading_rad);
}

SailboatForces SailboatModel::Forces(const SailboatInput& input) const noexcept {
  return ComputeSailboatForces(params_, state_, input, WindVelocity(wind()) - current_mps_);
}

}  // namespace vfleet::vehicle
