// What a discovery server and its clients agree on, without the middleware: the server's address
// as the command line gives it, and the profile the server runs from.
#include <catch2/catch.hpp>

#include "common/transport/discovery_server.hpp"

namespace vfleet::transport::test {
namespace {

using Catch::Matchers::Contains;

TEST_CASE("a discovery server is ADDRESS:PORT, IPv4 and a port in 1..65535", "[transport][discovery_server]") {
  auto server = ParseDiscoveryServer("10.231.0.1:11811", "--discovery-server");
  REQUIRE(server.ok());
  CHECK(server->address == "10.231.0.1");
  CHECK(server->port == 11811);
  CHECK(server->ToString() == "10.231.0.1:11811");
  CHECK_FALSE(server->loopback());
  CHECK(ParseDiscoveryServer("127.0.0.1:1", "x")->loopback());
  CHECK(ParseDiscoveryServer("127.0.0.1:65535", "x").ok());

  const auto refusal = [](const std::string& text) {
    auto parsed = ParseDiscoveryServer(text, "--discovery-server");
    return parsed ? std::string("(accepted)") : ToString(parsed.errors());
  };
  CHECK_THAT(refusal("10.231.0.1"), Contains("--discovery-server: expected ADDRESS:PORT"));
  CHECK_THAT(refusal(":11811"), Contains("expected ADDRESS:PORT"));
  CHECK_THAT(refusal("10.231.0.1:"), Contains("expected ADDRESS:PORT"));
  CHECK_THAT(refusal("shore.local:11811"), Contains("'shore.local' is not a dotted IPv4 address"));
  CHECK_THAT(refusal("10.231.0.256:11811"), Contains("not a dotted IPv4 address"));
  CHECK_THAT(refusal("10.231.0.1:0"), Contains("port '0' is not a number in 1..65535"));
  CHECK_THAT(refusal("10.231.0.1:65536"), Contains("port '65536'"));
  CHECK_THAT(refusal("10.231.0.1:-5"), Contains("port '-5'"));
  CHECK_THAT(refusal("10.231.0.1:118111"), Contains("port '118111'"));
  CHECK_THAT(refusal("10.231.0.1:11811 "), Contains("port '11811 '"));
}

TEST_CASE("the server's profile listens on its address and loopback only, with the clients' GUID prefix",
          "[transport][discovery_server]") {
  const std::string xml = DiscoveryServerProfileXml({"10.231.0.1", 11811});
  // Its own host's clients reach it through 127.0.0.1 (Fast DDS sends to a local address there).
  CHECK_THAT(xml, Contains("<interfaceWhiteList><address>127.0.0.1</address><address>10.231.0.1</address>"
                           "</interfaceWhiteList>"));
  CHECK_THAT(xml, Contains("<address>127.0.0.1</address><port>11811</port>"));
  CHECK_THAT(DiscoveryServerProfileXml({"127.0.0.1", 11811}),
             Contains("<interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>"));
  CHECK_THAT(xml, Contains("<useBuiltinTransports>false</useBuiltinTransports>"));
  CHECK_THAT(xml, Contains("<discoveryProtocol>SERVER</discoveryProtocol>"));
  CHECK_THAT(xml, Contains("<address>10.231.0.1</address><port>11811</port>"));
  CHECK_THAT(xml, Contains(std::string("<prefix>") + kDiscoveryServerGuidPrefix + "</prefix>"));
  // Well-formed XML: two dashes in a row only open or close a comment.
  std::string dashes = xml;
  for (const std::string mark : {"<!--", "-->"}) {
    for (auto at = dashes.find(mark); at != std::string::npos; at = dashes.find(mark)) dashes.erase(at, mark.size());
  }
  CHECK(dashes.find("--") == std::string::npos);
}

}  // namespace
}  // namespace vfleet::transport::test
