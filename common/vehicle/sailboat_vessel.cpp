// The sailboat behind the Hull and Helm interfaces (vessel.hpp): Jaulin's model and the rudder
// and sheet laws, its speed through the water as the surge, no sway.
#include <algorithm>
#include <cmath>
#include <memory>

#include "common/vehicle/vessel.hpp"
#include "common/vehicle/vessel_kinds.hpp"

namespace vfleet::vehicle {
namespace {

SailboatState ToSailboat(const HullState& s) {
  return {s.x_m, s.y_m, s.heading_rad, s.surge_mps, s.yaw_rate_radps};
}

SailboatInput ToSailboat(const Actuation& a) { return {a.rudder_rad, a.sheet_rad}; }

class SailboatHull final : public Hull {
 public:
  SailboatHull(const SailboatParams& params, const HullState& start, const Environment& env)
      : model_(params, ToSailboat(start), WindModel(env.wind, env.gusts), env.current_mps) {}

  VesselKind kind() const noexcept override { return VesselKind::kSailboat; }
  void StartAt(double t_s) { model_.StartAt(t_s); }
  HullState state() const noexcept override {
    const SailboatState& s = model_.state();
    return {s.x_m, s.y_m, s.heading_rad, s.speed_mps, 0.0, s.yaw_rate_radps};
  }
  void Step(double dt_s, const Actuation& actuation) override { model_.Step(dt_s, ToSailboat(actuation)); }
  // The model's own wind, at its own time.
  Wind TrueWind(double /*t_s*/) override { return model_.wind(); }
  ActuatorReadings Readings(const Actuation& actuation) const noexcept override {
    const SailboatInput input = ToSailboat(actuation);
    const SailboatForces forces = model_.Forces(input);
    ActuatorReadings r;
    r.rudder_rad = forces.rudder_rad;
    r.sheet_rad = std::clamp(input.sheet_rad, 0.0, model_.params().sheet_limit_rad);
    r.sail_rad = forces.sail_rad;
    return r;
  }

 private:
  SailboatModel model_;
};

class SailboatHelm final : public Helm {
 public:
  explicit SailboatHelm(const SailboatControllerParams& params) : controller_(params) {}

  VesselKind kind() const noexcept override { return VesselKind::kSailboat; }
  HelmOutput Steer(const Eigen::Vector2d& field_vector, const HullState& state, const Wind& wind,
                   double t_s) override {
    const SailboatCommand cmd = controller_.Update(field_vector, ToSailboat(state), wind, t_s);
    HelmOutput out;
    out.actuation.rudder_rad = cmd.input.rudder_rad;
    out.actuation.sheet_rad = cmd.input.sheet_rad;
    out.desired_heading_rad = cmd.desired_heading_rad;
    const double d = cmd.desired_heading_rad;
    out.intended_velocity = std::max(state.surge_mps, 0.0) * Eigen::Vector2d(std::cos(d), std::sin(d));
    return out;
  }
  HelmOutput Halt(const HullState& state) override {
    HelmOutput out;  // rudder centred, sheet 0: the sail on the centreline
    out.desired_heading_rad = state.heading_rad;
    return out;
  }

 private:
  SailboatController controller_;
};

}  // namespace

std::unique_ptr<Hull> MakeSailboatHull(const SailboatSetup& setup, const HullState& start, const Environment& env,
                                       double start_time_s) {
  auto hull = std::make_unique<SailboatHull>(setup.model, start, env);
  if (start_time_s > 0) hull->StartAt(start_time_s);
  return hull;
}

std::unique_ptr<Helm> MakeSailboatHelm(const SailboatSetup& setup) {
  return std::make_unique<SailboatHelm>(setup.controller);
}

}  // namespace vfleet::vehicle
