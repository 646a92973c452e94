// The Cyclone DDS backend's conversions: every message survives msgs -> wire -> CDR bytes -> wire
// -> msgs unchanged, values beyond a wire bound are refused with the field named, and received
// samples with impossible values are rejected.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/q_protocol.h>

#include "common/transport/cyclonedds/wire_types.hpp"
#include "tests/unit/transport/sample_messages.hpp"

namespace vfleet::transport::test {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using cyclonedds::FromWire;
using cyclonedds::ToWire;
using cyclonedds::WireArena;
using cyclonedds::WireOf;

std::string Problems(const Errors& errors) { return errors.empty() ? std::string("(no error)") : ToString(errors); }

template <typename T>
std::string Problems(const Result<T>& result) {
  return result.ok() ? std::string("(no error)") : ToString(result.errors());
}

// sample_messages has no FleetState: physics builds it from the states it publishes.
using test::Same;

msgs::FleetState SampleFleetState(std::size_t boats) {
  msgs::FleetState fleet;
  fleet.stamp_ns = 123'456'789'012ULL;
  fleet.step = 4242;
  for (std::size_t i = 0; i < boats; ++i) {
    msgs::VehicleState state = SampleVehicleState();
    state.vehicle_id = "boat-" + std::to_string(i);
    state.kind = i % 2 == 0 ? msgs::VehicleKind::kSailboat : msgs::VehicleKind::kMotorboat;
    state.x_m = 10.0 * static_cast<double>(i);
    fleet.states.push_back(state);
  }
  return fleet;
}

bool Same(const msgs::FleetState& a, const msgs::FleetState& b) {
  if (a.stamp_ns != b.stamp_ns || a.step != b.step || a.states.size() != b.states.size()) return false;
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    if (!Same(a.states[i], b.states[i])) return false;
  }
  return true;
}

// A message converted for sending; `wire` points into `arena`.
template <typename T>
struct Sent {
  typename WireOf<T>::Type wire{};
  WireArena arena;
  Errors errors;
  explicit Sent(const T& value) { errors = ToWire(value, wire, arena); }
};

template <typename T>
Errors SendErrors(const T& value) {
  return Sent<T>(value).errors;
}

// What Cyclone's deserializer does with an enum: it stores the received 32-bit value as it is
// (a static_cast to a C enum beyond its enumerators would be undefined behaviour in C++).
template <typename Enum>
void SetRaw(Enum& field, std::uint32_t value) {
  static_assert(sizeof(Enum) == sizeof(value));
  std::memcpy(&field, &value, sizeof value);
}

// Frees what Cyclone allocated while deserializing into a sample (its sequence buffers).
struct FreeContents {
  void* sample;
  const dds_topic_descriptor_t& desc;
  ~FreeContents() { dds_sample_free(sample, &desc, DDS_FREE_CONTENTS); }
};

// Serializes with the descriptor's marshalling ops (XCDR1, the representation both vendors use),
// checks the bytes as a reader would on receive, and reads them back into `out`. These are the
// ddsi stream functions dds_write and dds_take run: exported by libddsc 0.10, but not part of
// the dds_ API (0.11 moved and changed them).
template <typename Wire>
void ThroughCdr(const Wire& in, const dds_topic_descriptor_t& desc, Wire& out) {
  dds_ostream_t os;
  dds_ostream_init(&os, 0, CDR_ENC_VERSION_1);
  const bool written = dds_stream_write(&os, reinterpret_cast<const char*>(&in), desc.m_ops) != nullptr;
  std::vector<char> bytes(os.m_buffer, os.m_buffer + os.m_index);
  dds_ostream_fini(&os);
  REQUIRE(written);
  std::uint32_t offset = 0;
  REQUIRE(dds_stream_normalize_data(bytes.data(), &offset, static_cast<std::uint32_t>(bytes.size()), false,
                                    CDR_ENC_VERSION_1, desc.m_ops) != nullptr);
  CHECK(offset == bytes.size());
  dds_istream_t is;
  dds_istream_init(&is, static_cast<std::uint32_t>(bytes.size()), bytes.data(), CDR_ENC_VERSION_1);
  dds_stream_read(&is, reinterpret_cast<char*>(&out), desc.m_ops);
  dds_istream_fini(&is);
}

template <typename T>
void CheckRoundTrip(const T& value) {
  using Wire = typename WireOf<T>::Type;
  const Sent<T> sent(value);
  INFO(Problems(sent.errors));
  REQUIRE(sent.errors.empty());
  Wire received{};
  const FreeContents free_received{&received, WireOf<T>::Descriptor()};
  ThroughCdr(sent.wire, WireOf<T>::Descriptor(), received);
  auto back = FromWire(received);
  INFO(Problems(back));
  REQUIRE(back.ok());
  CHECK(Same(*back, value));
}

TEST_CASE("every message survives msgs -> wire -> CDR -> wire -> msgs unchanged", "[transport][convert]") {
  SECTION("VehicleState") { CheckRoundTrip(SampleVehicleState()); }
  SECTION("FleetState") { CheckRoundTrip(SampleFleetState(5)); }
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
    CheckRoundTrip(msgs::FleetState{});
    CheckRoundTrip(msgs::Mission{});
    CheckRoundTrip(msgs::ContactList{});
    CheckRoundTrip(msgs::Event{});
  }
}

TEST_CASE("values exactly at a wire bound are sent", "[transport][convert]") {
  msgs::VehicleState state = SampleVehicleState();
  state.vehicle_id = std::string(msgs::kMaxIdLength, 'v');
  CheckRoundTrip(state);

  CheckRoundTrip(SampleFleetState(msgs::kMaxFleet));

  msgs::ContactList list = SampleContactList();
  list.contacts.resize(msgs::kMaxContacts, list.contacts.front());
  list.contacts.back().name = std::string(msgs::kMaxNameLength, 'n');
  CheckRoundTrip(list);

  msgs::BoatStatus status = SampleBoatStatus();
  status.rejection = std::string(msgs::kMaxTextLength, 'x');
  CheckRoundTrip(status);

  msgs::Mission mission = SampleMission();
  mission.phases[1].field.nodes[2].children.assign(msgs::kMaxNodeChildren, 7);
  mission.phases[2].transitions[0].polygon.resize(msgs::kMaxPolygon, {1.5, -2.5});
  CheckRoundTrip(mission);
}

TEST_CASE("a string beyond its wire bound is refused, naming the field", "[transport][convert]") {
  msgs::VehicleState state = SampleVehicleState();
  state.vehicle_id = "boat-0123456";  // 12 characters
  CHECK_THAT(Problems(SendErrors(state)), Equals("VehicleState.vehicle_id: 12 characters exceed the wire bound of 11"));

  msgs::BoatStatus status = SampleBoatStatus();
  status.rejection = std::string(msgs::kMaxTextLength + 1, 'x');
  CHECK_THAT(Problems(SendErrors(status)), Equals("BoatStatus.rejection: 256 characters exceed the wire bound of 255"));

  msgs::Event event = SampleEvent();
  event.other = std::string(msgs::kMaxNameLength + 1, 'o');
  CHECK_THAT(Problems(SendErrors(event)), Equals("Event.other: 32 characters exceed the wire bound of 31"));

  msgs::FleetCommand command = SampleFleetCommand();
  command.target = std::string(12, 't');
  CHECK_THAT(Problems(SendErrors(command)), Contains("FleetCommand.target: 12 characters"));
}

TEST_CASE("a string with an embedded NUL is refused: the wire would cut it short", "[transport][convert]") {
  msgs::ActuatorCommand command = SampleActuatorCommand();
  command.vehicle_id = std::string("boat\0x", 6);
  CHECK_THAT(Problems(SendErrors(command)), Contains("ActuatorCommand.vehicle_id: contains a NUL character"));
}

TEST_CASE("a sequence beyond its wire bound is refused, naming the nested field", "[transport][convert]") {
  SECTION("contacts") {
    msgs::ContactList list = SampleContactList();
    list.contacts.resize(msgs::kMaxContacts + 1);
    CHECK_THAT(Problems(SendErrors(list)), Equals("ContactList.contacts: 257 contacts exceed the wire bound of 256"));
  }
  SECTION("states of a fleet") {
    CHECK_THAT(Problems(SendErrors(SampleFleetState(msgs::kMaxFleet + 1))),
               Equals("FleetState.states: 65 states exceed the wire bound of 64"));
  }
  SECTION("phases") {
    msgs::Mission mission = SampleMission();
    mission.phases.resize(msgs::kMaxPhases + 1);
    CHECK_THAT(Problems(SendErrors(mission)), Equals("Mission.phases: 33 phases exceed the wire bound of 32"));
  }
  SECTION("children of a node deep in a phase's tree") {
    msgs::Mission mission = SampleMission();
    mission.phases[1].field.nodes[2].children.assign(msgs::kMaxNodeChildren + 1, 0);
    CHECK_THAT(Problems(SendErrors(mission)),
               Equals("Mission.phases[1].field.nodes[2].children: 1024 children exceed the wire bound of 1023"));
  }
  SECTION("nodes, transitions, polygon vertices and bindings") {
    msgs::Mission mission = SampleMission();
    mission.phases[0].field.nodes.resize(msgs::kMaxFieldNodes + 1);
    mission.phases[1].transitions.resize(msgs::kMaxTransitions + 1);
    mission.phases[2].transitions[0].polygon.resize(msgs::kMaxPolygon + 1);
    mission.phases[3].bindings.resize(msgs::kMaxBindings + 1);
    const Errors errors = SendErrors(mission);
    // Every problem is reported, not only the first one.
    CHECK(errors.size() == 4);
    const std::string all = Problems(errors);
    CHECK_THAT(all, Contains("Mission.phases[0].field.nodes: 1025 nodes exceed the wire bound of 1024"));
    CHECK_THAT(all, Contains("Mission.phases[1].transitions: 17 transitions exceed the wire bound of 16"));
    CHECK_THAT(all, Contains("Mission.phases[2].transitions[0].polygon: 33 vertices exceed the wire bound of 32"));
    CHECK_THAT(all, Contains("Mission.phases[3].bindings: 17 bindings exceed the wire bound of 16"));
  }
  SECTION("a name inside a transition") {
    msgs::Mission mission = SampleMission();
    mission.phases[2].transitions[1].target_phase = std::string(40, 'p');
    CHECK_THAT(Problems(SendErrors(mission)),
               Equals("Mission.phases[2].transitions[1].target_phase: 40 characters exceed the wire bound of 31"));
  }
}

TEST_CASE("an enumerator outside its range is refused on send", "[transport][convert]") {
  msgs::BoatStatus status = SampleBoatStatus();
  status.mode = static_cast<msgs::BoatMode>(9);
  CHECK_THAT(Problems(SendErrors(status)), Equals("BoatStatus.mode: enumerator value 9 is out of range (0..4)"));

  msgs::Mission mission = SampleMission();
  mission.phases[3].transitions[1].condition = static_cast<msgs::ConditionKind>(5);
  CHECK_THAT(Problems(SendErrors(mission)),
             Equals("Mission.phases[3].transitions[1].condition: enumerator value 5 is out of range (0..4)"));
}

TEST_CASE("a received sample with an impossible value is rejected, naming the field", "[transport][convert]") {
  SECTION("an enumerator another writer may send") {
    Sent<msgs::SimClock> clock(SampleSimClock());
    SetRaw(clock.wire.mode, 7);
    CHECK_THAT(Problems(FromWire(clock.wire)), Equals("SimClock.mode: enumerator value 7 is out of range (0..2)"));
  }
  SECTION("an enumerator inside a sequence") {
    Sent<msgs::ContactList> list(SampleContactList());
    SetRaw(list.wire.contacts._buffer[3].source, 3);
    CHECK_THAT(Problems(FromWire(list.wire)),
               Equals("ContactList.contacts[3].source: enumerator value 3 is out of range (0..2)"));
  }
  SECTION("a sequence longer than the IDL allows") {
    Sent<msgs::Mission> mission(SampleMission());
    // A real buffer of that length, so that a converter that did not check would read it.
    auto& transitions = mission.wire.phases._buffer[0].transitions;
    transitions._buffer = mission.arena.Allocate<vfleet_wire_Transition>(msgs::kMaxTransitions + 1);
    transitions._maximum = transitions._length = msgs::kMaxTransitions + 1;
    CHECK_THAT(Problems(FromWire(mission.wire)),
               Equals("Mission.phases[0].transitions: 17 transitions exceed the wire bound of 16"));
  }
  SECTION("a sequence of numbers longer than the IDL allows") {
    Sent<msgs::Mission> mission(SampleMission());
    auto& children = mission.wire.phases._buffer[1].field.nodes._buffer[2].children;
    children._buffer = mission.arena.Allocate<std::uint16_t>(msgs::kMaxNodeChildren + 1);
    children._maximum = children._length = msgs::kMaxNodeChildren + 1;
    CHECK_THAT(Problems(FromWire(mission.wire)),
               Equals("Mission.phases[1].field.nodes[2].children: 1024 children exceed the wire bound of 1023"));
  }
  SECTION("more states than a fleet may have") {
    Sent<msgs::FleetState> fleet(SampleFleetState(3));
    fleet.wire.states._buffer = fleet.arena.Allocate<vfleet_wire_VehicleState>(msgs::kMaxFleet + 1);
    fleet.wire.states._maximum = fleet.wire.states._length = msgs::kMaxFleet + 1;
    CHECK_THAT(Problems(FromWire(fleet.wire)), Equals("FleetState.states: 65 states exceed the wire bound of 64"));
  }
  SECTION("every enum of every message") {
    Sent<msgs::VehicleState> state(SampleVehicleState());
    SetRaw(state.wire.kind, 2);
    CHECK_THAT(Problems(FromWire(state.wire)), Contains("VehicleState.kind"));
    Sent<msgs::FleetState> fleet(SampleFleetState(3));
    SetRaw(fleet.wire.states._buffer[2].kind, 2);
    CHECK_THAT(Problems(FromWire(fleet.wire)), Contains("FleetState.states[2].kind"));
    Sent<msgs::BoatStatus> status(SampleBoatStatus());
    SetRaw(status.wire.mode, 5);
    CHECK_THAT(Problems(FromWire(status.wire)), Contains("BoatStatus.mode"));
    Sent<msgs::FleetCommand> command(SampleFleetCommand());
    SetRaw(command.wire.kind, 5);
    CHECK_THAT(Problems(FromWire(command.wire)), Contains("FleetCommand.kind"));
    Sent<msgs::Event> event(SampleEvent());
    SetRaw(event.wire.kind, 5);
    CHECK_THAT(Problems(FromWire(event.wire)), Contains("Event.kind"));
    Sent<msgs::Mission> mission(SampleMission());
    SetRaw(mission.wire.phases._buffer[1].transitions._buffer[0].condition, 5);
    SetRaw(mission.wire.phases._buffer[2].bindings._buffer[1].kind, 4);
    const std::string all = Problems(FromWire(mission.wire));
    CHECK_THAT(all, Contains("Mission.phases[1].transitions[0].condition"));
    CHECK_THAT(all, Contains("Mission.phases[2].bindings[1].kind"));
  }
}

template <typename T>
std::string TypeName() {
  return WireOf<T>::Descriptor().m_typename;
}

TEST_CASE("wire type names are vendor-neutral: vfleet::wire::<Type>", "[transport][convert]") {
  CHECK(TypeName<msgs::VehicleState>() == "vfleet::wire::VehicleState");
  CHECK(TypeName<msgs::FleetState>() == "vfleet::wire::FleetState");
  CHECK(TypeName<msgs::ActuatorCommand>() == "vfleet::wire::ActuatorCommand");
  CHECK(TypeName<msgs::Wind>() == "vfleet::wire::Wind");
  CHECK(TypeName<msgs::SimClock>() == "vfleet::wire::SimClock");
  CHECK(TypeName<msgs::ContactList>() == "vfleet::wire::ContactList");
  CHECK(TypeName<msgs::Mission>() == "vfleet::wire::Mission");
  CHECK(TypeName<msgs::BoatStatus>() == "vfleet::wire::BoatStatus");
  CHECK(TypeName<msgs::FleetCommand>() == "vfleet::wire::FleetCommand");
  CHECK(TypeName<msgs::Event>() == "vfleet::wire::Event");
}

// idlc sets DDS_TOPIC_FIXED_KEY when the key's XCDR1 serialization always fits the 16-byte key
// hash; otherwise the key hash is an MD5 of it.
template <typename T>
void CheckSmallKey(const char* key) {
  const dds_topic_descriptor_t& desc = WireOf<T>::Descriptor();
  INFO(desc.m_typename);
  REQUIRE(desc.m_nkeys == 1);
  CHECK(desc.m_keys[0].m_name == std::string(key));
  CHECK((desc.m_flagset & DDS_TOPIC_FIXED_KEY) != 0);
}

TEST_CASE("keys serialize into at most 16 bytes, so dispose works across vendors", "[transport][convert]") {
  CheckSmallKey<msgs::VehicleState>("vehicle_id");
  CheckSmallKey<msgs::ActuatorCommand>("vehicle_id");
  CheckSmallKey<msgs::ContactList>("source_id");
  CheckSmallKey<msgs::Mission>("vehicle_id");
  CheckSmallKey<msgs::BoatStatus>("vehicle_id");
  CheckSmallKey<msgs::FleetCommand>("target");
}

}  // namespace
}  // namespace vfleet::transport::test
