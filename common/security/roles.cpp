#include "common/security/roles.hpp"

#include <algorithm>

#include "common/msgs/names.hpp"
#include "common/transport/topics.hpp"

namespace vfleet::security {
namespace {

using namespace transport;

std::string Name(std::string_view topic) { return std::string(topic); }

}  // namespace

std::string BoatIdOf(std::string_view role) {
  constexpr std::string_view kPrefix = "boat-";
  return role.substr(0, kPrefix.size()) == kPrefix ? std::string(role.substr(kPrefix.size())) : std::string();
}

Result<Grant> GrantOf(std::string_view role) {
  if (role == "shore") {
    // It reads the missions too: another shore's push, once acknowledged, it keeps on the wire.
    return Grant{{Name(kMissionTopic.name), Name(kFleetCommandTopic.name), Name(kShoreHeartbeatTopic.name)},
                 {Name(kRunStateTopic.name), Name(kMissionTopic.name)},
                 {},
                 {{Name(kBoatStatusTopic.name), "*"}}};
  }
  if (role == "physics") {
    return Grant{{Name(kVehicleStateTopic.name), Name(kFleetStateTopic.name), Name(kSimClockTopic.name),
                  Name(kRunStateTopic.name), Name(kWindTopic.name), Name(kPhysicsHeartbeatTopic.name)},
                 {Name(kContactListTopic.name)},
                 {{Name(kEventTopic.name), Name(kPhysicsSource)}},
                 {{Name(kActuatorCommandTopic.name), "*"}, {Name(kBoatStatusTopic.name), "*"}}};
  }
  if (role == "ais") {
    // Every boat's own contact lists, each in the boat's partition.
    return Grant{{Name(kContactListTopic.name)},
                 {Name(kFleetStateTopic.name), Name(kRunStateTopic.name), Name(kSimClockTopic.name)},
                 {{Name(kBoatContactsTopic.name), "*"}},
                 {}};
  }
  if (role == "launch") {
    return Grant{{},
                 {Name(kContactListTopic.name), Name(kFleetStateTopic.name), Name(kRunStateTopic.name)},
                 {{Name(kEventTopic.name), Name(kLauncherSource)}},
                 {{Name(kBoatStatusTopic.name), "*"}, {Name(kEventTopic.name), "*"}}};
  }
  if (role == "observer") {  // every topic, read only: recorders and viewers
    Grant g;
    ForEachTopic([&](const auto& topic) {
      if (PartitionedByKey(topic.name)) g.subscribe_in.push_back({Name(topic.name), "*"});
      else if (std::find(g.subscribe.begin(), g.subscribe.end(), Name(topic.name)) == g.subscribe.end()) g.subscribe.push_back(Name(topic.name));
    });
    return g;
  }
  const std::string id = BoatIdOf(role);
  if (!id.empty()) {
    if (!msgs::ValidBoatId(id)) {
      return Error{std::string(role), "'" + id + "' is not a boat id (" + std::string(msgs::kBoatIdRule) + ")"};
    }
    // Its own partition only, for its commands, its status and its events; it reads statuses
    // there to find another process claiming its id, and its own contact lists.
    return Grant{{},
                 {Name(kContactListTopic.name), Name(kFleetCommandTopic.name), Name(kFleetStateTopic.name),
                  Name(kMissionTopic.name), Name(kPhysicsHeartbeatTopic.name), Name(kRunStateTopic.name),
                  Name(kShoreHeartbeatTopic.name), Name(kWindTopic.name)},
                 {{Name(kActuatorCommandTopic.name), id}, {Name(kBoatStatusTopic.name), id}, {Name(kEventTopic.name), id}},
                 {{Name(kBoatStatusTopic.name), id}, {Name(kBoatContactsTopic.name), id}}};
  }
  return Error{std::string(role), "unknown role (expected shore, physics, ais, launch, observer or boat-ID)"};
}

bool Grant::Allows(std::string_view topic, std::string_view partition, bool publish_it) const {
  if (partition.empty()) {
    for (const auto& t : publish_it ? publish : subscribe) {
      if (t == topic) return true;
    }
    return false;
  }
  for (const auto& t : publish_it ? publish_in : subscribe_in) {
    if (t.topic == topic && (t.partition == "*" || t.partition == partition)) return true;
  }
  return false;
}

std::vector<std::string> FleetRoles(const std::vector<std::string>& boat_ids) {
  std::vector<std::string> roles = {"shore", "physics", "ais", "launch", "observer"};
  for (const auto& id : boat_ids) roles.push_back("boat-" + id);
  return roles;
}

}  // namespace vfleet::security
