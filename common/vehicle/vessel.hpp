#pragma once
// A boat of either kind behind one interface. The sailboat/motorboat split is made here, once:
// a Hull is the boat the physics stand-in (and the offline simulator) integrates, a Helm is the
// low-level controller a boat runs, and each kind maps its own state and inputs onto the two
// kind-free records the wire carries (HullState ~ VehicleState, Actuation ~ ActuatorCommand;
// common/msgs/vessel_messages.hpp copies them field by field). Services hold a Hull or a Helm
// and never ask which kind it is.
//
// The models and controllers themselves are sailboat_*.hpp and motorboat_*.hpp
// (docs/models.md); this file only puts them behind the interface.

#include <memory>
#include <variant>

#include <Eigen/Core>

#include "common/vehicle/motorboat_controller.hpp"
#include "common/vehicle/motorboat_model.hpp"
#include "common/vehicle/sailboat_controller.hpp"
#include "common/vehicle/sailboat_model.hpp"
#include "common/vehicle/vessel_kind.hpp"
#include "common/vehicle/wind.hpp"

namespace vfleet::vehicle {

// What a hull's sensors report, for either kind. A sailboat has no sway (0).
struct HullState {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;     // CCW from east
  double surge_mps = 0.0;       // forward, through the water
  double sway_mps = 0.0;        // to port, through the water
  double yaw_rate_radps = 0.0;  // CCW positive
};

// What a hull's actuators take, for either kind; each kind reads its own fields.
struct Actuation {
  double rudder_rad = 0.0;    // sailboat: positive turns clockwise
  double sheet_rad = 0.0;     // sailboat: the sheet's opening delta_s^max
  double thrust_n = 0.0;      // motorboat
  double steering_rad = 0.0;  // motorboat: positive turns counter-clockwise
  bool motor_on = true;       // motorboat: false = motor stopped
};

// A hull nobody commands: motor stopped, sheet eased right out (the sail flags, nothing drives
// the boat). What an ESC or an autopilot falls back to when its controller goes silent.
Actuation UnattendedActuation() noexcept;

// The actuators as the hull takes them, for logs: a sailboat's rudder and sheet after clamping
// and the angle its sail settles at, a motorboat's thrust and steering as commanded.
struct ActuatorReadings {
  double rudder_rad = 0.0;
  double sheet_rad = 0.0;
  double sail_rad = 0.0;
  double thrust_n = 0.0;
  double steering_rad = 0.0;
};

struct SailboatSetup {
  SailboatParams model;
  SailboatControllerParams controller;
};
struct MotorboatSetup {
  MotorboatParams model;
  MotorboatControllerParams controller;
};
using BoatSetup = std::variant<SailboatSetup, MotorboatSetup>;

// The documented defaults of each kind: the parameter structs' defaults.
BoatSetup DefaultBoatSetup(VesselKind kind);
VesselKind KindOf(const BoatSetup& setup) noexcept;

// The strongest wind (its mean speed, and the standard deviation of its gusts) and current a
// simulation takes. The models are tuned for a working breeze and a tidal stream (the fastest
// tidal races run at about 8 m/s); a value beyond is a unit slip, refused where it is read.
inline constexpr double kStrongestWindMps = 40;
inline constexpr double kStrongestCurrentMps = 10;

// The sea around a hull.
struct Environment {
  Wind wind;  // the mean true wind (from-direction, speed); a motorboat's hull ignores it
  GustParams gusts;
  Eigen::Vector2d current_mps = Eigen::Vector2d::Zero();
};

class Hull {
 public:
  virtual ~Hull() = default;
  virtual VesselKind kind() const noexcept = 0;
  virtual HullState state() const noexcept = 0;
  // Advances by dt_s holding `actuation` (the fields of the other kind are ignored).
  virtual void Step(double dt_s, const Actuation& actuation) = 0;
  // The true wind at the boat at t_s, as an ideal anemometer reads it. t_s only moves forward
  // and is the hull's own time (the sum of its steps).
  virtual Wind TrueWind(double t_s) = 0;
  virtual ActuatorReadings Readings(const Actuation& actuation) const noexcept = 0;
};

// A hull in the state `start` (a sailboat's forward speed is the surge; it has no sway), its
// clock and wind starting at start_time_s (a run taken up midway; 0 otherwise).
std::unique_ptr<Hull> MakeHull(const BoatSetup& setup, const HullState& start, const Environment& environment,
                               double start_time_s = 0.0);

struct HelmOutput {
  Actuation actuation;
  double desired_heading_rad = 0.0;  // the heading it steers to
  // The velocity over ground it steers for: the desired heading at the speed it asks for once on
  // it (a motorboat) or at the speed it has (a sailboat, which cannot choose); zero when halted.
  // The fleet's other boats predict it along this (its ActuatorCommand's intent).
  Eigen::Vector2d intended_velocity = Eigen::Vector2d::Zero();
};

class Helm {
 public:
  virtual ~Helm() = default;
  virtual VesselKind kind() const noexcept = 0;
  // One control tick: follow the field vector at the boat. The wind is the measured true wind
  // (a motorboat ignores it).
  virtual HelmOutput Steer(const Eigen::Vector2d& field_vector, const HullState& state, const Wind& wind,
                           double t_s) = 0;
  // Stop driving: motor stopped, or sail sheeted to the centreline (its force then square to the
  // hull, so the boat coasts to rest); rudder or steering centred, heading held.
  virtual HelmOutput Halt(const HullState& state) = 0;
};

std::unique_ptr<Helm> MakeHelm(const BoatSetup& setup);

}  // namespace vfleet::vehicle
