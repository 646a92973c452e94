#include "common/transport/discovery_server.hpp"

#include <arpa/inet.h>

namespace vfleet::transport {

Result<DiscoveryServer> ParseDiscoveryServer(const std::string& text, const std::string& where) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
    return Error{where, "expected ADDRESS:PORT (e.g. 192.168.1.10:11811), got '" + text + "'"};
  }
  DiscoveryServer server;
  server.address = text.substr(0, colon);
  in_addr parsed{};
  if (inet_pton(AF_INET, server.address.c_str(), &parsed) != 1) {
    return Error{where, "'" + server.address + "' is not a dotted IPv4 address (a server is named by address, not by host name)"};
  }
  const std::string port = text.substr(colon + 1);
  if (port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos || std::stoi(port) < 1 ||
      std::stoi(port) > 65535) {
    return Error{where, "port '" + port + "' is not a number in 1..65535"};
  }
  server.port = static_cast<std::uint16_t>(std::stoi(port));
  return server;
}

std::string DiscoveryServerProfileXml(const DiscoveryServer& server) {
  // Fast DDS sends to a locator of its own host through 127.0.0.1: the clients on the server's
  // host reach it there, so a server on a LAN address listens on loopback too.
  std::string whitelist = "<address>" + server.address + "</address>";
  std::string locators = "<locator><udpv4><address>" + server.address + "</address><port>" +
                         std::to_string(server.port) + "</port></udpv4></locator>";
  if (!server.loopback()) {
    whitelist = "<address>127.0.0.1</address>" + whitelist;
    locators += "<locator><udpv4><address>127.0.0.1</address><port>" + std::to_string(server.port) +
                "</port></udpv4></locator>";
  }
  return "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
         // No two dashes in a row inside an XML comment: the option's name is left out.
         "<!-- Written by vfleet-launch for a discovery server at " + server.ToString() +
         " (fast-discovery-server -x FILE) -->\n"
         "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\">\n"
         "  <profiles>\n"
         "    <transport_descriptors>\n"
         "      <transport_descriptor>\n"
         "        <transport_id>vfleet_discovery_server_udp</transport_id>\n"
         "        <type>UDPv4</type>\n"
         "        <interfaceWhiteList>" + whitelist + "</interfaceWhiteList>\n"
         "      </transport_descriptor>\n"
         "    </transport_descriptors>\n"
         "    <participant profile_name=\"vfleet_discovery_server\" is_default_profile=\"true\">\n"
         "      <rtps>\n"
         "        <prefix>" + std::string(kDiscoveryServerGuidPrefix) + "</prefix>\n"
         "        <useBuiltinTransports>false</useBuiltinTransports>\n"
         "        <userTransports><transport_id>vfleet_discovery_server_udp</transport_id></userTransports>\n"
         "        <builtin>\n"
         "          <discovery_config><discoveryProtocol>SERVER</discoveryProtocol></discovery_config>\n"
         "          <metatrafficUnicastLocatorList>" + locators + "</metatrafficUnicastLocatorList>\n"
         "        </builtin>\n"
         "        <defaultUnicastLocatorList><locator><udpv4><address>" + server.address +
         "</address></udpv4></locator></defaultUnicastLocatorList>\n"
         "      </rtps>\n"
         "    </participant>\n"
         "  </profiles>\n"
         "</dds>\n";
}

}  // namespace vfleet::transport
