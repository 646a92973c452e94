// The Cyclone DDS backend's conversions: the properties every bus has (convert_properties.hpp:
// every message survives msgs -> wire -> CDR bytes -> wire -> msgs unchanged, values beyond a
// wire bound are refused with the field named), and received samples with impossible values are
// rejected.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/q_protocol.h>

#include "common/transport/cyclonedds/wire_types.hpp"
#include "common/field/spec.hpp"
#include "tests/support/convert_properties.hpp"

namespace vfleet::transport::test {
namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using cyclonedds::FromWire;
using cyclonedds::ToWire;
using cyclonedds::WireArena;
using cyclonedds::WireOf;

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

// The properties of convert_properties.hpp, through idlc's types and Cyclone's CDR streams.
struct CycloneWire {
  template <typename T>
  static Errors SendErrors(const T& value) {
    return Sent<T>(value).errors;
  }
  template <typename T>
  static Result<T> RoundTrip(const T& value) {
    using Wire = typename WireOf<T>::Type;
    const Sent<T> sent(value);
    if (!sent.errors.empty()) return sent.errors;
    Wire received{};
    const FreeContents free_received{&received, WireOf<T>::Descriptor()};
    ThroughCdr(sent.wire, WireOf<T>::Descriptor(), received);
    return FromWire(received);
  }
};

VFLEET_CONVERSION_PROPERTY_TESTS(CycloneWire)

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
  SECTION("a field node kind no tree has") {
    Sent<msgs::Mission> mission(SampleMission());
    mission.wire.phases._buffer[2].field.nodes._buffer[9].kind = 200;
    CHECK_THAT(Problems(FromWire(mission.wire)),
               Equals("Mission.phases[2].field.nodes[9].kind: unknown field node kind 200 (0.." +
                      std::to_string(field::kKindCount - 1) + ")"));
  }
  SECTION("more states than a fleet may have") {
    Sent<msgs::FleetState> fleet(SampleFleetState(3));
    fleet.wire.states._buffer = fleet.arena.Allocate<vfleet_wire_VehicleState>(msgs::kMaxFleet + 1);
    fleet.wire.states._maximum = fleet.wire.states._length = msgs::kMaxFleet + 1;
    CHECK_THAT(Problems(FromWire(fleet.wire)), Equals("FleetState.states: " + std::to_string(msgs::kMaxFleet + 1) +
                                                      " states exceed the wire bound of " +
                                                      std::to_string(msgs::kMaxFleet)));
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
    SetRaw(event.wire.kind, static_cast<std::uint32_t>(msgs::kLastEventKind) + 1);
    CHECK_THAT(Problems(FromWire(event.wire)), Contains("Event.kind"));
    Sent<msgs::Mission> mission(SampleMission());
    SetRaw(mission.wire.phases._buffer[1].transitions._buffer[0].condition, vfleet_wire_CONDITION_DEAD_END + 1);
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
