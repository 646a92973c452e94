#pragma once
// Who may do what on a secure fleet: one DDS identity per process role, and the topics each role
// publishes and subscribes. The single source of the permissions vfleet-keys signs; every role
// subscribes only to what it uses.
//
//   shore     missions and fleet commands (and its heartbeat); reads the boats' statuses
//   physics   vehicle and fleet states, wind, clock, run state, its heartbeat, its events
//   ais       contact lists
//   launch    its events (faults); reads what it records
//   boat-ID   its commands, its status and its events; reads what its controller needs
//   observer  nothing; reads every topic (vfleet-record, viewers)
//
// DDS permissions restrict topics and partitions, not instance keys. So what a boat writes
// travels in its own partition (transport::CommandTopicOf, StatusTopicOf, EventTopicOf): boat-ID
// may command only ID's hull and speak only as ID, and a reader that acts on it (physics, the
// shore, the launcher) drops a sample in ID's partition that names another writer. Physics' and
// the launcher's events go in partitions "physics" and "launch", which no boat id may be
// (msgs::ValidBoatId): a boat cannot report a collision in physics' name.

#include <string>
#include <string_view>
#include <vector>

#include "common/core/result.hpp"

namespace vfleet::security {

// The domains a keystore's documents cover: Cyclone DDS 0.10 refuses ids above 230 in them.
inline constexpr int kMaxSecureDomain = 230;

// A topic in a partition other than the default; "*" is any partition.
struct PartitionedTopic {
  std::string topic, partition;
};

struct Grant {
  std::vector<std::string> publish;    // topic names, in the default partition
  std::vector<std::string> subscribe;
  std::vector<PartitionedTopic> publish_in;
  std::vector<PartitionedTopic> subscribe_in;

  // Whether the grant lets `topic` in `partition` ("" the default one) be published or read.
  bool Allows(std::string_view topic, std::string_view partition, bool publish) const;
};

// The grant of a role: shore, physics, ais, launch, observer or boat-ID (ID a valid boat id).
Result<Grant> GrantOf(std::string_view role);

// The roles of a fleet: the four services and the observer, then boat-ID for every boat, in the
// given order.
std::vector<std::string> FleetRoles(const std::vector<std::string>& boat_ids);

// "boat-m1" -> "m1"; "" for the other roles.
std::string BoatIdOf(std::string_view role);

}  // namespace vfleet::security
