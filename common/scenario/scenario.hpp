#pragma once
// A scenario file (deploy/scenarios/*.yaml): the world (origin, wind, current), the boats with
// their missions, the obstacles and AIS feeds, the clock, and the pass/fail checks. Read by
// vfleet-launch, vfleet-physics and vfleet-ais, so each sees the same world.
//
//   name: fleet-demo
//   origin: {lat_deg: 48.38, lon_deg: -4.49}
//   wind: {from_deg: 90, speed_mps: 5, gust_mps: 0.5, seed: 7}
//   current: {x_mps: 0.1, y_mps: 0}
//   clock: {mode: lockstep, period_s: 0.1, duration_s: 600, speed: 10, step_timeout_s: 2, watchdog_s: 3}
//   boats:
//     - {id: sail1, kind: sailboat, start: {x: 0, y: 0, heading_deg: 90}, mission: ../missions/x.yaml}
//   obstacles:
//     - {id: zodiac, radius_m: 2, start: {x: -200, y: 0}, velocity: {x_mps: 2, y_mps: 0}}
//     - {id: buoy, radius_m: 1, waypoints: [{t_s: 0, x: 0, y: 0}, {t_s: 60, x: 50, y: 0}]}
//   ais: {files: [traffic.nmea], udp_port: 10110, stale_after_s: 60, range_m: 2000}
//   checks:
//     - {no_collision: {}}
//     - {min_separation: {min_m: 10}}
//     - {phase_reached: {boat: sail1, phase: done, before_s: 500}}
//     - {inside_area: {boat: m1, polygon: [...], from_s: 0, to_s: 100}}
//     - {outside_area: {boat: m1, polygon: [...], by_m: 100, at_end: true}}
//   supervision: {restart: on-failure, max_restarts: 5, backoff_s: 0.5, processes: {physics: {restart: never}}}
//   plot: {extent: [-300, 300, -300, 300]}

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "common/core/local_frame.hpp"
#include "common/core/result.hpp"
#include "common/mission/mission_spec.hpp"
#include "common/msgs/messages.hpp"
#include "common/vehicle/vessel_kind.hpp"

namespace vfleet::scenario {

// What a scenario may ask for. A value beyond is a typo or a unit slip (cm/s written as m/s), so
// it is refused, not run as something nobody meant; the bounds also keep every time far from the
// overflow of the nanosecond clocks (a year is 3.2e16 ns, the clocks hold 1.8e19). The wind's
// and the current's are the models' (vehicle::kStrongestWindMps, kStrongestCurrentMps).
inline constexpr double kFarthestM = 1e6;                 // |x|, |y| of positions: the local plane's reach
inline constexpr double kLongestRunS = 366.0 * 86400.0;   // durations, delays, waypoint times
inline constexpr double kLongestStepTimeoutS = 3600;
inline constexpr double kSlowestClock = 0.001;            // scaled clock: simulated seconds per wall second
inline constexpr double kFastestClock = 1000;
inline constexpr double kFastestObstacleMps = 100;
inline constexpr double kLargestObstacleM = 10000;        // radius
inline constexpr double kLongestStaleAfterS = 86400;

struct ClockConfig {
  msgs::ClockMode mode = msgs::ClockMode::kLockStep;
  double period_s = 0.1;        // control period
  double duration_s = 300;
  double speed = 1;             // scaled mode: simulated seconds per wall second
  double step_timeout_s = 2.0;  // lock-step: how long to wait for a boat before stepping anyway
  // The hull's own watchdog (vfleet-physics): a controller silent this long (wall time) gets
  // its motor stopped and its sheet eased until it answers again.
  double watchdog_s = 3.0;
};

struct WindConfig {
  double from_rad = 0;
  double speed_mps = 0;
  double gust_mps = 0;  // standard deviation of the gusts (0: steady)
  unsigned seed = 1;
};

struct BoatConfig {
  std::string id;
  vehicle::VesselKind kind = vehicle::VesselKind::kMotorboat;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  double heading_rad = 0;
  double length_m = 2;
  std::optional<mission::MissionSpec> mission;
  std::string mission_path;    // where it came from ("" if inline)
  double start_delay_s = 0;    // the launcher starts this boat's process that much later (wall)
  bool share_intent = true;    // false: its process runs with --no-intent (boat::BoatConfig::share_intent)
};

struct Waypoint {
  double t_s = 0;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
};

struct ObstacleConfig {
  std::string id;
  std::string name;
  double radius_m = 1;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  std::vector<Waypoint> waypoints;  // if given: piecewise linear in time, held at the ends

  // Position and velocity at simulation time t.
  Eigen::Vector2d PositionAt(double t_s) const;
  Eigen::Vector2d VelocityAt(double t_s) const;
};

struct AisConfig {
  std::vector<std::string> files;  // NMEA logs, decoded at start
  int udp_port = 0;                // 0: none; else listen on 127.0.0.1:port
  double stale_after_s = 60;
  // 0: every boat hears every contact. Else each boat hears only the reports within this many
  // metres of it, sent in a list of its own (transport::kBoatContactsTopic): the field, the
  // conditions and the status of a boat see nothing farther.
  double range_m = 0;
};

enum class CheckKind { kNoCollision, kMinSeparation, kPhaseReached, kInsideArea, kOutsideArea, kRadialError };
// A check's time bound (before_s, to_s) when none is given: later than any run.
inline constexpr double kNoTimeLimitS = 1e18;

struct CheckConfig {
  CheckKind kind = CheckKind::kNoCollision;
  std::string name;  // as written, e.g. "phase_reached(sail1, done)"
  std::string boat;
  std::string other;  // min_separation: restrict to this contact/boat ("" = all)
  std::string phase;
  double min_m = 0, before_s = 0, from_s = 0, to_s = 0, by_m = 0, max_m = 0;
  bool at_end = false;
  std::vector<Eigen::Vector2d> polygon;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // radial_error
  double radius_m = 0;
};

// How vfleet-launch keeps a process of the run going (services/launch/supervisor.hpp).
enum class Restart { kNever, kOnFailure, kAlways };
struct RestartPolicy {
  Restart restart = Restart::kOnFailure;
  int max_restarts = 5;        // per process and run
  double backoff_s = 0.5;      // before the first restart; doubled for each next one
  double max_backoff_s = 8.0;  // the longest wait
};
// "never", "on-failure", "always"
std::string_view RestartName(Restart restart) noexcept;
std::optional<Restart> ParseRestart(std::string_view name) noexcept;

//   supervision: {restart: on-failure, max_restarts: 5, backoff_s: 0.5, max_backoff_s: 8,
//                 processes: {physics: {restart: never}, boat-m1: {max_restarts: 2}}}
struct SupervisionConfig {
  RestartPolicy defaults;
  std::map<std::string, RestartPolicy> processes;  // by process name: physics, ais, shore, boat-ID
  const RestartPolicy& For(const std::string& process) const;
};

struct Scenario {
  std::string name;
  std::string path;  // the file, for relative paths
  GeoPoint origin{48.38, -4.49};
  WindConfig wind;
  Eigen::Vector2d current_mps = Eigen::Vector2d::Zero();
  ClockConfig clock;
  std::optional<int> domain_id;
  std::vector<BoatConfig> boats;
  std::vector<ObstacleConfig> obstacles;
  AisConfig ais;
  std::vector<CheckConfig> checks;
  SupervisionConfig supervision;
  std::optional<std::array<double, 4>> plot_extent;

  const BoatConfig* FindBoat(const std::string& id) const;
  std::vector<std::string> BoatIds() const;  // in the file's order
};

Result<Scenario> LoadScenario(const std::string& path);

// Two vessels whose hulls overlap where the run starts (a boat's half length, an obstacle's
// radius, at t = 0): the run begins with a collision. Warned of, not refused: a generated sea
// may put an obstacle there by chance.
struct StartOverlap {
  std::string a, b;         // a boat, and a boat or an obstacle
  double distance_m = 0;    // between their centres
  double touching_m = 0;    // the sum of their sizes, which the distance is under
};
std::vector<StartOverlap> StartOverlaps(const Scenario& s);
// "m1 and rock overlap at the start (0.5 m apart, under 3 m): the run begins with a collision".
std::string StartOverlapText(const StartOverlap& o);

// A command line's clock in place of the scenario's: "lockstep", "realtime" or "scaled:SPEED"
// (simulated seconds per wall second, e.g. scaled:4). An error says what is wrong with `text`.
Result<bool> OverrideClock(ClockConfig& clock, const std::string& text);

// A command line's --duration against the clock: a run of at least one control period (a
// shorter one has no step, and would pass having done nothing).
Result<bool> CheckDuration(const ClockConfig& clock, double duration_s);

}  // namespace vfleet::scenario
