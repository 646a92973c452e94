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
  // AUTOMATIC liveliness with this lease (0: the vendor's default, infinite): a reader hears that
  // a writer's process is gone within it (Reader::alive_writers), long before the participant's
  // own lease of 10 to 20 s (docs/dds.md §6).
  int liveliness_lease_ms = 0;
  // A writer that waits for its readers' acknowledgements (a lock-step replayer) asks for them
  // within milliseconds rather than at the fleet's 100 ms heartbeat (Fast DDS; Cyclone's writers
  // already ask as soon as they hold unacknowledged data).
  bool prompt_acknowledgments = false;
};

// A topic, and the DDS partition its endpoints join ("": the default one). Only endpoints of the
// same partition match; a reader in kAnyPartition matches every named one. Secure fleets grant a
// boat its actuator commands and its status in its own partition only
// (common/security/roles.hpp), so that a boat cannot command another's hull or speak for it.
template <typename T>
struct Topic {
  std::string_view name;
  Qos qos;
  std::string_view partition{};
};

// DDS's wildcard: a reader in it hears every partition, but cannot tell which a sample came in.
inline constexpr std::string_view kAnyPartition = "*";

// `topic` in partition `partition` (which must outlive the endpoint's creation).
template <typename T>
constexpr Topic<T> InPartition(const Topic<T>& topic, std::string_view partition) {
  return Topic<T>{topic.name, topic.qos, partition};
}

// The lease of the heartbeats (the shore's and physics', once a second), whose writers' death
// the failsafes act on. Only those: each sample a reader takes of a writer with a lease renews
// a timer (FleetState with one cost lock-step runs a fifth of their speed), and every
// participant with such a writer announces its liveliness to every other twice a lease (a
// fleet of 50 boats doing so for their commands spent more on that than on the commands).
inline constexpr int kLivelinessLeaseMs = 1000;

// Lock-step needs every state, command and clock tick delivered: reliable, and deep enough per
// instance that a burst is not overwritten before the reader takes it. 32 for the states and
// commands: a reader outside the lock-step barrier (the recorder) may fall that many steps
// behind, at 40x real time 80 ms, before it loses one (8 was lost under a secure fleet's
// handshakes on two busy cores). The fleet's states and
// the commands are transient local: a restarted boat gets at once the state it owes an answer
// to, a restarted physics takes the run up from the boats' last answers (they echo the state
// they answer).
inline constexpr Topic<msgs::VehicleState> kVehicleStateTopic{"vf_vehicle_state", {Reliability::kReliable, Durability::kVolatile, 32}};
inline constexpr Topic<msgs::FleetState> kFleetStateTopic{"vf_fleet_state", {Reliability::kReliable, Durability::kTransientLocal, 32}};
inline constexpr Topic<msgs::ActuatorCommand> kActuatorCommandTopic{"vf_actuator_command", {Reliability::kReliable, Durability::kTransientLocal, 32}};
inline constexpr Topic<msgs::SimClock> kSimClockTopic{"vf_sim_clock", {Reliability::kReliable, Durability::kTransientLocal, 1}};
// The run's start and end (finished = true), for processes that need no per-step clock.
inline constexpr Topic<msgs::SimClock> kRunStateTopic{"vf_run_state", {Reliability::kReliable, Durability::kTransientLocal, 1}};
inline constexpr Topic<msgs::Wind> kWindTopic{"vf_wind", {Reliability::kReliable, Durability::kTransientLocal, 1}};
// Contacts: transient local, so that a restarted boat or physics finds the lists of the steps
// published before it came up (the broadcaster publishes a step ahead, in pages).
inline constexpr Topic<msgs::ContactList> kContactListTopic{"vf_contacts", {Reliability::kReliable, Durability::kTransientLocal, 16}};
// A boat's own contact lists, when the scenario gives the contacts a range (ais.range_m): the
// broadcaster cuts each boat a list of the reports near it and sends it in the boat's partition,
// so that a boat's cost follows the traffic near it, not all of it. vf_contacts still carries
// every contact, for physics, the launcher and the viewers.
inline constexpr Topic<msgs::ContactList> kBoatContactsTopic{"vf_boat_contacts", kContactListTopic.qos};
// Missions: a late or restarted boat must get its mission.
inline constexpr Topic<msgs::Mission> kMissionTopic{"vf_mission", {Reliability::kReliable, Durability::kTransientLocal, 1}};
// Every boat's writer, read by the shore, physics and the recorder; a boat reads it only while
// it claims its id (boat_node.hpp): 50 boats reading each other's would be 2,500 reliable pairs.
inline constexpr Topic<msgs::BoatStatus> kBoatStatusTopic{"vf_boat_status", {Reliability::kReliable, Durability::kTransientLocal, 1}};
inline constexpr Topic<msgs::FleetCommand> kFleetCommandTopic{"vf_fleet_command", {Reliability::kReliable, Durability::kVolatile, 16}};
// The shore station's and physics' heartbeats (every second, wall time), a topic each so that
// the liveliness of each is the middleware's to tell: the boats' lost-shore and stale-state
// failsafes.
inline constexpr Topic<msgs::Heartbeat> kShoreHeartbeatTopic{"vf_heartbeat", {Reliability::kReliable, Durability::kVolatile, 1, kLivelinessLeaseMs}};
inline constexpr Topic<msgs::Heartbeat> kPhysicsHeartbeatTopic{"vf_physics_heartbeat", {Reliability::kReliable, Durability::kVolatile, 1, kLivelinessLeaseMs}};
// A boat's actuator commands travel in its own partition (its id): a secure fleet's permissions
// let boat-ID write commands there only, and physics reads each boat's partition on its own.
// `boat_id` must outlive the endpoint's creation.
inline constexpr Topic<msgs::ActuatorCommand> CommandTopicOf(std::string_view boat_id) {
  return InPartition(kActuatorCommandTopic, boat_id);
}
// A boat's status likewise: boat-ID writes it in partition ID; whoever acts on statuses (physics,
// the shore, the launcher) reads each boat's partition on its own (partition_readers.hpp).
inline constexpr Topic<msgs::BoatStatus> StatusTopicOf(std::string_view boat_id) {
  return InPartition(kBoatStatusTopic, boat_id);
}
// A boat's own contact lists likewise: the broadcaster writes them in partition ID.
inline constexpr Topic<msgs::ContactList> BoatContactsTopicOf(std::string_view boat_id) {
  return InPartition(kBoatContactsTopic, boat_id);
}

// Events: transient local (last 64 per writer), so a recorder that matches a boat late (a boat
// started late, a slow discovery) still hears its phase changes.
inline constexpr Topic<msgs::Event> kEventTopic{"vf_event", {Reliability::kReliable, Durability::kTransientLocal, 64}};
// Each writer's events travel in the partition of their source: boat-ID's in partition ID,
// physics' in "physics", the launcher's in "launch" (no boat may take a service's name:
// msgs::ValidBoatId). A secure fleet's permissions let each identity write in its own only, so a
// boat cannot report a collision as physics, nor a phase as another boat.
inline constexpr Topic<msgs::Event> EventTopicOf(std::string_view source) { return InPartition(kEventTopic, source); }
// The event sources of the two services that write events.
inline constexpr std::string_view kPhysicsSource = "physics";
inline constexpr std::string_view kLauncherSource = "launch";

}  // namespace vfleet::transport

namespace vfleet::transport {

// Every topic above, once, for what handles them all (the recorder, the replayer): f(topic).
template <typename F>
void ForEachTopic(F&& f) {
  f(kVehicleStateTopic);
  f(kFleetStateTopic);
  f(kActuatorCommandTopic);
  f(kSimClockTopic);
  f(kRunStateTopic);
  f(kWindTopic);
  f(kContactListTopic);
  f(kBoatContactsTopic);
  f(kMissionTopic);
  f(kBoatStatusTopic);
  f(kFleetCommandTopic);
  f(kShoreHeartbeatTopic);
  f(kPhysicsHeartbeatTopic);
  f(kEventTopic);
}

// Topics whose samples travel in the partition one of their members names (CommandTopicOf,
// StatusTopicOf, EventTopicOf, BoatContactsTopicOf): that member's name, or empty for the others.
constexpr std::string_view PartitionKeyField(std::string_view topic_name) {
  if (topic_name == kActuatorCommandTopic.name || topic_name == kBoatStatusTopic.name) return "vehicle_id";
  if (topic_name == kEventTopic.name) return "source";
  if (topic_name == kBoatContactsTopic.name) return "recipient_id";
  return {};
}
constexpr bool PartitionedByKey(std::string_view topic_name) { return !PartitionKeyField(topic_name).empty(); }
// The partition a sample of such a topic travels in (the member PartitionKeyField names).
inline const std::string& PartitionKeyOf(const msgs::ActuatorCommand& c) { return c.vehicle_id; }
inline const std::string& PartitionKeyOf(const msgs::BoatStatus& s) { return s.vehicle_id; }
inline const std::string& PartitionKeyOf(const msgs::Event& e) { return e.source; }
inline const std::string& PartitionKeyOf(const msgs::ContactList& l) { return l.recipient_id; }

}  // namespace vfleet::transport
