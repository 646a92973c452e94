// The motorboat behind the Hull and Helm interfaces (vessel.hpp): the 3-DOF model and its
// steering and speed controller; the motor_on flag cuts the thrust.
#include <cmath>
#include <memory>

#include "common/vehicle/vessel.hpp"
#include "common/vehicle/vessel_kinds.hpp"

namespace vfleet::vehicle {
namespace {

MotorboatState ToMotorboat(const HullState& s) {
  return {s.x_m, s.y_m, s.heading_rad, s.surge_mps, s.sway_mps, s.yaw_rate_radps};
}

MotorboatInput ToMotorboat(const Actuation& a) { return {a.motor_on ? a.thrust_n : 0.0, a.steering_rad}; }

class MotorboatHull final : public Hull {
 public:
  MotorboatHull(const MotorboatParams& params, const HullState& start, const Environment& env)
      : model_(params, ToMotorboat(start), env.current_mps), wind_(env.wind, env.gusts) {}

  VesselKind kind() const noexcept override { return VesselKind::kMotorboat; }
  void StartAt(double t_s) { model_.StartAt(t_s); }
  HullState state() const noexcept override {
    const MotorboatState& s = model_.state();
    return {s.x_m, s.y_m, s.heading_rad, s.surge_mps, s.sway_mps, s.yaw_rate_radps};
  }
  void Step(double dt_s, const Actuation& actuation) override { model_.Step(dt_s, ToMotorboat(actuation)); }
  // The hull ignores the wind; an anemometer on it still reads the environment's.
  Wind TrueWind(double t_s) override {
    wind_.AdvanceTo(t_s);
    return wind_.At(t_s);
  }
  ActuatorReadings Readings(const Actuation& actuation) const noexcept override {
    ActuatorReadings r;
    r.thrust_n = actuation.thrust_n;
    r.steering_rad = actuation.steering_rad;
    return r;
  }

 private:
  MotorboatModel model_;
  WindModel wind_;
};

class MotorboatHelm final : public Helm {
 public:
  MotorboatHelm(const MotorboatParams& boat, const MotorboatControllerParams& params) : controller_(boat, params) {}

  VesselKind kind() const noexcept override { return VesselKind::kMotorboat; }
  HelmOutput Steer(const Eigen::Vector2d& field_vector, const HullState& state, const Wind& /*wind*/,
                   double /*t_s*/) override {
    const MotorboatCommand cmd = controller_.Update(field_vector, ToMotorboat(state));
    HelmOutput out;
    out.actuation.thrust_n = cmd.input.thrust_n;
    out.actuation.steering_rad = cmd.input.steering_rad;
    out.desired_heading_rad = cmd.desired_heading_rad;
    const double d = cmd.desired_heading_rad;
    out.intended_velocity = cmd.cruise_speed_mps * Eigen::Vector2d(std::cos(d), std::sin(d));
    return out;
  }
  HelmOutput Halt(const HullState& state) override {
    HelmOutput out;  // no thrust, steering centred
    out.actuation.motor_on = false;
    out.desired_heading_rad = state.heading_rad;
    return out;
  }

 private:
  MotorboatController controller_;
};

}  // namespace

std::unique_ptr<Hull> MakeMotorboatHull(const MotorboatSetup& setup, const HullState& start, const Environment& env,
                                       double start_time_s) {
  auto hull = std::make_unique<MotorboatHull>(setup.model, start, env);
  if (start_time_s > 0) hull->StartAt(start_time_s);
  return hull;
}

std::unique_ptr<Helm> MakeMotorboatHelm(const MotorboatSetup& setup) {
  return std::make_unique<MotorboatHelm>(setup.model, setup.controller);
}

}  // namespace vfleet::vehicle
