#pragma once
// A mission as a plain value: named phases, each a field tree (a field::FieldSpec) with its
// transitions and bindings. It is what a mission file parses into (mission_yaml.hpp), what
// ValidateMission checks (once, with one set of checks, by the shore before it sends and by the
// boat when it receives: validate_mission.hpp), what the wire carries (msgs::Mission holds one;
// only the transport backends convert it) and what the controller runs (controller.hpp).
// The file format is docs/conventions.md, "Mission files".

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/field/spec.hpp"

namespace vfleet::mission {

// The wire's bounds on a mission (idl/vfleet.idl); ValidateMission refuses a mission beyond
// them, so a mission that validates is one the wire carries.
inline constexpr std::size_t kMaxNameLength = 31;  // mission, phase, contact, command names
inline constexpr std::size_t kMaxPhases = 32;
inline constexpr std::size_t kMaxTransitions = 16;  // per phase
inline constexpr std::size_t kMaxPolygon = 32;      // vertices
inline constexpr std::size_t kMaxBindings = 16;     // per phase
inline constexpr std::size_t kMaxFailsafes = 4;

// Conditions of a transition. Parameters by kind:
//  kWithinRadius     x, y, radius_m: the boat is within radius_m of (x, y)
//  kContactInPolygon polygon, contact_id (empty: any contact)
//  kOutsidePolygonBy polygon, distance_m: the boat is outside the polygon by more than distance_m
//  kTimeInPhase      seconds
//  kOperatorCommand  command name (see msgs::FleetCommand), e.g. "resume"
//  kClosestApproach  contact_id (empty: any contact), radius_m, seconds: at the courses and speeds
//                    of now, the contact will pass within radius_m of the boat in at most seconds
//                    (or is within radius_m already); mission files write it
//                    cpa {contact, within_m, before_s}
//  kDeadEnd          command (the dead end's kind, empty: any), seconds: the boat has been in a
//                    dead end (dead_end.hpp) for at least seconds; mission files write it
//                    dead_end {kind, for_s}
// The values are the wire's: append, never renumber.
enum class ConditionKind : std::uint8_t {
  kWithinRadius = 0, kContactInPolygon = 1, kOutsidePolygonBy = 2, kTimeInPhase = 3, kOperatorCommand = 4,
  kClosestApproach = 5, kDeadEnd = 6
};
inline constexpr ConditionKind kLastConditionKind = ConditionKind::kDeadEnd;

struct Point2 {
  double x = 0, y = 0;
};

struct Transition {
  ConditionKind condition = ConditionKind::kTimeInPhase;
  double x = 0, y = 0, radius_m = 0, distance_m = 0, seconds = 0;
  std::vector<Point2> polygon;
  std::string contact_id;
  std::string command;
  std::string target_phase;  // empty: stay (only actions)
  bool stop_motor = false;   // action on firing
};

// A parameter computed when a phase starts: it sets parameter `param` (0 or 1, the order of
// common/field/kinds.hpp) of node `node` of the phase's tree (written `$name` in the file).
//  kContactCourseDeg: the course of contact_id in degrees, plus offset_deg
//  kBearingToContactDeg: the bearing from the boat to contact_id in degrees, plus offset_deg
//  kContactX / kContactY: the contact's position in metres, plus offset (offset_deg)
enum class BindingKind : std::uint8_t { kContactCourseDeg = 0, kBearingToContactDeg = 1, kContactX = 2, kContactY = 3 };
inline constexpr BindingKind kLastBindingKind = BindingKind::kContactY;

struct Binding {
  std::string name;
  BindingKind kind = BindingKind::kContactCourseDeg;
  std::string contact_id;
  double offset_deg = 0;
  std::uint16_t node = 0;
  std::uint8_t param = 0;
};

struct PhaseSpec {
  std::string name;
  field::FieldSpec field;  // placeholders where bindings go
  std::vector<Transition> transitions;
  std::vector<Binding> bindings;
  bool stop_motor = false;  // the motor is stopped while in this phase
};

// What a boat does when an input it depends on goes silent (the boat measures the silence on its
// own clock; docs/conventions.md, "Mission files"):
//  kLostShore      no heartbeat from the shore station for after_s
//  kStaleContacts  the newest contact list is after_s older than the boat's state (meanwhile
//                  contacts are carried on along their course and speed, grown with their age)
//  kStaleState     no state of its own for after_s (only kHalt: motor stopped, sheet eased)
// The values are the wire's: append, never renumber.
enum class FailsafeTrigger : std::uint8_t { kLostShore = 0, kStaleContacts = 1, kStaleState = 2 };
inline constexpr FailsafeTrigger kLastFailsafeTrigger = FailsafeTrigger::kStaleState;
//  kContinue  carry on with the mission (the failsafe is reported, nothing else)
//  kHalt      stop: motor stopped, sail sheeted in (no state: motor stopped, sheet eased)
//  kPhase     switch to the mission's phase `phase`, any field tree (station keeping, a safe point)
enum class FailsafeAction : std::uint8_t { kContinue = 0, kHalt = 1, kPhase = 2 };
inline constexpr FailsafeAction kLastFailsafeAction = FailsafeAction::kPhase;

struct Failsafe {
  FailsafeTrigger trigger = FailsafeTrigger::kLostShore;
  double after_s = 0;
  FailsafeAction action = FailsafeAction::kHalt;
  std::string phase;   // kPhase
  bool resume = true;  // once the input is back, return to the phase it interrupted
};

struct MissionSpec {
  std::string name;
  std::vector<PhaseSpec> phases;  // phases[0] starts
  // The declared failsafes, at most one per trigger; the triggers not declared get the defaults
  // of EffectiveFailsafes (validate_mission.hpp).
  std::vector<Failsafe> failsafes;
};

// Where a boat stands in its mission: enough for a restarted boat to go on where it was.
struct ResumePoint {
  bool valid = false;
  std::uint32_t phase_index = 0;
  std::uint64_t phase_since_ns = 0;  // when the phase was entered, simulated time
  std::vector<double> bound;         // the values its bindings computed, in binding order
  bool motor_stopped = false;        // a transition's stop_motor action has fired in the phase
};

}  // namespace vfleet::mission
