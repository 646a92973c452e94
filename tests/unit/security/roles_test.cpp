// Who may publish what on a secure fleet (common/security/roles.hpp): the permissions vfleet-keys
// signs come from these grants, so each rule of the security issue is checked here.
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>

#include "common/security/roles.hpp"
#include "common/transport/topics.hpp"

namespace vfleet::security {
namespace {

bool Has(const std::vector<std::string>& topics, std::string_view topic) {
  return std::find(topics.begin(), topics.end(), std::string(topic)) != topics.end();
}

std::set<std::string> Publishers(std::string_view topic) {
  std::set<std::string> out;
  for (const auto& role : FleetRoles({"m1", "s1"})) {
    if (Has(GrantOf(role)->publish, topic)) out.insert(role);
  }
  return out;
}

TEST_CASE("only the shore publishes missions and fleet commands", "[security]") {
  CHECK(Publishers(transport::kMissionTopic.name) == std::set<std::string>{"shore"});
  CHECK(Publishers(transport::kFleetCommandTopic.name) == std::set<std::string>{"shore"});
  CHECK(Publishers(transport::kShoreHeartbeatTopic.name) == std::set<std::string>{"shore"});
}

TEST_CASE("only physics publishes states, wind, clock and run state, only ais contact lists", "[security]") {
  for (auto topic : {transport::kVehicleStateTopic.name, transport::kFleetStateTopic.name, transport::kWindTopic.name,
                     transport::kSimClockTopic.name, transport::kRunStateTopic.name,
                     transport::kPhysicsHeartbeatTopic.name}) {
    INFO(topic);
    CHECK(Publishers(topic) == std::set<std::string>{"physics"});
  }
  CHECK(Publishers(transport::kContactListTopic.name) == std::set<std::string>{"ais"});
}

TEST_CASE("a boat's own contact lists: the broadcaster writes them in the boat's partition, only that boat reads them",
          "[security]") {
  const std::string lists(transport::kBoatContactsTopic.name);
  CHECK(transport::BoatContactsTopicOf("m1").partition == "m1");
  CHECK(transport::PartitionKeyField(lists) == "recipient_id");
  CHECK(GrantOf("ais")->Allows(lists, "m1", true));
  CHECK(GrantOf("ais")->Allows(lists, "s1", true));
  CHECK_FALSE(GrantOf("ais")->Allows(lists, "", true));
  CHECK(GrantOf("boat-m1")->Allows(lists, "m1", false));
  CHECK_FALSE(GrantOf("boat-m1")->Allows(lists, "s1", false));
  CHECK_FALSE(GrantOf("boat-m1")->Allows(lists, "m1", true));
  CHECK_FALSE(GrantOf("physics")->Allows(lists, "m1", true));
}

TEST_CASE("a boat commands only its own hull: its commands in its own partition, read there by physics alone",
          "[security]") {
  const std::string commands(transport::kActuatorCommandTopic.name);
  CHECK(Publishers(commands).empty());  // nobody in the default partition
  const Grant m1 = GrantOf("boat-m1").value();
  CHECK(m1.Allows(commands, "m1", true));
  CHECK_FALSE(m1.Allows(commands, "s1", true));
  CHECK_FALSE(m1.Allows(commands, "m1", false));
  CHECK(GrantOf("physics")->Allows(commands, "m1", false));
  CHECK(GrantOf("physics")->Allows(commands, "s1", false));
  CHECK_FALSE(GrantOf("physics")->Allows(commands, "m1", true));
  CHECK_FALSE(GrantOf("shore")->Allows(commands, "m1", true));
  // The partition is the boat's id, as the transport names it.
  CHECK(transport::CommandTopicOf("m1").partition == "m1");
  CHECK(m1.Allows(transport::kMissionTopic.name, "", false));
}

TEST_CASE("a boat speaks only for itself: its status in its own partition, read there by who acts on it",
          "[security]") {
  const std::string status(transport::kBoatStatusTopic.name);
  CHECK(Publishers(status).empty());  // nobody in the default partition
  const Grant m1 = GrantOf("boat-m1").value();
  CHECK(m1.Allows(status, "m1", true));
  CHECK_FALSE(m1.Allows(status, "s1", true));
  // It hears its own partition only: another process claiming its id writes there.
  CHECK(m1.Allows(status, "m1", false));
  CHECK_FALSE(m1.Allows(status, "s1", false));
  for (const char* reader : {"physics", "shore", "launch", "observer"}) {
    INFO(reader);
    CHECK(GrantOf(reader)->Allows(status, "m1", false));
    CHECK(GrantOf(reader)->Allows(status, "s1", false));
    CHECK_FALSE(GrantOf(reader)->Allows(status, "m1", true));
  }
  CHECK_FALSE(GrantOf("ais")->Allows(status, "m1", false));
  CHECK(transport::StatusTopicOf("m1").partition == "m1");
}

TEST_CASE("each writer's events in its own partition: no boat writes as physics, the launcher or another boat",
          "[security]") {
  const std::string events(transport::kEventTopic.name);
  CHECK(Publishers(events).empty());  // nobody in the default partition
  const Grant m1 = GrantOf("boat-m1").value();
  CHECK(m1.Allows(events, "m1", true));
  for (const char* other : {"s1", "physics", "launch"}) {
    INFO(other);
    CHECK_FALSE(m1.Allows(events, other, true));
  }
  CHECK(GrantOf("physics")->Allows(events, "physics", true));
  CHECK_FALSE(GrantOf("physics")->Allows(events, "m1", true));
  CHECK(GrantOf("launch")->Allows(events, "launch", true));
  CHECK_FALSE(GrantOf("launch")->Allows(events, "physics", true));
  CHECK(GrantOf("launch")->Allows(events, "m1", false));
  CHECK(GrantOf("launch")->Allows(events, "physics", false));
  // The partitions are the sources the services write (transport::EventTopicOf).
  CHECK(transport::EventTopicOf(transport::kPhysicsSource).partition == "physics");
  CHECK(transport::EventTopicOf(transport::kLauncherSource).partition == "launch");
  CHECK(transport::PartitionKeyField(events) == "source");
}

TEST_CASE("the observer reads every topic, every boat's commands included, and publishes nothing", "[security]") {
  const Grant g = GrantOf("observer").value();
  CHECK(g.publish.empty());
  CHECK(g.publish_in.empty());
  transport::ForEachTopic([&](const auto& topic) {
    INFO(topic.name);
    if (transport::PartitionedByKey(topic.name)) {
      CHECK(g.Allows(topic.name, "m1", false));
      CHECK_FALSE(g.Allows(topic.name, "m1", true));
    } else {
      CHECK(g.Allows(topic.name, "", false));
      CHECK_FALSE(g.Allows(topic.name, "", true));
    }
  });
  CHECK(Publishers(transport::kMissionTopic.name).count("observer") == 0);
}

TEST_CASE("roles are named exactly, and a boat role needs a valid boat id", "[security]") {
  CHECK_FALSE(GrantOf("Shore").ok());
  CHECK_FALSE(GrantOf("boat-").ok());
  CHECK_FALSE(GrantOf("boat-this-id-is-too-long").ok());
  // A service's name is no boat id: boat-physics would write in physics' partition.
  for (const char* service : {"boat-shore", "boat-physics", "boat-ais", "boat-launch", "boat-observer"}) {
    INFO(service);
    const auto g = GrantOf(service);
    REQUIRE_FALSE(g.ok());
    CHECK(ToString(g.errors()).find("none of shore, physics") != std::string::npos);
  }
  CHECK(GrantOf("boat-physics2").ok());
  CHECK(BoatIdOf("boat-m1") == "m1");
  CHECK(BoatIdOf("shore").empty());
  CHECK(FleetRoles({"a"}) == std::vector<std::string>{"shore", "physics", "ais", "launch", "observer", "boat-a"});
}

}  // namespace
}  // namespace vfleet::security
