#pragma once
// The wire contract as plain C++ values (mirrors idl/vfleet.idl one-to-one; no DDS types here).
// Services speak only these; common/transport/<backend>/ converts them to and from the
// generated types. Every string and sequence is bounded on the wire: the limits are below and
// the transport refuses to send a value that exceeds one.

#include <cstdint>
#include <string>
#include <vector>

#include "common/field/validate.hpp"
#include "common/mission/mission_spec.hpp"
#include "common/vehicle/vessel_kind.hpp"

namespace vfleet::msgs {

inline constexpr std::size_t kMaxIdLength = 11;     // keys: string<11> (<= 16 serialized bytes)
inline constexpr std::size_t kMaxNameLength = mission::kMaxNameLength;  // names: string<31>
inline constexpr std::size_t kMaxTextLength = 255;  // free text: string<255>
inline constexpr std::size_t kMaxFieldNodes = field::kMaxNodes;
inline constexpr std::size_t kMaxNodeChildren = field::kMaxNodes - 1;
inline constexpr std::size_t kMaxPhases = mission::kMaxPhases;
inline constexpr std::size_t kMaxTransitions = mission::kMaxTransitions;  // per phase
inline constexpr std::size_t kMaxPolygon = mission::kMaxPolygon;          // vertices
inline constexpr std::size_t kMaxContacts = 256;    // per ContactList
inline constexpr std::size_t kMaxBindings = mission::kMaxBindings;        // per phase
inline constexpr std::size_t kMaxFailsafes = mission::kMaxFailsafes;
inline constexpr std::size_t kMaxFleet = 256;       // boats in one FleetState
inline constexpr std::size_t kMaxContactSources = 16;  // contact sources one FleetState names

// physics -> everyone. One sample per vehicle per step; keyed by vehicle_id.
struct VehicleState {
  std::string vehicle_id;
  std::uint64_t stamp_ns = 0;     // simulation time
  std::uint64_t step = 0;         // lock-step index (0, 1, 2, ...)
  std::uint32_t fleet_count = 0;  // vehicles physics publishes at this step
  vehicle::VesselKind kind = vehicle::VesselKind::kMotorboat;
  double x_m = 0, y_m = 0;        // local frame: x east, y north
  double heading_rad = 0;         // CCW from east
  double surge_mps = 0;           // forward speed through the water
  double sway_mps = 0;            // to port, through the water
  double yaw_rate_radps = 0;      // CCW positive
  double vx_mps = 0, vy_mps = 0;  // velocity over ground (current and leeway included)
  double length_m = 2;            // hull length, for collisions and as a contact's size
  // The velocity over ground its boat steered for at the step before (ActuatorCommand's intent),
  // so that peers predict it along where it is going, not only where it is heading. Physics
  // copies it from the boat's last command; none before the first or while the watchdog drives.
  bool has_intent = false;
  double intent_vx_mps = 0, intent_vy_mps = 0;
};

// physics -> boats: every boat's state of one step in one sample, so that a boat hears the
// whole fleet from one delivery instead of one per boat (the per-vehicle topic stays, keyed,
// for everyone else). Not keyed: one sample per step.
struct ContactSourceStep {
  std::string source_id;
  std::uint64_t step = 0;  // the source's newest whole list
};
// What a boat answers the state with must be in before it answers, whatever order samples of
// different writers arrive in: `contact_sources`, the contact sources physics had heard from,
// each with its newest whole list (a boat waits for each of those lists or a newer one, also
// for a source it has not discovered yet), and, `has_wind`, `wind_stamp_ns`, the stamp of the
// newest wind measurement physics published (a boat waits for that one).
struct FleetState {
  std::uint64_t stamp_ns = 0;
  std::uint64_t step = 0;
  std::vector<VehicleState> states;
  std::vector<ContactSourceStep> contact_sources;
  bool has_wind = false;
  std::uint64_t wind_stamp_ns = 0;
};

// boat -> physics: the answer to the state of `step`. Keyed by vehicle_id.
struct ActuatorCommand {
  std::string vehicle_id;
  std::uint64_t stamp_ns = 0;
  std::uint64_t step = 0;
  double rudder_rad = 0;    // sailboat: positive turns clockwise (docs/models.md §1.2)
  double sheet_rad = 0;     // sailboat: sheet opening, delta_s^max
  double thrust_n = 0;      // motorboat
  double steering_rad = 0;  // motorboat: positive turns counter-clockwise
  bool motor_on = true;     // motorboat: false = motor stopped
  // The state of `step` it answers (VehicleState's), so that a restarted physics resumes there.
  double answered_x_m = 0, answered_y_m = 0, answered_heading_rad = 0;
  double answered_surge_mps = 0, answered_sway_mps = 0, answered_yaw_rate_radps = 0;
  // What the controller steers for (vehicle::HelmOutput::intended_velocity): physics passes it
  // on in the boat's next state for the other boats.
  bool has_intent = false;
  double intent_vx_mps = 0, intent_vy_mps = 0;
};

// physics -> boats: the measured true wind (one writer, one instance).
struct Wind {
  std::uint64_t stamp_ns = 0;
  double from_rad = 0;  // direction the wind blows FROM, CCW from east
  double speed_mps = 0;
};

// physics -> everyone: the simulation clock. In lock-step mode a step's clock sample comes
// before its states.
enum class ClockMode : std::uint8_t { kRealTime = 0, kScaled = 1, kLockStep = 2 };
struct SimClock {
  std::uint64_t stamp_ns = 0;
  std::uint64_t step = 0;
  std::uint64_t period_ns = 100'000'000;  // control period
  ClockMode mode = ClockMode::kLockStep;
  bool finished = false;  // the run is over: services may exit
};

enum class ContactSource : std::uint8_t { kScripted = 0, kAis = 1, kFleet = 2 };
struct Contact {
  std::string contact_id;  // MMSI digits, a scripted obstacle's name, or a fleet vehicle id
  ContactSource source = ContactSource::kScripted;
  std::string name;        // ship name or label, may be empty
  double x_m = 0, y_m = 0;
  double course_rad = 0;   // over ground, CCW from east
  double speed_mps = 0;
  double radius_m = 1;     // half its size
  std::uint64_t seen_ns = 0;  // time of the report it comes from
  bool stale = false;
};

// ais -> everyone: every contact at one instant (one list per step in lock-step), keyed by the
// publishing source so several broadcasters may coexist. More contacts than one sample carries
// go out as several pages of the same step; what no page carries is counted in `overflow`.
struct ContactList {
  std::string source_id;
  std::uint64_t stamp_ns = 0;
  std::uint64_t step = 0;
  std::vector<Contact> contacts;
  std::uint16_t page = 0;   // 0-based
  std::uint16_t pages = 1;  // of this source's step
  std::uint32_t overflow = 0;
  // A boat's own list (vf_boat_contacts, in its partition): its id; "" on the list of every
  // contact (vf_contacts). The contact range (scenario ais.range_m; 0: none): a boat hears only
  // the reports within it, and its own list holds those. On both topics, so that a reader of
  // every contact (the view) cuts a boat's picture as the boat does.
  std::string recipient_id;
  double range_m = 0;
};

// shore -> boat; reliable + transient local, so a late or restarted boat gets it. Keyed by
// vehicle_id; a higher revision replaces a lower one.
struct Mission {
  std::string vehicle_id;
  std::uint32_t revision = 0;
  mission::MissionSpec spec;  // the phases of field trees and the failsafes, as parsed (common/mission/)
  // Where the boat stood, as its status last said (the shore keeps it on the mission's transient-
  // local sample, alive when the boat's own writer died with it): a restarted boat goes on there.
  mission::ResumePoint resume;
};

enum class BoatMode : std::uint8_t { kIdle = 0, kAuto = 1, kStopped = 2, kHome = 3, kAborted = 4 };

// boat -> shore: what the boat is doing; also the mission acknowledgement. Keyed by vehicle_id.
struct BoatStatus {
  std::string vehicle_id;
  std::uint64_t stamp_ns = 0;
  std::uint32_t mission_revision = 0;  // the active mission (0: none)
  std::string mission_name;
  std::string phase;
  BoatMode mode = BoatMode::kIdle;
  double desired_heading_rad = 0;
  double field_x = 0, field_y = 0;  // the field vector at the boat
  std::string nearest_contact;
  double nearest_contact_m = -1;     // -1: none
  std::uint32_t rejected_revision = 0;  // the last mission refused (0: none)
  std::string rejection;                // and why
  std::uint64_t instance = 0;        // drawn at the process's start: two boats claiming one id differ
  bool id_claimed = false;           // the process has held the id through its claim window
  std::uint64_t mission_digest = 0;  // of the active mission's spec (mission_digest.hpp; 0: none)
  // Where it stands in its mission (mission::ResumePoint's fields).
  std::uint32_t phase_index = 0;
  std::uint64_t phase_since_ns = 0;
  std::vector<double> bound;
  bool motor_stopped = false;
  std::string failsafe;  // the failsafe in force, e.g. "lost_shore" ("": none)
  std::uint64_t failsafe_since_ns = 0;
  std::uint64_t command_sequence = 0;  // the last fleet command received: the shore's acknowledgement (0: none)
  std::string dead_end;                // the dead end it is in (common/mission/dead_end.hpp; "": none)
};

// "I am here", every second of wall time (the shore station's: a boat's lost-shore failsafe
// listens for it). Keyed by the sender's role.
struct Heartbeat {
  std::string source;
  std::uint64_t sequence = 0;
  std::uint64_t wall_ns = 0;
};

// shore -> boats. target "*" addresses every boat.
enum class FleetCommandKind : std::uint8_t { kStop = 0, kResume = 1, kReturnHome = 2, kAbort = 3, kOperator = 4 };
struct FleetCommand {
  std::string target;
  // Unique per command (the shore draws it); a command resent until acknowledged keeps it, and
  // a boat applies each sequence once.
  std::uint64_t sequence = 0;
  FleetCommandKind kind = FleetCommandKind::kStop;
  std::string argument;  // kOperator: the command name transitions wait for
};

// Events anyone may publish: physics (collisions, its watchdog), boats (phase changes,
// rejections, failsafes), the launcher (a process died or was restarted).
enum class EventKind : std::uint8_t {
  kCollision = 0, kPhaseChange = 1, kMissionRejected = 2, kMissionAccepted = 3, kInfo = 4,
  kProcessFault = 5,       // subject: the process; other: the cause
  kProcessRestarted = 6,   // subject: the process
  kFailsafeEntered = 7,    // subject: the boat; other: the failsafe (lost_shore, stale_contacts, ...)
  kFailsafeExited = 8,
  kWatchdog = 9,           // physics took over a silent controller's hull (motor stopped, sheet eased)
  kDeadEnd = 10,           // subject: the boat; other: the dead end (stalled, in_irons, ...); detail: why
};
inline constexpr EventKind kLastEventKind = EventKind::kDeadEnd;
struct Event {
  std::uint64_t stamp_ns = 0;
  EventKind kind = EventKind::kInfo;
  std::string source;   // who reports it
  std::string subject;  // vehicle concerned
  std::string other;    // the other party (collision), the new phase, ...
  std::string detail;
  double x_m = 0, y_m = 0;
};

}  // namespace vfleet::msgs
