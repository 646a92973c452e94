#pragma once
// A Fast DDS discovery server for fleets whose simple discovery floods the network: every
// participant talks discovery to the server alone, not to every other participant. This file
// holds what the server and its clients must agree on (its address and GUID prefix), without
// the middleware: the launcher writes the server's profile from it, the Fast DDS backend makes
// its participant a client of it. Cyclone DDS 0.10 has no such server (docs/dds.md §8).

#include <cstdint>
#include <string>

#include "common/core/result.hpp"

namespace vfleet::transport {

// Where a fleet's discovery server listens: an IPv4 address of one host and a UDP port.
struct DiscoveryServer {
  std::string address;
  std::uint16_t port = 0;
  std::string ToString() const { return address + ":" + std::to_string(port); }
  bool loopback() const { return address == "127.0.0.1"; }
};

inline constexpr const char* kDiscoveryServerEnvironmentVariable = "VFLEET_DISCOVERY_SERVER";

// The GUID prefix of server id 0 (`fastdds discovery -i 0`): clients name their server by it.
inline constexpr const char* kDiscoveryServerGuidPrefix = "44.53.00.5f.45.50.52.4f.53.49.4d.41";

// "ADDR:PORT" with ADDR a dotted IPv4 address and PORT in 1..65535; `where` names the option or
// variable it came from in the error.
Result<DiscoveryServer> ParseDiscoveryServer(const std::string& text, const std::string& where);

// The Fast DDS XML profile the server runs from (fast-discovery-server -x FILE): UDPv4 on the
// server's address and 127.0.0.1 only, no builtin transports (no SHM, no other interface), its
// GUID prefix.
std::string DiscoveryServerProfileXml(const DiscoveryServer& server);

}  // namespace vfleet::transport
