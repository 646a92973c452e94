#pragma once
// Who may do what on a secure fleet: one DDS identity per process role, and the topics each role
// publishes and subscribes. The single source of the permissions vfleet-keys signs; every role
// subscribes only to what it uses.
//
//   shore     missions and fleet commands (and its heartbeat); reads the boats' statuses
//   physics   vehicle and fleet states, wind, clock, run state, its heartbeat, events
//   ais       contact lists
//   launch    events (faults); reads what it records
//   boat-ID   its commands, its status and its events; reads what its controller needs
//
// DDS permissions restrict topics (and partitions), not instance keys: a boat identity may write
// a status or a command under another boat's id. Receivers that care check the id they expect.

#include <string>
#include <string_view>
#include <vector>

#include "common/core/result.hpp"

namespace vfleet::security {

// The domains a keystore's documents cover: Cyclone DDS 0.10 refuses ids above 230 in them.
inline constexpr int kMaxSecureDomain = 230;

struct Grant {
  std::vector<std::string> publish;    // topic names
  std::vector<std::string> subscribe;
};

// The grant of a role: shore, physics, ais, launch or boat-ID (ID a valid boat id).
Result<Grant> GrantOf(std::string_view role);

// The roles of a fleet: the four services, then boat-ID for every boat, in the given order.
std::vector<std::string> FleetRoles(const std::vector<std::string>& boat_ids);

// "boat-m1" -> "m1"; "" for the other roles.
std::string BoatIdOf(std::string_view role);

}  // namespace vfleet::security
