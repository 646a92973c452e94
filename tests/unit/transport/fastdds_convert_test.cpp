// The Fast DDS backend's conversions: the properties every bus has (convert_properties.hpp:
// every message survives msgs -> wire -> CDR bytes -> wire -> msgs unchanged, values beyond a
// wire bound are refused with the field named), and received samples with impossible values are
// rejected.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "common/transport/fastdds/wire_types.hpp"
#include "common/field/spec.hpp"
#include "tests/support/convert_properties.hpp"

namespace vfleet::transport::test {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using fastdds::FromWire;
using fastdds::ToWire;
using fastdds::WireOf;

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

// The properties of convert_properties.hpp, through fastddsgen's types and CDR.
struct FastWire {
  template <typename T>
  static Errors SendErrors(const T& value) {
    auto wire = ToWire(value);
    return wire.ok() ? Errors{} : wire.errors();
  }
  template <typename T>
  static Result<T> RoundTrip(const T& value) {
    using Wire = typename WireOf<T>::Type;
    auto wire = ToWire(value);
    if (!wire) return wire.errors();
    const Wire received = ThroughCdr<Wire, typename WireOf<T>::PubSubType>(*wire);
    CHECK(received == *wire);
    return FromWire(received);
  }
};

VFLEET_CONVERSION_PROPERTY_TESTS(FastWire)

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
  SECTION("a field node kind no tree has") {
    wire::Mission mission = *ToWire(SampleMission());
    mission.phases()[2].field().nodes()[9].kind(200);
    CHECK_THAT(Problems(FromWire(mission)),
               Equals("Mission.phases[2].field.nodes[9].kind: unknown field node kind 200 (0.." +
                      std::to_string(field::kKindCount - 1) + ")"));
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
    event.kind(static_cast<wire::EventKind>(static_cast<int>(msgs::kLastEventKind) + 1));
    CHECK_THAT(Problems(FromWire(event)), Contains("Event.kind"));
    wire::Mission mission = *ToWire(SampleMission());
    mission.phases()[1].transitions()[0].condition(static_cast<wire::ConditionKind>(wire::CONDITION_DEAD_END + 1));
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
