// The Cyclone DDS configuration: loading, the loopback-only verification, and that CreateBus
// runs on exactly the verified text. Configurations that fail the check (or are not meant to
// pass it) never reach dds_create_domain, so nothing here can send a packet.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "common/transport/bus.hpp"
#include "common/transport/cyclonedds/config.hpp"
#include "tests/support/peer_process.hpp"
#include "tests/support/scoped_env.hpp"

namespace vfleet::transport::test {
namespace {

using Catch::Matchers::Contains;
using cyclonedds::LoadConfig;
using cyclonedds::VerifyConfig;

const std::string kDeployed = VFLEET_SOURCE_DIR "/deploy/dds/cyclonedds-loopback.xml";

std::string Read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A configuration file for one test, removed afterwards.
class TempConfig {
 public:
  explicit TempConfig(const std::string& text) {
    static int counter = 0;
    path_ = "/tmp/vfleet-cyclone-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".xml";
    std::ofstream(path_) << text;
  }
  ~TempConfig() { std::remove(path_.c_str()); }
  TempConfig(const TempConfig&) = delete;
  TempConfig& operator=(const TempConfig&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The deployed configuration with `from` replaced by `to` (which must occur).
std::string Deployed(const std::string& from = "", const std::string& to = "") {
  std::string text = Read(kDeployed);
  if (from.empty()) return text;
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// Why the configuration `text` may not be used (empty if it may).
std::string Refusal(const std::string& text, bool allow_lan = false, int domain = 7) {
  TempConfig file(text);
  auto loaded = LoadConfig(file.path(), domain);
  if (!loaded) return ToString(loaded.errors());
  auto verified = VerifyConfig(*loaded, allow_lan);
  return verified ? std::string() : ToString(verified.errors());
}

std::string CreateBusError(const BusOptions& options) {
  auto bus = CreateBus(options);
  return bus ? std::string("(the bus started)") : ToString(bus.errors());
}

TEST_CASE("the deployed Cyclone configuration passes the loopback check", "[transport][cyclonedds][config]") {
  auto loaded = LoadConfig(kDeployed, 7);
  REQUIRE(loaded.ok());
  auto verified = VerifyConfig(*loaded, false);
  INFO((verified ? std::string() : ToString(verified.errors())));
  REQUIRE(verified.ok());
  CHECK_THAT(*verified, Contains("UDPv4 on lo (127.0.0.1)"));
  CHECK_THAT(*verified, Contains("multicast off"));
  CHECK_THAT(*verified, Contains("peers 127.0.0.1"));
  CHECK_THAT(*verified, Contains("participant index auto (max 119)"));
  CHECK_THAT(*verified, Contains("[verified]"));
}

TEST_CASE("the default configuration is the source tree's: the variable and profile_path replace it",
          "[transport][cyclonedds][config]") {
  ScopedEnv unset(cyclonedds::kConfigEnvironmentVariable, nullptr);
  CHECK(cyclonedds::ResolveConfigPath(BusOptions{}) == kDeployed);
  ScopedEnv set(cyclonedds::kConfigEnvironmentVariable, "/somewhere/from-env.xml");
  CHECK(cyclonedds::ResolveConfigPath(BusOptions{}) == "/somewhere/from-env.xml");
  BusOptions options;
  options.profile_path = "/somewhere/explicit.xml";
  CHECK(cyclonedds::ResolveConfigPath(options) == "/somewhere/explicit.xml");
}

TEST_CASE("CreateBus refuses a missing or malformed Cyclone configuration, naming the file and line",
          "[transport][cyclonedds][config]") {
  BusOptions options;
  options.domain_id = TestDomainId();
  options.profile_path = "/nonexistent/vfleet/cyclonedds-loopback.xml";
  CHECK_THAT(CreateBusError(options), Contains("/nonexistent/vfleet/cyclonedds-loopback.xml: the Cyclone DDS "
                                               "configuration does not exist"));
  TempConfig broken(Deployed("</General>", "</Genral>"));
  options.profile_path = broken.path();
  // tinyxml2 names the line where the mismatched element opened.
  const std::string deployed = Deployed();
  const auto lines_before = std::count(deployed.begin(), deployed.begin() + deployed.find("<General>"), '\n');
  CHECK_THAT(CreateBusError(options), Contains(":" + std::to_string(lines_before + 1) + ": not well-formed XML"));
  TempConfig fast_profile("<dds><profiles/></dds>");
  options.profile_path = fast_profile.path();
  CHECK_THAT(CreateBusError(options), Contains("the root element is <dds>, not <CycloneDDS>"));
}

TEST_CASE("a configuration whose Domain does not apply to the bus's domain is refused",
          "[transport][cyclonedds][config]") {
  CHECK_THAT(Refusal(Deployed("<Domain Id=\"any\">", "<Domain Id=\"3\">"), false, 7),
             Contains("<Domain Id=\"3\"> does not apply to domain 7: Cyclone would run that domain on its defaults"));
  CHECK(Refusal(Deployed("<Domain Id=\"any\">", "<Domain Id=\"7\">"), false, 7).empty());
  CHECK(Refusal(Deployed("<Domain Id=\"any\">", "<Domain>"), false, 7).empty());
  CHECK_THAT(Refusal(Deployed("</CycloneDDS>", "<Domain Id=\"8\"/></CycloneDDS>")),
             Contains("needs exactly one <Domain>, not 2"));
}

TEST_CASE("the loopback check refuses every way a Cyclone configuration can leave loopback",
          "[transport][cyclonedds][config]") {
  const std::vector<std::pair<std::string, std::pair<std::string, std::string>>> cases = {
      {"NetworkInterface 'eth0' is not the loopback interface lo",
       {"<NetworkInterface name=\"lo\"/>", "<NetworkInterface name=\"eth0\"/>"}},
      {"NetworkInterface '192.168.1.5' is not the loopback interface lo",
       {"<NetworkInterface name=\"lo\"/>", "<NetworkInterface address=\"192.168.1.5\"/>"}},
      {"autodetermine=\"true\" lets Cyclone choose an external interface",
       {"<NetworkInterface name=\"lo\"/>", "<NetworkInterface autodetermine=\"true\"/>"}},
      {"General/Interfaces must list NetworkInterface name=\"lo\"",
       {"<NetworkInterface name=\"lo\"/>", ""}},
      {"AllowMulticast is 'true', not false", {"<AllowMulticast>false", "<AllowMulticast>true"}},
      {"AllowMulticast is 'spdp', not false", {"<AllowMulticast>false", "<AllowMulticast>spdp"}},
      {"General/AllowMulticast must be false", {"<AllowMulticast>false</AllowMulticast>", ""}},
      // Cyclone reads element names regardless of case: so does the check.
      {"AllowMulticast is 'true', not false",
       {"<AllowMulticast>false</AllowMulticast>", "<allowmulticast>true</allowmulticast>"}},
      {"<AllowMulticast> appears more than once",
       {"<AllowMulticast>false</AllowMulticast>",
        "<AllowMulticast>false</AllowMulticast><AllowMulticast>true</AllowMulticast>"}},
      {"ExternalNetworkAddress '10.0.0.1' advertises a non-loopback address",
       {"</General>", "<ExternalNetworkAddress>10.0.0.1</ExternalNetworkAddress></General>"}},
      {"Transport 'tcp' is not udp", {"</General>", "<Transport>tcp</Transport></General>"}},
      {"TCP/Enable must be false", {"</Domain>", "<TCP><Enable>true</Enable></TCP></Domain>"}},
      {"SharedMemory/Enable must be false",
       {"</Domain>", "<SharedMemory><Enable>true</Enable></SharedMemory></Domain>"}},
      {"Discovery/ParticipantIndex must be auto", {"<ParticipantIndex>auto</ParticipantIndex>", ""}},
      {"ParticipantIndex 'none' is neither auto nor a number",
       {"<ParticipantIndex>auto", "<ParticipantIndex>none"}},
      {"MaxAutoParticipantIndex must be at least 63",
       {"<MaxAutoParticipantIndex>119", "<MaxAutoParticipantIndex>9"}},
      {"MaxAutoParticipantIndex must be at least 63",
       {"<MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>", ""}},
      {"MaxAutoParticipantIndex must be at most 119: discovery would reach the next domain's ports",
       {"<MaxAutoParticipantIndex>119", "<MaxAutoParticipantIndex>127"}},
      {"Peer '192.168.1.20' is not on 127.0.0.1", {"<Peer address=\"127.0.0.1\"/>", "<Peer address=\"192.168.1.20\"/>"}},
      {"Discovery/Peers must list Peer address=\"127.0.0.1\"", {"<Peer address=\"127.0.0.1\"/>", ""}},
      {"refers to an environment variable", {"<Peer address=\"127.0.0.1\"/>", "<Peer address=\"${PEER}\"/>"}},
      // Cyclone joins the text around a comment or CDATA: "false,true" would be multicast on.
      {"<AllowMulticast> must hold plain text only",
       {"<AllowMulticast>false</AllowMulticast>", "<AllowMulticast>false<!-- -->,true</AllowMulticast>"}},
      {"<AllowMulticast> must hold plain text only",
       {"<AllowMulticast>false</AllowMulticast>", "<AllowMulticast>false<![CDATA[,true]]></AllowMulticast>"}},
      {"<Group> inside <Peers>: only <Peer> is verified there",
       {"<Peer address=\"127.0.0.1\"/>",
        "<Peer address=\"127.0.0.1\"/><Group><Peer address=\"192.168.1.20\"/></Group>"}},
      {"<PubSubMessageExchange> inside <Interfaces>",
       {"<NetworkInterface name=\"lo\"/>", "<NetworkInterface name=\"lo\"/><PubSubMessageExchange/>"}},
      {"attribute address appears more than once",
       {"<Peer address=\"127.0.0.1\"/>", "<Peer address=\"127.0.0.1\" Address=\"192.168.1.20\"/>"}},
  };
  for (const auto& [expected, change] : cases) {
    INFO("replacing " << change.first << " with " << change.second);
    const std::string why = Refusal(Deployed(change.first, change.second));
    CHECK_THAT(why, Contains(expected));
    CHECK_THAT(why, Contains("refusing to start"));
  }
  // Cyclone matches attribute names regardless of case too ("Address" is its own spelling).
  CHECK(Refusal(Deployed("<Peer address=\"127.0.0.1\"/>", "<Peer Address=\"127.0.0.1\"/>")).empty());
  CHECK(Refusal(Deployed("<NetworkInterface name=\"lo\"/>", "<NetworkInterface Name=\"lo\"/>")).empty());
  CHECK_THAT(Refusal(Deployed("<Peer address=\"127.0.0.1\"/>", "<Peer Address=\"192.168.1.20\"/>")),
             Contains("Peer '192.168.1.20' is not on 127.0.0.1"));
  // Both loopback spellings of a peer, with or without a port, are fine.
  CHECK(Refusal(Deployed("<Peer address=\"127.0.0.1\"/>", "<Peer address=\"localhost:7410\"/>")).empty());
}

// What tinyxml2 would read one way and Cyclone another: refused before Cyclone sees the file.
TEST_CASE("a Cyclone configuration that Cyclone would read differently from the check is refused",
          "[transport][cyclonedds][config]") {
  // Settings after the root element would be applied as a second fragment.
  CHECK_THAT(Refusal(Deployed() + "<General><AllowMulticast>true</AllowMulticast></General>"),
             Contains("<General> after the root element"));
  // Settings directly under the root apply to every domain.
  CHECK_THAT(Refusal(Deployed("</CycloneDDS>", "<General><AllowMulticast>true</AllowMulticast></General></CycloneDDS>")),
             Contains("<General> directly in <CycloneDDS>"));
  // A Domain for another id, spelled in lower case or with the deprecated <Id> element, would
  // leave this domain on Cyclone's defaults.
  CHECK_THAT(Refusal(Deployed("<Domain Id=\"any\">", "<Domain id=\"5\">"), false, 7),
             Contains("<Domain Id=\"5\"> does not apply to domain 7"));
  CHECK_THAT(Refusal(Deployed("<Domain Id=\"any\">", "<Domain><Id>5</Id>")), Contains("<Id> inside <Domain>"));
  CHECK_THAT(Refusal("\xEF\xBB\xBF" + Deployed()), Contains("byte-order mark"));
}

TEST_CASE("an abbreviated element name is refused by Cyclone and not guessed",
          "[transport][cyclonedds][config]") {
  // A configuration string would let Cyclone match "Disc" to Discovery; the file the bus hands it
  // is parsed strictly, so the peer below never gets a chance.
  TempConfig abbreviated(Deployed("</Domain>", "<Disc><Peers><Peer address=\"192.0.2.9\"/></Peers></Disc></Domain>"));
  BusOptions options;
  options.domain_id = TestDomainId();
  options.profile_path = abbreviated.path();
  CHECK_THAT(CreateBusError(options), Contains("Cyclone DDS refused the configuration"));
}

TEST_CASE("a domain whose participant ports would pass 65535 is refused", "[transport][cyclonedds][config]") {
  BusOptions options;
  options.domain_id = 232;  // 7410 + 250 * 232 + 2 * 119 + 1 > 65535
  CHECK_THAT(CreateBusError(options), Contains("would need UDP port 65649: choose a lower domain id"));
}

TEST_CASE("a LAN Cyclone configuration is accepted only with allow_lan, and says so",
          "[transport][cyclonedds][config]") {
  const std::string lan = Deployed("<NetworkInterface name=\"lo\"/>", "<NetworkInterface name=\"eth0\"/>");
  CHECK_THAT(Refusal(lan, false), Contains("not loopback-only"));
  TempConfig file(lan);
  auto loaded = LoadConfig(file.path(), 7);
  REQUIRE(loaded.ok());
  auto verified = VerifyConfig(*loaded, true);
  REQUIRE(verified.ok());
  CHECK_THAT(*verified, Contains("[LAN allowed: NetworkInterface 'eth0' is not the loopback interface lo]"));

  // The deployed LAN example: refused by default, accepted with allow_lan, saying why.
  auto example = LoadConfig(VFLEET_SOURCE_DIR "/deploy/dds/cyclonedds-lan.xml", 7);
  REQUIRE(example.ok());
  auto refused = VerifyConfig(*example, false);
  REQUIRE_FALSE(refused.ok());
  CHECK_THAT(ToString(refused.errors()), Contains("Peer '192.168.1.10' is not on 127.0.0.1"));
  auto allowed = VerifyConfig(*example, true);
  REQUIRE(allowed.ok());
  CHECK_THAT(*allowed, Contains("[LAN allowed: NetworkInterface 'eth0' is not the loopback interface lo; Peer"));
}

TEST_CASE("a configuration Cyclone itself rejects is refused, not replaced by defaults",
          "[transport][cyclonedds][config]") {
  TempConfig unknown(Deployed("</General>", "<NoSuchSetting>1</NoSuchSetting></General>"));
  BusOptions options;
  options.domain_id = TestDomainId();
  options.profile_path = unknown.path();
  CHECK_THAT(CreateBusError(options), Contains("Cyclone DDS refused the configuration for domain"));
}

TEST_CASE("$CYCLONEDDS_URI plays no part: the bus runs on the verified text",
          "[transport][cyclonedds][config]") {
  // Were Cyclone to read this broken file, creating the domain would fail.
  TempConfig broken("<CycloneDDS><Domain><General><AllowMulticast>true</General></Domain>");
  const std::string uri = "file://" + broken.path();
  ScopedEnv env("CYCLONEDDS_URI", uri.c_str());
  BusOptions options;
  options.domain_id = TestDomainId();
  auto bus = CreateBus(options);
  INFO((bus ? std::string() : ToString(bus.errors())));
  REQUIRE(bus.ok());
  CHECK_THAT((*bus)->transport_description(), Contains("[verified]"));
}

TEST_CASE("two buses of one process on one domain must use the same configuration",
          "[transport][cyclonedds][config]") {
  BusOptions options;
  options.domain_id = TestDomainId();
  auto first = CreateBus(options);
  REQUIRE(first.ok());
  auto second = CreateBus(options);
  CHECK(second.ok());
  TempConfig other(Deployed("<MaxAutoParticipantIndex>119", "<MaxAutoParticipantIndex>100"));
  options.profile_path = other.path();
  CHECK_THAT(CreateBusError(options), Contains("already runs in this process with another Cyclone DDS configuration"));
}

}  // namespace
}  // namespace vfleet::transport::test
