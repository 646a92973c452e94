#pragma once
// Makes a participant QoS a client of a Fast DDS discovery server (BusOptions::discovery_server):
// discovery with the server alone instead of the profile's simple discovery with every peer.
// The transport check runs afterwards on the result, so on loopback the server must be 127.0.0.1.

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "common/core/result.hpp"
#include "common/transport/discovery_server.hpp"

namespace vfleet::transport::fastdds {

// Refuses a profile that already chose a discovery protocol other than SIMPLE (two places would
// then decide discovery); `profile_path` names it in the error.
Result<bool> MakeDiscoveryClient(eprosima::fastdds::dds::DomainParticipantQos& qos, const DiscoveryServer& server,
                                 const std::string& profile_path);

}  // namespace vfleet::transport::fastdds
