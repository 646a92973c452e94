// Profile loading and the loopback-only verification. No participant is created from a profile
// that fails (or is not meant to pass) the check, so nothing here can send a packet.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/transport/bus.hpp"
#include "common/transport/discovery_server.hpp"
#include "common/transport/fastdds/discovery_client.hpp"
#include "common/transport/fastdds/profile.hpp"
#include "common/transport/fastdds/transport_check.hpp"
#include "tests/support/scoped_env.hpp"

namespace vfleet::transport::test {
namespace {

using Catch::Matchers::Contains;
using fastdds::LoadProfile;
using fastdds::VerifyTransport;

std::string Fixture(const std::string& name) {
  return std::string(VFLEET_TRANSPORT_TEST_DIR "/profiles/") + name;
}
std::string Deployed(const std::string& name) { return std::string(VFLEET_SOURCE_DIR "/deploy/dds/") + name; }

// Why the profile at `path` may not be used (empty if it may).
std::string Refusal(const std::string& path, bool allow_lan = false) {
  auto loaded = LoadProfile(path);
  if (!loaded) return ToString(loaded.errors());
  auto verified = VerifyTransport(*loaded, allow_lan);
  return verified ? std::string() : ToString(verified.errors());
}

std::string CreateBusError(const BusOptions& options) {
  auto bus = CreateBus(options);
  return bus ? std::string("(the bus started)") : ToString(bus.errors());
}

TEST_CASE("the deployed loopback profile passes the loopback check", "[transport][profile]") {
  auto loaded = LoadProfile(Deployed("fastdds-loopback.xml"));
  REQUIRE(loaded.ok());
  CHECK(loaded->profile_name == "vfleet_loopback");
  auto verified = VerifyTransport(*loaded, false);
  INFO((verified ? *verified : ToString(verified.errors())));
  REQUIRE(verified.ok());
  CHECK_THAT(*verified, Contains("UDPv4 on 127.0.0.1 (initial peers range 120)"));
  CHECK_THAT(*verified, Contains("no multicast"));
  CHECK_THAT(*verified, Contains("[verified]"));
}

TEST_CASE("the default profile is the source tree's loopback profile", "[transport][profile]") {
  ScopedEnv unset(fastdds::kProfileEnvironmentVariable, nullptr);
  CHECK(fastdds::ResolveProfilePath(BusOptions{}) == fastdds::DefaultProfilePath());
  CHECK_THAT(fastdds::DefaultProfilePath(), Contains("deploy/dds/fastdds-loopback.xml"));
}

TEST_CASE("VFLEET_DDS_PROFILE replaces the default and BusOptions::profile_path replaces both",
          "[transport][profile]") {
  ScopedEnv env(fastdds::kProfileEnvironmentVariable, "/somewhere/env.xml");
  BusOptions options;
  CHECK(fastdds::ResolveProfilePath(options) == "/somewhere/env.xml");
  options.profile_path = "/somewhere/explicit.xml";
  CHECK(fastdds::ResolveProfilePath(options) == "/somewhere/explicit.xml");
}

TEST_CASE("CreateBus refuses a missing profile, naming the file", "[transport][profile]") {
  BusOptions options;
  options.profile_path = "/nonexistent/vfleet/fastdds-loopback.xml";
  const std::string error = CreateBusError(options);
  CHECK_THAT(error, Contains("/nonexistent/vfleet/fastdds-loopback.xml: the DDS profile does not exist"));
}

TEST_CASE("CreateBus refuses a profile that is not well-formed XML, with the line", "[transport][profile]") {
  BusOptions options;
  options.profile_path = Fixture("broken.xml");
  const std::string error = CreateBusError(options);
  CHECK_THAT(error, Contains("broken.xml: not a well-formed XML file"));
  CHECK_THAT(error, Contains("Line number=6: XMLElement name=rtps"));  // the unclosed element
}

TEST_CASE("CreateBus refuses a profile that uses Fast DDS's builtin transports", "[transport][profile]") {
  BusOptions options;
  options.profile_path = Fixture("builtin-transports.xml");
  const std::string error = CreateBusError(options);
  CHECK_THAT(
      error,
      Contains("builtin-transports.xml: participant profile 'vfleet_test_builtin' is not loopback-only"));
  CHECK_THAT(error, Contains("useBuiltinTransports is true"));
  CHECK_THAT(error, Contains("userTransports is empty"));
}

TEST_CASE("CreateBus refuses a bad profile named by VFLEET_DDS_PROFILE", "[transport][profile]") {
  ScopedEnv env(fastdds::kProfileEnvironmentVariable, Fixture("builtin-transports.xml").c_str());
  CHECK_THAT(CreateBusError(BusOptions{}), Contains("builtin-transports.xml: participant profile"));
}

TEST_CASE("the loopback check refuses every way a profile can leave loopback", "[transport][profile]") {
  SECTION("a UDPv4 transport without whitelist") {
    CHECK_THAT(Refusal(Fixture("any-interface.xml")),
               Contains("userTransports[0] (UDPv4) has no interfaceWhiteList: it would use every interface"));
  }
  SECTION("a whitelist without locator lists (Fast DDS would still multicast)") {
    const std::string error = Refusal(Fixture("whitelist-only.xml"));
    CHECK_THAT(error, Contains("metatrafficUnicastLocatorList is empty"));
    CHECK_THAT(error, Contains("defaultUnicastLocatorList is empty"));
    CHECK_THAT(error, Contains("initialPeersList is empty"));
  }
  SECTION("multicast locators and a peer on another host") {
    const std::string error = Refusal(Fixture("multicast.xml"));
    CHECK_THAT(error, Contains("metatrafficMulticastLocatorList contains UDPv4:[239.255.0.1]"));
    CHECK_THAT(error, Contains("initialPeersList contains UDPv4:[10.1.2.3]"));
  }
  SECTION("the default initial peers range of 4") {
    CHECK_THAT(Refusal(Fixture("small-peer-range.xml")), Contains("has maxInitialPeersRange 4"));
  }
  SECTION("an initial peers range that reaches the next domain's ports") {
    CHECK_THAT(Refusal(Fixture("wide-peer-range.xml")),
               Contains("has maxInitialPeersRange 128: discovery would reach the next domain's ports"));
  }
  SECTION("the deployed LAN profile, unless a LAN profile was asked for") {
    const std::string error = Refusal(Deployed("fastdds-lan.xml"));
    CHECK_THAT(error, Contains("participant profile 'vfleet_lan' is not loopback-only"));
    CHECK_THAT(error, Contains("whitelists 192.168.1.10"));
    CHECK_THAT(error, Contains("BusOptions::allow_lan"));
  }
}

TEST_CASE("a LAN profile is accepted only with allow_lan, and says so", "[transport][profile]") {
  auto loaded = LoadProfile(Deployed("fastdds-lan.xml"));
  REQUIRE(loaded.ok());
  auto verified = VerifyTransport(*loaded, true);
  REQUIRE(verified.ok());
  CHECK_THAT(*verified, Contains("NOT loopback-only"));
  CHECK_THAT(*verified, Contains("LAN allowed"));
}

TEST_CASE("SHM next to UDPv4 on 127.0.0.1 is loopback-only", "[transport][profile]") {
  CHECK(Refusal(Fixture("shm-and-udp.xml")).empty());
}

TEST_CASE("a profile Fast DDS itself rejects is refused, not replaced by defaults", "[transport][profile]") {
  CHECK_THAT(Refusal(Fixture("unknown-element.xml")), Contains("unknown-element.xml: Fast DDS"));
}

TEST_CASE("a file with several participant profiles and no default one is refused", "[transport][profile]") {
  CHECK_THAT(Refusal(Fixture("two-profiles.xml")),
             Contains("2 participant profiles ('vfleet_test_first', 'vfleet_test_second')"));
}

TEST_CASE("two files defining the same profile name in one process are refused", "[transport][profile]") {
  // Fast DDS would silently keep the first definition and the second file would seem to pass.
  REQUIRE(Refusal(Fixture("clash-a.xml")).empty());
  CHECK_THAT(Refusal(Fixture("clash-b.xml")),
             Contains("participant profile 'vfleet_test_clash' is already defined in this process by"));
  CHECK(Refusal(Fixture("clash-a.xml")).empty());  // loading the same file again is fine
}

TEST_CASE("a client of a discovery server on 127.0.0.1 is loopback-only and says so", "[transport][profile]") {
  auto loaded = LoadProfile(Deployed("fastdds-loopback.xml"));
  REQUIRE(loaded.ok());
  fastdds::LoadedProfile client = *loaded;
  REQUIRE(fastdds::MakeDiscoveryClient(client.qos, {"127.0.0.1", 11811}, client.path).ok());
  CHECK(client.qos.wire_protocol().builtin.initialPeersList.empty());
  auto verified = VerifyTransport(client, false);
  INFO((verified ? *verified : ToString(verified.errors())));
  REQUIRE(verified.ok());
  CHECK_THAT(*verified, Contains("discovery via server UDPv4:[127.0.0.1]:11811 (CLIENT), no multicast [verified]"));

  SECTION("a profile that chose its discovery already is refused, naming it") {
    auto again = fastdds::MakeDiscoveryClient(client.qos, {"127.0.0.1", 11811}, client.path);
    REQUIRE_FALSE(again.ok());
    CHECK_THAT(ToString(again.errors()), Contains("fastdds-loopback.xml: the profile already sets discoveryProtocol CLIENT"));
  }
  SECTION("a client without a server finds nobody: refused") {
    client.qos.wire_protocol().builtin.discovery_config.m_DiscoveryServers.clear();
    CHECK_THAT(ToString(VerifyTransport(client, false).errors()), Contains("no discovery server is listed"));
  }
}

TEST_CASE("a discovery server on another host is a LAN: refused without allow_lan", "[transport][profile]") {
  auto loaded = LoadProfile(Deployed("fastdds-loopback.xml"));
  REQUIRE(loaded.ok());
  fastdds::LoadedProfile client = *loaded;
  REQUIRE(fastdds::MakeDiscoveryClient(client.qos, {"10.231.0.1", 11811}, client.path).ok());
  auto refused = VerifyTransport(client, false);
  REQUIRE_FALSE(refused.ok());
  CHECK_THAT(ToString(refused.errors()),
             Contains("a discovery server's metatrafficUnicastLocatorList contains UDPv4:[10.231.0.1]:11811: not 127.0.0.1"));
  auto lan = VerifyTransport(client, true);
  REQUIRE(lan.ok());
  CHECK_THAT(*lan, Contains("discovery via server UDPv4:[10.231.0.1]:11811 (CLIENT), NOT loopback-only"));
}

TEST_CASE("the discovery server's own profile is one Fast DDS reads as written", "[transport][profile]") {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("vfleet-discovery-server-" + std::to_string(getpid()) + ".xml")).string();
  std::ofstream(path) << DiscoveryServerProfileXml({"127.0.0.1", 11811});
  auto loaded = LoadProfile(path);
  std::remove(path.c_str());
  REQUIRE(loaded.ok());
  CHECK(loaded->profile_name == "vfleet_discovery_server");
  const auto& builtin = loaded->qos.wire_protocol().builtin;
  CHECK(builtin.discovery_config.discoveryProtocol == eprosima::fastrtps::rtps::DiscoveryProtocol::SERVER);
  std::ostringstream prefix;
  prefix << loaded->qos.wire_protocol().prefix;
  CHECK(prefix.str() == kDiscoveryServerGuidPrefix);
  // vfleet's own processes are never servers: the check says so rather than pass it.
  CHECK_THAT(ToString(VerifyTransport(*loaded, false).errors()), Contains("discoveryProtocol is SERVER"));
  CHECK_FALSE(loaded->qos.transport().use_builtin_transports);
}

}  // namespace
}  // namespace vfleet::transport::test
