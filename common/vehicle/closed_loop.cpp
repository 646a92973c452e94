#include "common/vehicle/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/core/angles.hpp"

namespace vfleet::vehicle {
namespace {

// Above this the track would not fit in memory anyway; refuse instead of trying.
constexpr double kMaxTicks = 1e8;

Errors CheckInputs(const Pose& start, const Environment& env, const SimOptions& o) {
  Errors errors;
  const auto need = [&](bool ok, const char* where, const char* message) {
    if (!ok) errors.push_back({where, message});
  };
  need(std::isfinite(o.duration_s) && o.duration_s > 0.0, "duration_s", "must be finite and > 0");
  need(std::isfinite(o.control_period_s) && o.control_period_s > 0.0, "control_period_s",
       "must be finite and > 0");
  need(std::isfinite(o.sample_period_s) && o.sample_period_s > 0.0, "sample_period_s",
       "must be finite and > 0");
  need(std::isfinite(o.initial_speed_mps), "initial_speed_mps", "must be finite");
  if (errors.empty()) {
    need(o.duration_s / o.control_period_s <= kMaxTicks, "duration_s",
         "too many control ticks (duration / control period > 1e8)");
  }
  need(std::isfinite(start.x_m) && std::isfinite(start.y_m), "start", "position must be finite");
  need(std::isfinite(start.heading_rad), "start", "heading must be finite");
  need(std::isfinite(env.wind.from_rad), "wind", "direction must be finite");
  need(std::isfinite(env.wind.speed_mps) && env.wind.speed_mps >= 0.0, "wind",
       "speed must be finite and >= 0");
  const GustParams& g = env.gusts;
  need(std::isfinite(g.speed_std_mps) && g.speed_std_mps >= 0.0, "gusts.speed_std_mps",
       "must be finite and >= 0");
  need(std::isfinite(g.direction_std_rad) && g.direction_std_rad >= 0.0, "gusts.direction_std_rad",
       "must be finite and >= 0");
  need(std::isfinite(g.time_constant_s) && g.time_constant_s > 0.0, "gusts.time_constant_s",
       "must be finite and > 0");
  need(std::isfinite(g.knot_period_s) && g.knot_period_s > 0.0, "gusts.knot_period_s",
       "must be finite and > 0");
  need(env.current_mps.allFinite(), "current_mps", "must be finite");
  return errors;
}

// What live field nodes read (common/field/node.hpp): the measured wind; no contacts offline.
field::EvalContext LiveData(const Wind& wind) {
  field::EvalContext ctx;
  ctx.has_wind = true;
  ctx.wind_from_rad = wind.from_rad;
  return ctx;
}

// The schedule shared by both boats: tick k is at t = k * period (multiplied, not summed, so
// that long runs do not drift off the grid).
struct Schedule {
  long long ticks = 0;
  long long sample_every = 1;
  double period_s = 0.1;
  double TimeOf(long long k) const { return static_cast<double>(k) * period_s; }
};

Schedule MakeSchedule(const SimOptions& o) {
  Schedule s;
  s.period_s = o.control_period_s;
  s.ticks = static_cast<long long>(std::floor(o.duration_s / o.control_period_s + 1e-9));
  const double per_sample = std::min(o.sample_period_s / o.control_period_s, 1e12);
  s.sample_every = std::max(1LL, std::llround(per_sample));
  return s;
}

std::vector<TrackSample> RunSailboat(const field::Field& field, const SailboatSetup& setup,
                                     const Pose& start, const Environment& env,
                                     const Schedule& schedule, double initial_speed) {
  SailboatState initial;
  initial.x_m = start.x_m;
  initial.y_m = start.y_m;
  initial.heading_rad = start.heading_rad;
  initial.speed_mps = initial_speed;
  SailboatModel boat(setup.model, initial, WindModel(env.wind, env.gusts), env.current_mps);
  SailboatController controller(setup.controller);

  std::vector<TrackSample> track;
  track.reserve(static_cast<std::size_t>(schedule.ticks / schedule.sample_every + 1));
  for (long long k = 0; k <= schedule.ticks; ++k) {
    const double t = schedule.TimeOf(k);
    const SailboatState& s = boat.state();
    const Wind wind = boat.wind();  // an ideal anemometer: the true wind at the boat
    const Eigen::Vector2d f = field.Evaluate(Eigen::Vector2d(s.x_m, s.y_m), LiveData(wind));
    const SailboatCommand cmd = controller.Update(f, s, wind, t);
    if (k % schedule.sample_every == 0) {
      const SailboatForces forces = boat.Forces(cmd.input);
      TrackSample row;
      row.t_s = t;
      row.x_m = s.x_m;
      row.y_m = s.y_m;
      row.heading_rad = s.heading_rad;
      row.speed_mps = s.speed_mps;
      row.desired_heading_rad = cmd.desired_heading_rad;
      row.field_x = f.x();
      row.field_y = f.y();
      row.rudder_rad = forces.rudder_rad;
      row.sheet_rad = std::clamp(cmd.input.sheet_rad, 0.0, setup.model.sheet_limit_rad);
      row.sail_rad = forces.sail_rad;
      row.wind_from_rad = wind.from_rad;
      row.wind_speed_mps = wind.speed_mps;
      track.push_back(row);
    }
    if (k < schedule.ticks) boat.Step(schedule.TimeOf(k + 1) - t, cmd.input);
  }
  return track;
}

std::vector<TrackSample> RunMotorboat(const field::Field& field, const MotorboatSetup& setup,
                                      const Pose& start, const Environment& env,
                                      const Schedule& schedule, double initial_speed) {
  MotorboatState initial;
  initial.x_m = start.x_m;
  initial.y_m = start.y_m;
  initial.heading_rad = start.heading_rad;
  initial.surge_mps = initial_speed;
  MotorboatModel boat(setup.model, initial, env.current_mps);
  const MotorboatController controller(setup.model, setup.controller);
  // The motorboat's hull ignores the wind, but live field nodes may read it, and the track
  // reports it like the sailboat's does.
  WindModel wind_model(env.wind, env.gusts);

  std::vector<TrackSample> track;
  track.reserve(static_cast<std::size_t>(schedule.ticks / schedule.sample_every + 1));
  for (long long k = 0; k <= schedule.ticks; ++k) {
    const double t = schedule.TimeOf(k);
    const MotorboatState& s = boat.state();
    wind_model.AdvanceTo(t);
    const Wind wind = wind_model.At(t);
    const Eigen::Vector2d f = field.Evaluate(Eigen::Vector2d(s.x_m, s.y_m), LiveData(wind));
    const MotorboatCommand cmd = controller.Update(f, s);
    if (k % schedule.sample_every == 0) {
      TrackSample row;
      row.t_s = t;
      row.x_m = s.x_m;
      row.y_m = s.y_m;
      row.heading_rad = s.heading_rad;
      row.speed_mps = s.surge_mps;
      row.desired_heading_rad = cmd.desired_heading_rad;
      row.field_x = f.x();
      row.field_y = f.y();
      row.thrust_n = cmd.input.thrust_n;
      row.steering_rad = cmd.input.steering_rad;
      row.wind_from_rad = wind.from_rad;
      row.wind_speed_mps = wind.speed_mps;
      track.push_back(row);
    }
    if (k < schedule.ticks) boat.Step(schedule.TimeOf(k + 1) - t, cmd.input);
  }
  return track;
}

}  // namespace

std::string_view BoatKindName(BoatKind kind) noexcept {
  return kind == BoatKind::kSailboat ? "sailboat" : "motorboat";
}

std::optional<BoatKind> ParseBoatKind(std::string_view name) noexcept {
  if (name == "sailboat") return BoatKind::kSailboat;
  if (name == "motorboat") return BoatKind::kMotorboat;
  return std::nullopt;
}

BoatSetup DefaultBoatSetup(BoatKind kind) {
  if (kind == BoatKind::kMotorboat) return MotorboatSetup{};
  return SailboatSetup{};
}

BoatKind KindOf(const BoatSetup& setup) noexcept {
  return std::holds_alternative<SailboatSetup>(setup) ? BoatKind::kSailboat : BoatKind::kMotorboat;
}

Result<std::vector<TrackSample>> SimulateClosedLoop(const field::Field& field,
                                                    const BoatSetup& boat, const Pose& start,
                                                    const Environment& environment,
                                                    const SimOptions& options) {
  Errors errors = CheckInputs(start, environment, options);
  if (!errors.empty()) return errors;
  const Schedule schedule = MakeSchedule(options);
  if (const auto* sail = std::get_if<SailboatSetup>(&boat)) {
    return RunSailboat(field, *sail, start, environment, schedule, options.initial_speed_mps);
  }
  return RunMotorboat(field, std::get<MotorboatSetup>(boat), start, environment, schedule,
                      options.initial_speed_mps);
}

}  // namespace vfleet::vehicle
