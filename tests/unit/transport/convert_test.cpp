// The Fast DDS backend's conversions: every message survives msgs -> wire -> (CDR bytes ->) wire
// -> msgs unchanged, values beyond a wire bound are refused with the field named, and received
// samples with impossible values are rejected.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "common/transport/fastdds/wire_types.hpp"
#include "tests/unit/transport/sample_messages.hpp"

namespace vfleet::transport::test {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using fastdds::FromWire;
using fastdds::ToWire;
using fastdds::WireOf;

template <typename T>
std::string Problems(const Result<T>& result) {
  return result.ok() ? std::string("(no error)") : ToString(result.errors());
}

// Serializes with the generated type support and reads the bytes back, as Fast DDS does.
template <typename Wire, typename PubSubType>
Wire ThroughCdr(const Wire& in) {
  PubSubType type;
  Wire copy = in;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&copy)());
  REQUIRE(type.serialize(&copy, &payload));
  Wire out;
  REQUIRE(type.deserialize(&payload, &out));
  return out;
}

template <typename T>
void CheckRoundTrip(const T& value) {
  using Wire = typename WireOf<T>::Type;
  auto wire = ToWire(value);
  REQUIRE(wire.ok());
  const Wire received = ThroughCdr<Wire, typename WireOf<T>::PubSubType>(*wire);
  CHECK(received == *wire);
  auto back = FromWire(received);
  INFO(Problems(back));
  REQUIRE(back.ok());
  CHECK(Same(*back, value));
}

TEST_CASE("every message survives msgs -> wire -> CDR -> wire -> msgs unchanged", "[transport][convert]") {
  SECTION("VehicleState") { CheckRoundTrip(SampleVehicleState()); }
  SECTION("ActuatorCommand") { CheckRoundTrip(SampleActuatorCommand()); }
  SECTION("Wind") { CheckRoundTrip(SampleWind()); }
  SECTION("SimClock") { CheckRoundTrip(SampleSimClock()); }
  SECTION("ContactList") { CheckRoundTrip(SampleContactList()); }
  SECTION("Mission") { CheckRoundTrip(SampleMission()); }
  SECTION("BoatStatus") { CheckRoundTrip(SampleBoatStatus()); }
  SECTION("FleetCommand") { CheckRoundTrip(SampleFleetCommand()); }
  SECTION("Event") { CheckRoundTrip(SampleEvent()); }
  SECTION("default-constructed values") {
    CheckRoundTrip(msgs::VehicleState{});
    CheckRoundTrip(msgs::Mission{});
    CheckRoundTrip(msgs::ContactList{});
    CheckRoundTrip(msgs::Event{});
  }
}

TEST_CASE("values exactly at a wire bound are sent", "[transport][convert]") {
  msgs::VehicleState state = SampleVehicleState();
  state.vehicle_id = std::string(msgs::kMaxIdLength, 'v');
  CheckRoundTrip(state);

  msgs::ContactList list = SampleContactList();
  list.contacts.resize(msgs::kMaxContacts, list.contacts.front());
  list.contacts.back().name = std::string(msgs::kMaxNameLength, 'n');
  CheckRoundTrip(list);

  msgs::BoatStatus status = SampleBoatStatus();
  status.rejection = std::string(msgs::kMaxTextLength, 'x');
  CheckRoundTrip(status);
}

TEST_CASE("a string beyond its wire bound is refused, naming the field", "[transport][convert]") {
  msgs::VehicleState state = SampleVehicleState();
  state.vehicle_id = "boat-0123456";  // 12 characters
  CHECK_THAT(Problems(ToWire(state)),
             Equals("VehicleState.vehicle_id: 12 characters exceed the wire bound of 11"));

  msgs::BoatStatus status = SampleBoatStatus();
  status.rejection = std::string(msgs::kMaxTextLength + 1, 'x');
  CHECK_THAT(Problems(ToWire(status)),
             Equals("BoatStatus.rejection: 256 characters exceed the wire bound of 255"));

  msgs::Event event = SampleEvent();
  event.other = std::string(msgs::kMaxNameLength + 1, 'o');
  CHECK_THAT(Problems(ToWire(event)), Equals("Event.other: 32 characters exceed the wire bound of 31"));

  msgs::FleetCommand command = SampleFleetCommand();
  command.target = std::string(12, 't');
  CHECK_THAT(Problems(ToWire(command)), Contains("FleetCommand.target: 12 characters"));
}

TEST_CASE("a string with an embedded NUL is refused: the wire would cut it short", "[transport][convert]") {
  msgs::ActuatorCommand command = SampleActuatorCommand();
  command.vehicle_id = std::string("boat\0x", 6);
  CHECK_THAT(Problems(ToWire(command)), Contains("ActuatorCommand.vehicle_id: contains a NUL character"));
}

TEST_CASE("a sequence beyond its wire bound is refused, naming the nested field", "[transport][convert]") {
  SECTION("contacts") {
    msgs::ContactList list = SampleContactList();
    list.contacts.resize(msgs::kMaxContacts + 1);
    CHECK_THAT(Problems(ToWire(list)),
               Equals("ContactList.contacts: 257 contacts exceed the wire bound of 256"));
  }
  SECTION("phases") {
    msgs::Mission mission = SampleMission();
    mission.phases.resize(msgs::kMaxPhases + 1);
    CHECK_THAT(Problems(ToWire(mission)), Equals("Mission.phases: 33 phases exceed the wire bound of 32"));
  }
  SECTION("children of a node deep in a phase's tree") {
    msgs::Mission mission = SampleMission();
    mission.phases[1].field.nodes[2].children.assign(msgs::kMaxNodeChildren + 1, 0);
    CHECK_THAT(
        Problems(ToWire(mission)),
        Equals("Mission.phases[1].field.nodes[2].children: 1024 children exceed the wire bound of 1023"));
  }
  SECTION("nodes, transitions, polygon vertices and bindings") {
    msgs::Mission mission = SampleMission();
    mission.phases[0].field.nodes.resize(msgs::kMaxFieldNodes + 1);
    mission.phases[1].transitions.resize(msgs::kMaxTransitions + 1);
    mission.phases[2].transitions[0].polygon.resize(msgs::kMaxPolygon + 1);
    mission.phases[3].bindings.resize(msgs::kMaxBindings + 1);
    const Result<wire::Mission> result = ToWire(mission);
    REQUIRE_FALSE(result.ok());
    // Every problem is reported, not only the first one.
    CHECK(result.errors().size() == 4);
    const std::string all = Problems(result);
    CHECK_THAT(all, Contains("Mission.phases[0].field.nodes: 1025 nodes exceed the wire bound of 1024"));
    CHECK_THAT(all, Contains("Mission.phases[1].transitions: 17 transitions exceed the wire bound of 16"));
    CHECK_THAT(all,
               Contains("Mission.phases[2].transitions[0].polygon: 33 vertices exceed the wire bound of 32"));
    CHECK_THAT(all, Contains("Mission.phases[3].bindings: 17 bindings exceed the wire bound of 16"));
  }
  SECTION("a name inside a transition") {
    msgs::Mission mission = SampleMission();
    mission.phases[2].transitions[1].target_phase = std::string(40, 'p');
    CHECK_THAT(
        Problems(ToWire(mission)),
        Equals("Mission.phases[2].transitions[1].target_phase: 40 characters exceed the wire bound of 31"));
  }
}

TEST_CASE("an enumerator outside its range is refused on send", "[transport][convert]") {
  msgs::BoatStatus status = SampleBoatStatus();
  status.mode = static_cast<msgs::BoatMode>(9);
  CHECK_THAT(Problems(ToWire(status)), Equals("BoatStatus.mode: enumerator value 9 is out of range (0..4)"));
}

TEST_CASE("a received sample with an impossible value is rejected, naming the field",
          "[transport][convert]") {
  SECTION("an enumerator another writer may send") {
    wire::SimClock clock = *ToWire(SampleSimClock());
    clock.mode(static_cast<wire::ClockMode>(7));
    CHECK_THAT(Problems(FromWire(clock)), Equals("SimClock.mode: enumerator value 7 is out of range (0..2)"));
  }
  SECTION("an enumerator inside a sequence") {
    wire::ContactList list = *ToWire(SampleContactList());
    list.contacts()[3].source(static_cast<wire::ContactSource>(3));
    CHECK_THAT(Problems(FromWire(list)),
               Equals("ContactList.contacts[3].source: enumerator value 3 is out of range (0..2)"));
  }
  SECTION("a sequence longer than the IDL allows (fastddsgen does not check on receive)") {
    wire::Mission mission = *ToWire(SampleMission());
    mission.phases()[0].transitions().resize(msgs::kMaxTransitions + 1);
    CHECK_THAT(Problems(FromWire(mission)),
               Equals("Mission.phases[0].transitions: 17 transitions exceed the wire bound of 16"));
  }
  SECTION("every enum of every message") {
    wire::VehicleState state = *ToWire(SampleVehicleState());
    state.kind(static_cast<wire::VehicleKind>(2));
    CHECK_THAT(Problems(FromWire(state)), Contains("VehicleState.kind"));
    wire::BoatStatus status = *ToWire(SampleBoatStatus());
    status.mode(static_cast<wire::BoatMode>(5));
    CHECK_THAT(Problems(FromWire(status)), Contains("BoatStatus.mode"));
    wire::FleetCommand command = *ToWire(SampleFleetCommand());
    command.kind(static_cast<wire::FleetCommandKind>(5));
    CHECK_THAT(Problems(FromWire(command)), Contains("FleetCommand.kind"));
    wire::Event event = *ToWire(SampleEvent());
    event.kind(static_cast<wire::EventKind>(5));
    CHECK_THAT(Problems(FromWire(event)), Contains("Event.kind"));
    wire::Mission mission = *ToWire(SampleMission());
    mission.phases()[1].transitions()[0].condition(static_cast<wire::ConditionKind>(5));
    mission.phases()[2].bindings()[1].kind(static_cast<wire::BindingKind>(4));
    const std::string all = Problems(FromWire(mission));
    CHECK_THAT(all, Contains("Mission.phases[1].transitions[0].condition"));
    CHECK_THAT(all, Contains("Mission.phases[2].bindings[1].kind"));
  }
}

TEST_CASE("wire type names are vendor-neutral: vfleet::wire::<Type>", "[transport][convert]") {
  CHECK(WireOf<msgs::VehicleState>::PubSubType().getName() == std::string("vfleet::wire::VehicleState"));
  CHECK(WireOf<msgs::Mission>::PubSubType().getName() == std::string("vfleet::wire::Mission"));
}

TEST_CASE("keys serialize into at most 16 bytes, so dispose works across vendors", "[transport][convert]") {
  CHECK(wire::VehicleState::getKeyMaxCdrSerializedSize() <= 16);
  CHECK(wire::ActuatorCommand::getKeyMaxCdrSerializedSize() <= 16);
  CHECK(wire::ContactList::getKeyMaxCdrSerializedSize() <= 16);
  CHECK(wire::Mission::getKeyMaxCdrSerializedSize() <= 16);
  CHECK(wire::BoatStatus::getKeyMaxCdrSerializedSize() <= 16);
  CHECK(wire::FleetCommand::getKeyMaxCdrSerializedSize() <= 16);
}

}  // namespace
}  // namespace vfleet::transport::test
