#include "common/transport/fastdds/discovery_client.hpp"

#include <sstream>

#include <fastrtps/utils/IPLocator.h>

namespace vfleet::transport::fastdds {

Result<bool> MakeDiscoveryClient(eprosima::fastdds::dds::DomainParticipantQos& qos, const DiscoveryServer& server,
                                 const std::string& profile_path) {
  using eprosima::fastrtps::rtps::DiscoveryProtocol;
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  if (discovery.discoveryProtocol != DiscoveryProtocol::SIMPLE || !discovery.m_DiscoveryServers.empty()) {
    std::ostringstream protocol;
    protocol << discovery.discoveryProtocol;
    return Error{profile_path, "the profile already sets discoveryProtocol " + protocol.str() +
                                   " or discovery servers; with --discovery-server " + server.ToString() +
                                   " it must use simple discovery (the option makes it a client)"};
  }
  eprosima::fastdds::rtps::RemoteServerAttributes remote;
  if (!remote.ReadguidPrefix(kDiscoveryServerGuidPrefix)) {
    return Error{"discovery_server.hpp", "the server GUID prefix does not parse"};
  }
  eprosima::fastrtps::rtps::Locator_t locator;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, server.address);
  locator.port = server.port;
  remote.metatrafficUnicastLocatorList.push_back(locator);
  discovery.discoveryProtocol = DiscoveryProtocol::CLIENT;
  discovery.m_DiscoveryServers.push_back(remote);
  // A client announces itself to its server only; the peers list of simple discovery goes unused.
  qos.wire_protocol().builtin.initialPeersList.clear();
  return true;
}

}  // namespace vfleet::transport::fastdds
