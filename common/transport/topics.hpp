#pragma once
// Every topic of the system, once: its name, its message type and its QoS. Backends read this
// table; services name topics only through it.

#include <string_view>

#include "common/msgs/messages.hpp"

namespace vfleet::transport {

enum class Reliability { kBestEffort, kReliable };
enum class Durability { kVolatile, kTransientLocal };

struct Qos {
  Reliability reliability = Reliability::kReliable;
  Durability durability = Durability::kVolatile;
  int history_depth = 1;  // KEEP_LAST depth per instance
};

template <typename T>
struct Topic {
  std::string_view name;
  Qos qos;
};

// Lock-step needs every state, command and clock tick delivered: reliable, and deep enough per
// instance that a burst is not overwritten before the reader takes it.
inline constexpr Topic<msgs::VehicleState> kVehicleStateTopic{"vf_vehicle_state", {Reliability::kReliable, Durability::kVolatile, 8}};
inline constexpr Topic<msgs::FleetState> kFleetStateTopic{"vf_fleet_state", {Reliability::kReliable, Durability::kVolatile, 8}};
inline constexpr Topic<msgs::ActuatorCommand> kActuatorCommandTopic{"vf_actuator_command", {Reliability::kReliable, Durability::kVolatile, 8}};
inline constexpr Topic<msgs::SimClock> kSimClockTopic{"vf_sim_clock", {Reliability::kReliable, Durability::kTransientLocal, 1}};
// The run's start and end (finished = true), for processes that need no per-step clock.
inline constexpr Topic<msgs::SimClock> kRunStateTopic{"vf_run_state", {Reliability::kReliable, Durability::kTransientLocal, 1}};
inline constexpr Topic<msgs::Wind> kWindTopic{"vf_wind", {Reliability::kReliable, Durability::kTransientLocal, 1}};
inline constexpr Topic<msgs::ContactList> kContactListTopic{"vf_contacts", {Reliability::kReliable, Durability::kVolatile, 8}};
// Missions: a late or restarted boat must get its mission.
inline constexpr Topic<msgs::Mission> kMissionTopic{"vf_mission", {Reliability::kReliable, Durability::kTransientLocal, 1}};
inline constexpr Topic<msgs::BoatStatus> kBoatStatusTopic{"vf_boat_status", {Reliability::kReliable, Durability::kTransientLocal, 1}};
inline constexpr Topic<msgs::FleetCommand> kFleetCommandTopic{"vf_fleet_command", {Reliability::kReliable, Durability::kVolatile, 16}};
// Events: transient local (last 64 per writer), so a recorder that matches a boat late (a boat
// started late, a slow discovery) still hears its phase changes.
inline constexpr Topic<msgs::Event> kEventTopic{"vf_event", {Reliability::kReliable, Durability::kTransientLocal, 64}};

}  // namespace vfleet::transport
