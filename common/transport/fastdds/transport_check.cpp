#include "common/transport/fastdds/transport_check.hpp"

#include <sstream>

#include <fastdds/rtps/transport/TCPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/TCPv6TransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv6TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

namespace vfleet::transport::fastdds {
namespace {

namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastrtps::rtps::LocatorList_t;

constexpr const char* kLoopback = "127.0.0.1";

std::string Describe(const Locator_t& locator) {
  if (locator.kind == LOCATOR_KIND_SHM) return "SHM";
  return IPLocator::to_string(locator);
}

bool IsLoopback(const Locator_t& locator) {
  return locator.kind == LOCATOR_KIND_SHM ||
         (locator.kind == LOCATOR_KIND_UDPv4 && IPLocator::toIPv4string(locator) == kLoopback);
}

class Inspection {
 public:
  explicit Inspection(std::string where) : where_(std::move(where)) {}

  void Problem(std::string message) { findings_.problems.push_back({where_, std::move(message)}); }

  void Transports(const eprosima::fastdds::dds::TransportConfigQos& transport) {
    if (transport.use_builtin_transports) {
      Problem(
          "useBuiltinTransports is true: Fast DDS's builtin transports use every network interface and "
          "multicast discovery; set it false and list loopback userTransports");
    }
    if (transport.user_transports.empty())
      Problem("userTransports is empty: no loopback transport is configured");
    for (std::size_t i = 0; i < transport.user_transports.size(); ++i) {
      const std::string name = "userTransports[" + std::to_string(i) + "]";
      const auto* descriptor = transport.user_transports[i].get();
      if (const auto* udp = dynamic_cast<const rtps::UDPv4TransportDescriptor*>(descriptor)) {
        Udp(name, *udp);
      } else if (dynamic_cast<const rtps::SharedMemTransportDescriptor*>(descriptor) != nullptr) {
        kinds_ += kinds_.empty() ? "SHM" : " + SHM";
      } else {
        const char* kind = dynamic_cast<const rtps::UDPv6TransportDescriptor*>(descriptor)   ? "UDPv6"
                           : dynamic_cast<const rtps::TCPv4TransportDescriptor*>(descriptor) ? "TCPv4"
                           : dynamic_cast<const rtps::TCPv6TransportDescriptor*>(descriptor)
                               ? "TCPv6"
                               : "of an unknown kind";
        Problem(name + " is " + kind + ": only UDPv4 on 127.0.0.1 and SHM are loopback-only");
      }
    }
  }

  // `required`: an empty list makes Fast DDS fill in its defaults, which are not loopback-only.
  void Locators(const char* name, const LocatorList_t& list, bool required) {
    if (required && list.empty()) {
      Problem(std::string(name) + " is empty: Fast DDS then uses multicast and every interface");
    }
    for (const auto& locator : list) {
      if (!IsLoopback(locator))
        Problem(std::string(name) + " contains " + Describe(locator) + ": not 127.0.0.1");
    }
  }

  void Forbidden(const char* name, const LocatorList_t& list) {
    for (const auto& locator : list) Problem(std::string(name) + " contains " + Describe(locator));
  }

  // A client of discovery servers talks discovery to them alone; anything else here is simple
  // discovery, announced to the initial peers.
  void Discovery(const eprosima::fastrtps::rtps::DiscoveryProtocol_t protocol,
                 const eprosima::fastdds::rtps::RemoteServerList_t& servers, const LocatorList_t& initial_peers) {
    using eprosima::fastrtps::rtps::DiscoveryProtocol;
    client_ = protocol == DiscoveryProtocol::CLIENT || protocol == DiscoveryProtocol::SUPER_CLIENT;
    if (protocol != DiscoveryProtocol::SIMPLE && !client_) {
      std::ostringstream name;
      name << protocol;
      Problem("discoveryProtocol is " + name.str() + ": a vfleet process uses simple discovery or is a client of a "
              "discovery server (fast-discovery-server, vfleet-launch --discovery-server)");
    }
    if (!client_) {
      Locators("initialPeersList", initial_peers, true);
      discovery_ = "unicast discovery via 127.0.0.1";
      return;
    }
    Locators("initialPeersList", initial_peers, false);
    if (servers.empty()) Problem("discoveryProtocol is CLIENT but no discovery server is listed: it would find nobody");
    for (const auto& server : servers) {
      for (const auto& locator : server.metatrafficUnicastLocatorList)
        discovery_ += (discovery_.empty() ? "discovery via server " : ", ") + Describe(locator);
    }
    discovery_ += protocol == DiscoveryProtocol::CLIENT ? " (CLIENT)" : " (SUPER_CLIENT)";
  }

  TransportFindings Finish() {
    findings_.summary = (kinds_.empty() ? std::string("no transport") : kinds_) +
                        (findings_.problems.empty() ? ", " + discovery_ + ", no multicast"
                                                    : client_ ? ", " + discovery_ + ", NOT loopback-only"
                                                              : ", NOT loopback-only");
    return std::move(findings_);
  }

 private:
  void Udp(const std::string& name, const rtps::UDPv4TransportDescriptor& udp) {
    if (udp.interfaceWhiteList.empty()) {
      Problem(name + " (UDPv4) has no interfaceWhiteList: it would use every interface");
    }
    for (const auto& address : udp.interfaceWhiteList) {
      if (address != kLoopback)
        Problem(name + " (UDPv4) whitelists " + address + ": only 127.0.0.1 is loopback");
    }
    if (udp.maxInitialPeersRange < kMinInitialPeersRange) {
      Problem(name + " (UDPv4) has maxInitialPeersRange " + std::to_string(udp.maxInitialPeersRange) +
              ": participants beyond that many per host would not discover each other (need >= " +
              std::to_string(kMinInitialPeersRange) + ")");
    }
    if (udp.maxInitialPeersRange > kMaxInitialPeersRange) {
      Problem(name + " (UDPv4) has maxInitialPeersRange " + std::to_string(udp.maxInitialPeersRange) +
              ": discovery would reach the next domain's ports, 250 on (need <= " +
              std::to_string(kMaxInitialPeersRange) + ")");
    }
    std::string on;
    for (const auto& address : udp.interfaceWhiteList) on += (on.empty() ? "" : ", ") + address;
    kinds_ += (kinds_.empty() ? "" : " + ") + std::string("UDPv4 on ") +
              (on.empty() ? "every interface" : on) + " (initial peers range " +
              std::to_string(udp.maxInitialPeersRange) + ")";
  }

  std::string where_;
  std::string kinds_;
  std::string discovery_;
  bool client_ = false;
  TransportFindings findings_;
};

}  // namespace

TransportFindings InspectTransport(const eprosima::fastdds::dds::DomainParticipantQos& qos,
                                   const std::string& where) {
  Inspection inspection(where);
  inspection.Transports(qos.transport());

  const auto& wire = qos.wire_protocol();
  const auto& builtin = wire.builtin;
  inspection.Locators("metatrafficUnicastLocatorList", builtin.metatrafficUnicastLocatorList, true);
  inspection.Locators("defaultUnicastLocatorList", wire.default_unicast_locator_list, true);
  inspection.Discovery(builtin.discovery_config.discoveryProtocol, builtin.discovery_config.m_DiscoveryServers,
                       builtin.initialPeersList);
  inspection.Forbidden("metatrafficMulticastLocatorList", builtin.metatrafficMulticastLocatorList);
  inspection.Forbidden("defaultMulticastLocatorList", wire.default_multicast_locator_list);
  if (!builtin.metatraffic_external_unicast_locators.empty() ||
      !wire.default_external_unicast_locators.empty()) {
    inspection.Problem("external unicast locators are set: they announce addresses other than 127.0.0.1");
  }
  for (const auto& server : builtin.discovery_config.m_DiscoveryServers) {
    inspection.Locators("a discovery server's metatrafficUnicastLocatorList",
                        server.metatrafficUnicastLocatorList, true);
    inspection.Forbidden("a discovery server's metatrafficMulticastLocatorList",
                         server.metatrafficMulticastLocatorList);
  }
  return inspection.Finish();
}

Result<std::string> VerifyTransport(const LoadedProfile& profile, bool allow_lan) {
  TransportFindings findings = InspectTransport(profile.qos, profile.path);
  const std::string head = "Fast DDS profile '" + profile.profile_name + "' (" + profile.path + "): ";
  if (findings.problems.empty()) return head + findings.summary + " [verified]";
  if (!allow_lan) {
    findings.problems.insert(
        findings.problems.begin(),
        Error{profile.path, "participant profile '" + profile.profile_name +
                                "' is not loopback-only and the bus was not asked for a LAN "
                                "profile (BusOptions::allow_lan); refusing to start"});
    return findings.problems;
  }
  std::string why;
  for (const auto& problem : findings.problems) why += (why.empty() ? "" : "; ") + problem.message;
  return head + findings.summary + " [LAN allowed: " + why + "]";
}

}  // namespace vfleet::transport::fastdds
