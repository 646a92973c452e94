#include "common/vehicle/closed_loop.hpp"

#include <cmath>
#include <memory>
#include <string>

#include "common/core/angles.hpp"
#include "common/core/number_text.hpp"

namespace vfleet::vehicle {
namespace {

// Above this the track would not fit in memory anyway; refuse instead of trying.
constexpr double kMaxTicks = 1e8;

Errors CheckInputs(const Pose& start, const Environment& env, const SimOptions& o) {
  Errors errors;
  const auto need = [&](bool ok, const char* where, const std::string& message) {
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
    need(o.sample_period_s <= o.duration_s, "sample_period_s", "must not be longer than the duration");
  }
  need(std::isfinite(start.x_m) && std::isfinite(start.y_m), "start", "position must be finite");
  need(std::isfinite(start.heading_rad), "start", "heading must be finite");
  need(std::isfinite(env.wind.from_rad), "wind", "direction must be finite");
  need(std::isfinite(env.wind.speed_mps) && env.wind.speed_mps >= 0.0 && env.wind.speed_mps <= kStrongestWindMps,
       "wind", "speed must be in [0, " + ShortNumber(kStrongestWindMps) + "] m/s");
  const GustParams& g = env.gusts;
  need(std::isfinite(g.speed_std_mps) && g.speed_std_mps >= 0.0 && g.speed_std_mps <= kStrongestWindMps,
       "gusts.speed_std_mps", "must be in [0, " + ShortNumber(kStrongestWindMps) + "] m/s");
  need(std::isfinite(g.direction_std_rad) && g.direction_std_rad >= 0.0, "gusts.direction_std_rad",
       "must be finite and >= 0");
  need(std::isfinite(g.time_constant_s) && g.time_constant_s > 0.0, "gusts.time_constant_s",
       "must be finite and > 0");
  need(std::isfinite(g.knot_period_s) && g.knot_period_s > 0.0, "gusts.knot_period_s",
       "must be finite and > 0");
  need(env.current_mps.allFinite() && std::hypot(env.current_mps.x(), env.current_mps.y()) <= kStrongestCurrentMps,
       "current_mps", "must be finite, at most " + ShortNumber(kStrongestCurrentMps) + " m/s");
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

std::vector<TrackSample> Run(const field::Field& field, const BoatSetup& setup, const Pose& start,
                             const Environment& env, const Schedule& schedule, double initial_speed) {
  HullState initial;
  initial.x_m = start.x_m;
  initial.y_m = start.y_m;
  initial.heading_rad = start.heading_rad;
  initial.surge_mps = initial_speed;
  const std::unique_ptr<Hull> boat = MakeHull(setup, initial, env);
  const std::unique_ptr<Helm> helm = MakeHelm(setup);

  std::vector<TrackSample> track;
  track.reserve(static_cast<std::size_t>(schedule.ticks / schedule.sample_every + 1));
  for (long long k = 0; k <= schedule.ticks; ++k) {
    const double t = schedule.TimeOf(k);
    const HullState s = boat->state();
    const Wind wind = boat->TrueWind(t);  // an ideal anemometer: the true wind at the boat
    const Eigen::Vector2d f = field.Evaluate(Eigen::Vector2d(s.x_m, s.y_m), LiveData(wind));
    const HelmOutput cmd = helm->Steer(f, s, wind, t);
    if (k % schedule.sample_every == 0) {
      const ActuatorReadings actuators = boat->Readings(cmd.actuation);
      TrackSample row;
      row.t_s = t;
      row.x_m = s.x_m;
      row.y_m = s.y_m;
      row.heading_rad = s.heading_rad;
      row.speed_mps = s.surge_mps;
      row.desired_heading_rad = cmd.desired_heading_rad;
      row.field_x = f.x();
      row.field_y = f.y();
      row.rudder_rad = actuators.rudder_rad;
      row.sheet_rad = actuators.sheet_rad;
      row.sail_rad = actuators.sail_rad;
      row.thrust_n = actuators.thrust_n;
      row.steering_rad = actuators.steering_rad;
      row.wind_from_rad = wind.from_rad;
      row.wind_speed_mps = wind.speed_mps;
      track.push_back(row);
    }
    if (k < schedule.ticks) boat->Step(schedule.TimeOf(k + 1) - t, cmd.actuation);
  }
  return track;
}

}  // namespace

Result<std::vector<TrackSample>> SimulateClosedLoop(const field::Field& field,
                                                    const BoatSetup& boat, const Pose& start,
                                                    const Environment& environment,
                                                    const SimOptions& options) {
  Errors errors = CheckInputs(start, environment, options);
  if (!errors.empty()) return errors;
  return Run(field, boat, start, environment, MakeSchedule(options), options.initial_speed_mps);
}

}  // namespace vfleet::vehicle
