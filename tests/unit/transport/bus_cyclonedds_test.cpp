// Bus cases that only hold for the Cyclone DDS backend.
#include <catch2/catch.hpp>

#include <string>

#include "common/transport/bus.hpp"
#include "tests/unit/transport/bus_test_support.hpp"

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

}  // namespace
}  // namespace vfleet::transport::test
