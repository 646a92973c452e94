// Fast DDS and Cyclone DDS on one bus: this test program runs on one backend, its peer
// (VFLEET_INTEROP_PEER, transport_peer of a build on the other backend) on the other. Every topic
// must cross unchanged in both directions, and transient-local data must reach a late joiner of
// either vendor (type names, @final/XCDR1, keys, QoS and durability-service depth all have to
// agree: docs/dds.md §2).
#include <catch2/catch.hpp>

#include <string>

#include "common/transport/bus.hpp"
#include "tests/unit/transport/peer_cases.hpp"

namespace vfleet::transport::test {
namespace {

const std::string kOtherVendorPeer = VFLEET_INTEROP_PEER;

TEST_CASE("interop: every topic crosses from the other vendor's process to this one", "[transport][interop]") {
  INFO("this process: " << BackendName());
  ExpectEveryTopicFrom(kOtherVendorPeer);
}

TEST_CASE("interop: every topic crosses from this process to the other vendor's", "[transport][interop]") {
  INFO("this process: " << BackendName());
  PublishEveryTopicTo(kOtherVendorPeer);
}

TEST_CASE("interop: a late joiner of the other vendor gets every transient-local topic", "[transport][interop]") {
  LateJoinerGetsTransientLocal(kOtherVendorPeer);
}

TEST_CASE("interop: joining late, this process gets the other vendor's transient-local topics",
          "[transport][interop]") {
  JoinLateToPeersTransientLocal(kOtherVendorPeer);
}

#ifdef VFLEET_INTEROP_BAD_SAMPLE_PEER
// Fast DDS serializes an impossible enumerator that Cyclone's own writer refuses: a Cyclone reader
// must drop it (Cyclone's deserializer rejects it before the bus sees it, so rejected() does not
// count it) and still deliver the good sample after it.
TEST_CASE("interop: a Fast DDS writer's out-of-range enumerator never reaches a Cyclone reader",
          "[transport][interop]") {
  const std::uint64_t counted = OnlyTheGoodSampleArrives(VFLEET_INTEROP_BAD_SAMPLE_PEER);
  CHECK(counted == 0);  // dropped by Cyclone (it logs "deserialization ... failed"), not by the bus
}
#endif

}  // namespace
}  // namespace vfleet::transport::test
