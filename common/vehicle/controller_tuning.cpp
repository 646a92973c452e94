#include "common/vehicle/controller_tuning.hpp"

#include <cmath>
#include <functional>

#include "common/core/angles.hpp"

namespace vfleet::vehicle {
namespace {

struct Parameter {
  const char* name;
  double min, max;  // allowed range, in the unit of the name
  std::function<void(BoatSetup&, double)> set;
};

const std::vector<Parameter>& MotorboatParameters() {
  static const std::vector<Parameter> p = {
      {"heading_gain", 0, 100, [](BoatSetup& s, double v) { std::get<MotorboatSetup>(s).controller.heading_gain = v; }},
      {"yaw_rate_gain", 0, 100, [](BoatSetup& s, double v) { std::get<MotorboatSetup>(s).controller.yaw_rate_gain = v; }},
      {"speed_per_unit", 0, 100, [](BoatSetup& s, double v) { std::get<MotorboatSetup>(s).controller.speed_per_unit = v; }},
      {"cruise_speed_mps", 0, 50, [](BoatSetup& s, double v) { std::get<MotorboatSetup>(s).controller.cruise_speed_mps = v; }},
      {"turning_speed_fraction", 0, 1,
       [](BoatSetup& s, double v) { std::get<MotorboatSetup>(s).controller.turning_speed_fraction = v; }},
      {"speed_gain_n_per_mps", 0, 1e5,
       [](BoatSetup& s, double v) { std::get<MotorboatSetup>(s).controller.speed_gain_n_per_mps = v; }},
  };
  return p;
}

const std::vector<Parameter>& SailboatParameters() {
  static const std::vector<Parameter> p = {
      {"rudder_max_deg", 1, 90,
       [](BoatSetup& s, double v) { std::get<SailboatSetup>(s).controller.rudder_max_rad = DegToRad(v); }},
      {"no_go_half_angle_deg", 0, 89,
       [](BoatSetup& s, double v) { std::get<SailboatSetup>(s).controller.no_go_half_angle_rad = DegToRad(v); }},
      {"min_leg_s", 0, 3600, [](BoatSetup& s, double v) { std::get<SailboatSetup>(s).controller.min_leg_s = v; }},
  };
  return p;
}

const std::vector<Parameter>& ParametersOf(VesselKind kind) {
  return kind == VesselKind::kSailboat ? SailboatParameters() : MotorboatParameters();
}

}  // namespace

std::vector<std::string> ControllerParameterNames(VesselKind kind) {
  std::vector<std::string> out;
  for (const auto& p : ParametersOf(kind)) out.emplace_back(p.name);
  return out;
}

Result<bool> SetControllerParameter(BoatSetup& setup, const std::string& name, double value) {
  const VesselKind kind = KindOf(setup);
  for (const auto& p : ParametersOf(kind)) {
    if (name != p.name) continue;
    if (!std::isfinite(value) || value < p.min || value > p.max) {
      return Error{name, "must be between " + std::to_string(p.min) + " and " + std::to_string(p.max) + ", not " +
                             std::to_string(value)};
    }
    p.set(setup, value);
    return true;
  }
  std::string known;
  for (const auto& n : ControllerParameterNames(kind)) known += (known.empty() ? "" : ", ") + n;
  return Error{name, "no such " + std::string(KindName(kind)) + " controller parameter (known: " + known + ")"};
}

}  // namespace vfleet::vehicle
