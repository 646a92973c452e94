#pragma once
// The conversion properties every bus must have, written once: a backend's conversions (Fast DDS,
// Cyclone DDS: msgs -> wire -> CDR bytes -> wire -> msgs) and the in-process bus (msgs -> bus ->
// msgs, with the vendor-neutral bound checks of wire_support/bounds.hpp) are each held to them by
// instantiating VFLEET_CONVERSION_PROPERTY_TESTS with an adapter:
//
//   struct Adapter {
//     template <typename T> static Errors SendErrors(const T& value);   // what sending refuses
//     template <typename T> static Result<T> RoundTrip(const T& value); // sent and received
//   };
//
// What only a backend's wire types can express (impossible values arriving from another writer)
// stays in that backend's own test file.

#include <catch2/catch.hpp>

#include <string>

#include "common/core/result.hpp"
#include "common/field/kinds.hpp"
#include "tests/support/sample_messages.hpp"

namespace vfleet::transport::test {

inline std::string Problems(const Errors& errors) {
  return errors.empty() ? std::string("(no error)") : ToString(errors);
}

template <typename T>
std::string Problems(const Result<T>& result) {
  return result.ok() ? std::string("(no error)") : ToString(result.errors());
}

template <typename Adapter, typename T>
void CheckRoundTrip(const T& value) {
  Result<T> back = Adapter::RoundTrip(value);
  INFO(Problems(back));
  REQUIRE(back.ok());
  CHECK(Same(*back, value));
}

template <typename Adapter>
void EveryMessageSurvives() {
  SECTION("VehicleState") { CheckRoundTrip<Adapter>(SampleVehicleState()); }
  SECTION("FleetState") { CheckRoundTrip<Adapter>(SampleFleetState(5)); }
  SECTION("ActuatorCommand") { CheckRoundTrip<Adapter>(SampleActuatorCommand()); }
  SECTION("Wind") { CheckRoundTrip<Adapter>(SampleWind()); }
  SECTION("SimClock") { CheckRoundTrip<Adapter>(SampleSimClock()); }
  SECTION("ContactList") { CheckRoundTrip<Adapter>(SampleContactList()); }
  SECTION("Mission") { CheckRoundTrip<Adapter>(SampleMission()); }
  SECTION("BoatStatus") { CheckRoundTrip<Adapter>(SampleBoatStatus()); }
  SECTION("FleetCommand") { CheckRoundTrip<Adapter>(SampleFleetCommand()); }
  SECTION("Heartbeat") { CheckRoundTrip<Adapter>(SampleHeartbeat()); }
  SECTION("Event") { CheckRoundTrip<Adapter>(SampleEvent()); }
  SECTION("default-constructed values") {
    CheckRoundTrip<Adapter>(msgs::VehicleState{});
    CheckRoundTrip<Adapter>(msgs::FleetState{});
    CheckRoundTrip<Adapter>(msgs::Mission{});
    CheckRoundTrip<Adapter>(msgs::ContactList{});
    CheckRoundTrip<Adapter>(msgs::Event{});
  }
}

template <typename Adapter>
void ValuesAtABoundAreSent() {
  msgs::VehicleState state = SampleVehicleState();
  state.vehicle_id = std::string(msgs::kMaxIdLength, 'v');
  CheckRoundTrip<Adapter>(state);

  CheckRoundTrip<Adapter>(SampleFleetState(msgs::kMaxFleet));

  msgs::ContactList list = SampleContactList();
  list.contacts.resize(msgs::kMaxContacts, list.contacts.front());
  list.contacts.back().name = std::string(msgs::kMaxNameLength, 'n');
  CheckRoundTrip<Adapter>(list);

  msgs::BoatStatus status = SampleBoatStatus();
  status.rejection = std::string(msgs::kMaxTextLength, 'x');
  CheckRoundTrip<Adapter>(status);

  msgs::Mission mission = SampleMission();
  mission.spec.failsafes.push_back(mission.spec.failsafes.front());  // 4: the bound
  mission.resume.bound.assign(msgs::kMaxBindings, 0.25);
  mission.spec.phases[1].field.nodes[2].children.assign(msgs::kMaxNodeChildren, 7);
  mission.spec.phases[2].transitions[0].polygon.resize(msgs::kMaxPolygon, {1.5, -2.5});
  mission.spec.phases[3].field.nodes[5].children.push_back(msgs::kMaxFieldNodes - 1);  // the last index there is
  CheckRoundTrip<Adapter>(mission);
}

template <typename Adapter>
void LongStringsAreRefused() {
  using Catch::Matchers::Contains;
  using Catch::Matchers::Equals;
  msgs::VehicleState state = SampleVehicleState();
  state.vehicle_id = "boat-0123456";  // 12 characters
  CHECK_THAT(Problems(Adapter::SendErrors(state)),
             Equals("VehicleState.vehicle_id: 12 characters exceed the wire bound of 11"));

  msgs::BoatStatus status = SampleBoatStatus();
  status.rejection = std::string(msgs::kMaxTextLength + 1, 'x');
  CHECK_THAT(Problems(Adapter::SendErrors(status)),
             Equals("BoatStatus.rejection: 256 characters exceed the wire bound of 255"));

  msgs::Event event = SampleEvent();
  event.other = std::string(msgs::kMaxNameLength + 1, 'o');
  CHECK_THAT(Problems(Adapter::SendErrors(event)), Equals("Event.other: 32 characters exceed the wire bound of 31"));

  msgs::FleetCommand command = SampleFleetCommand();
  command.target = std::string(12, 't');
  CHECK_THAT(Problems(Adapter::SendErrors(command)), Contains("FleetCommand.target: 12 characters"));
}

template <typename Adapter>
void NulInAStringIsRefused() {
  msgs::ActuatorCommand command = SampleActuatorCommand();
  command.vehicle_id = std::string("boat\0x", 6);
  CHECK_THAT(Problems(Adapter::SendErrors(command)),
             Catch::Matchers::Contains("ActuatorCommand.vehicle_id: contains a NUL character"));
}

template <typename Adapter>
void LongSequencesAreRefused() {
  using Catch::Matchers::Contains;
  using Catch::Matchers::Equals;
  SECTION("contacts") {
    msgs::ContactList list = SampleContactList();
    list.contacts.resize(msgs::kMaxContacts + 1);
    CHECK_THAT(Problems(Adapter::SendErrors(list)),
               Equals("ContactList.contacts: 257 contacts exceed the wire bound of 256"));
  }
  SECTION("states of a fleet") {
    CHECK_THAT(Problems(Adapter::SendErrors(SampleFleetState(msgs::kMaxFleet + 1))),
               Equals("FleetState.states: " + std::to_string(msgs::kMaxFleet + 1) +
                      " states exceed the wire bound of " + std::to_string(msgs::kMaxFleet)));
  }
  SECTION("contact sources of a fleet state") {
    msgs::FleetState fleet = SampleFleetState(2);
    fleet.contact_sources.resize(msgs::kMaxContactSources + 1, {"ais", 1});
    CHECK_THAT(Problems(Adapter::SendErrors(fleet)),
               Equals("FleetState.contact_sources: 17 contact_sources exceed the wire bound of 16"));
  }
  SECTION("phases") {
    msgs::Mission mission = SampleMission();
    mission.spec.phases.resize(msgs::kMaxPhases + 1);
    CHECK_THAT(Problems(Adapter::SendErrors(mission)), Equals("Mission.phases: 33 phases exceed the wire bound of 32"));
  }
  SECTION("children of a node deep in a phase's tree") {
    msgs::Mission mission = SampleMission();
    mission.spec.phases[1].field.nodes[2].children.assign(msgs::kMaxNodeChildren + 1, 0);
    CHECK_THAT(Problems(Adapter::SendErrors(mission)),
               Equals("Mission.phases[1].field.nodes[2].children: 1024 children exceed the wire bound of 1023"));
  }
  SECTION("a child index the wire's 16-bit node numbers cannot carry") {
    msgs::Mission mission = SampleMission();
    mission.spec.phases[2].field.nodes[4].children[1] = 70000;
    CHECK_THAT(Problems(Adapter::SendErrors(mission)),
               Equals("Mission.phases[2].field.nodes[4].children[1]: node index 70000 exceeds the wire's node "
                      "bound of 1024"));
  }
  SECTION("nodes, transitions, polygon vertices and bindings") {
    msgs::Mission mission = SampleMission();
    mission.spec.phases[0].field.nodes.resize(msgs::kMaxFieldNodes + 1);
    mission.spec.phases[1].transitions.resize(msgs::kMaxTransitions + 1);
    mission.spec.phases[2].transitions[0].polygon.resize(msgs::kMaxPolygon + 1);
    mission.spec.phases[3].bindings.resize(msgs::kMaxBindings + 1);
    const Errors errors = Adapter::SendErrors(mission);
    // Every problem is reported, not only the first one.
    CHECK(errors.size() == 4);
    const std::string all = Problems(errors);
    CHECK_THAT(all, Contains("Mission.phases[0].field.nodes: 1025 nodes exceed the wire bound of 1024"));
    CHECK_THAT(all, Contains("Mission.phases[1].transitions: 17 transitions exceed the wire bound of 16"));
    CHECK_THAT(all, Contains("Mission.phases[2].transitions[0].polygon: 33 vertices exceed the wire bound of 32"));
    CHECK_THAT(all, Contains("Mission.phases[3].bindings: 17 bindings exceed the wire bound of 16"));
  }
  SECTION("failsafes and a status's bound values") {
    msgs::Mission mission = SampleMission();
    mission.spec.failsafes.resize(msgs::kMaxFailsafes + 1);
    CHECK_THAT(Problems(Adapter::SendErrors(mission)),
               Equals("Mission.failsafes: 5 failsafes exceed the wire bound of 4"));
    msgs::BoatStatus status = SampleBoatStatus();
    status.bound.resize(msgs::kMaxBindings + 1);
    CHECK_THAT(Problems(Adapter::SendErrors(status)), Equals("BoatStatus.bound: 17 values exceed the wire bound of 16"));
  }
  SECTION("a name inside a transition") {
    msgs::Mission mission = SampleMission();
    mission.spec.phases[2].transitions[1].target_phase = std::string(40, 'p');
    CHECK_THAT(Problems(Adapter::SendErrors(mission)),
               Equals("Mission.phases[2].transitions[1].target_phase: 40 characters exceed the wire bound of 31"));
  }
}

template <typename Adapter>
void EnumeratorsOutOfRangeAreRefused() {
  using Catch::Matchers::Equals;
  msgs::BoatStatus status = SampleBoatStatus();
  status.mode = static_cast<msgs::BoatMode>(9);
  CHECK_THAT(Problems(Adapter::SendErrors(status)), Equals("BoatStatus.mode: enumerator value 9 is out of range (0..4)"));

  msgs::Mission mission = SampleMission();
  const int last = static_cast<int>(mission::kLastConditionKind);
  mission.spec.phases[3].transitions[1].condition = static_cast<mission::ConditionKind>(last + 1);
  CHECK_THAT(Problems(Adapter::SendErrors(mission)),
             Equals("Mission.phases[3].transitions[1].condition: enumerator value " + std::to_string(last + 1) +
                    " is out of range (0.." + std::to_string(last) + ")"));
}

}  // namespace vfleet::transport::test

// The property test cases, for one adapter (once per test program).
#define VFLEET_CONVERSION_PROPERTY_TESTS(Adapter)                                                               \
  TEST_CASE("every message survives sending and receiving unchanged", "[transport][convert]") {               \
    ::vfleet::transport::test::EveryMessageSurvives<Adapter>();                                                 \
  }                                                                                                           \
  TEST_CASE("values exactly at a wire bound are sent", "[transport][convert]") {                              \
    ::vfleet::transport::test::ValuesAtABoundAreSent<Adapter>();                                                \
  }                                                                                                           \
  TEST_CASE("a string beyond its wire bound is refused, naming the field", "[transport][convert]") {          \
    ::vfleet::transport::test::LongStringsAreRefused<Adapter>();                                                \
  }                                                                                                           \
  TEST_CASE("a string with an embedded NUL is refused: the wire would cut it short", "[transport][convert]") { \
    ::vfleet::transport::test::NulInAStringIsRefused<Adapter>();                                                \
  }                                                                                                           \
  TEST_CASE("a sequence beyond its wire bound is refused, naming the nested field", "[transport][convert]") {  \
    ::vfleet::transport::test::LongSequencesAreRefused<Adapter>();                                              \
  }                                                                                                           \
  TEST_CASE("an enumerator outside its range is refused on send", "[transport][convert]") {                   \
    ::vfleet::transport::test::EnumeratorsOutOfRangeAreRefused<Adapter>();                                      \
  }
