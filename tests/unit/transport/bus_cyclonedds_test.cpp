// Bus cases that only hold for the Cyclone DDS backend.
#include <catch2/catch.hpp>

#include <dds/dds.h>

#include <cstring>
#include <string>
#include <vector>

#include "common/transport/bus.hpp"
#include "common/transport/cyclonedds/convert_fleet.hpp"
#include "common/transport/cyclonedds/endpoint_qos.hpp"
#include "common/transport/cyclonedds/wire_arena.hpp"
#include "tests/unit/transport/bus_test_support.hpp"
#include "tests/support/sample_messages.hpp"

namespace vfleet::transport::test {
namespace {

using Catch::Matchers::Contains;

TEST_CASE("the Cyclone bus reports the configuration it verified", "[transport][bus][integration]") {
  auto bus = MakeBus("describe");
  CHECK(BackendName() == "Cyclone DDS");
  CHECK_THAT(bus->transport_description(), Contains("Cyclone DDS configuration"));
  CHECK_THAT(bus->transport_description(), Contains("UDPv4 on lo (127.0.0.1), multicast off"));
  CHECK_THAT(bus->transport_description(), Contains("[verified]"));
}

TEST_CASE("a Cyclone bus refuses a discovery server, which only Fast DDS has", "[transport][bus]") {
  BusOptions options;
  options.discovery_server = "127.0.0.1:11811";
  auto bus = CreateBus(options);
  REQUIRE_FALSE(bus.ok());
  CHECK_THAT(ToString(bus.errors()), Contains("--discovery-server: Cyclone DDS 0.10 has no discovery server"));
}

// A raw Cyclone writer trying to send an enumerator the IDL does not have: Cyclone's serializer
// refuses it (so a Cyclone peer cannot send one; a Fast DDS one can: interop_test.cpp), and the
// good sample after it arrives alone.
TEST_CASE("an out-of-range enumerator never leaves a Cyclone writer: the next sample arrives alone",
          "[transport][bus][integration]") {
  auto bus = MakeBus("rejects");
  auto reader = MakeReader(*bus, kBoatStatusTopic);

  const dds_entity_t raw = dds_create_participant(static_cast<dds_domainid_t>(TestDomainId()), nullptr, nullptr);
  REQUIRE(raw > 0);
  const dds_entity_t topic =
      dds_create_topic(raw, &vfleet_wire_BoatStatus_desc, std::string(kBoatStatusTopic.name).c_str(), nullptr, nullptr);
  REQUIRE(topic > 0);
  const dds_entity_t writer = dds_create_writer(raw, topic, cyclonedds::MakeWriterQos(kBoatStatusTopic.qos).get(), nullptr);
  REQUIRE(writer > 0);
  REQUIRE(WaitUntil(
      *bus,
      [&] {
        dds_publication_matched_status_t matched{};
        return reader->matched_writers() > 0 && dds_get_publication_matched_status(writer, &matched) == 0 &&
               matched.current_count > 0;
      },
      Clock::now() + kPatience));

  cyclonedds::WireArena arena;
  vfleet_wire_BoatStatus bad{};
  REQUIRE(cyclonedds::ToWire(SampleBoatStatus(), bad, arena).empty());
  const std::uint32_t nine = 9;
  std::memcpy(&bad.mode, &nine, sizeof nine);  // as a foreign serializer would leave it
  vfleet_wire_BoatStatus good{};
  msgs::BoatStatus good_status = SampleBoatStatus();
  good_status.vehicle_id = "boat-08";
  REQUIRE(cyclonedds::ToWire(good_status, good, arena).empty());
  CHECK(dds_write(writer, &bad) == DDS_RETCODE_BAD_PARAMETER);
  REQUIRE(dds_write(writer, &good) == DDS_RETCODE_OK);

  std::vector<msgs::BoatStatus> delivered;
  CHECK(WaitUntil(
      *bus,
      [&] {
        for (auto& st : reader->Take()) delivered.push_back(st);
        return !delivered.empty();
      },
      Clock::now() + kPatience));
  REQUIRE(delivered.size() == 1);
  CHECK(delivered.front().vehicle_id == "boat-08");
  CHECK(reader->rejected() == 0);  // nothing bad reached the bus
  CHECK(dds_delete(raw) == DDS_RETCODE_OK);
}

}  // namespace
}  // namespace vfleet::transport::test
