#pragma once
// The loopback-only rule, checked in code on the participant QoS a profile produced (Fast DDS
// never says when it fell back to its defaults; docs/dds.md §0 and §1.1).
//
// Loopback-only means all of:
//  - useBuiltinTransports is false and userTransports is not empty;
//  - every UDPv4 transport whitelists 127.0.0.1 and nothing else, with maxInitialPeersRange in
//    [kMinInitialPeersRange, kMaxInitialPeersRange]; SHM transports are allowed; any other kind
//    is refused;
//  - metatraffic and default unicast locators and initial peers are non-empty and each is
//    UDPv4 127.0.0.1 or SHM (an empty list makes Fast DDS add its multicast/all-interface ones);
//  - no multicast locators, no external locators, and discovery servers (if any) on 127.0.0.1;
//    a client of discovery servers (discoveryProtocol CLIENT or SUPER_CLIENT) needs no initial
//    peers but at least one server.

#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "common/core/result.hpp"
#include "common/transport/fastdds/profile.hpp"

namespace vfleet::transport::fastdds {

// Participants on one host find each other only if their ids are below this range (Fast DDS's
// default, 4, silently broke a 12-process test): fleets of 30+ boats plus services share a host.
inline constexpr std::uint32_t kMinInitialPeersRange = 64;
// ... and no further than this: discovery goes to 7400 + 250 * domain + 10 + 2 * id (and + 1) for
// ids below the range, so with 120 it stays below the next domain's first port (250 on). With
// 128, two fleets on domains 60 and 61 discovered each other: one failed its checks, one hung.
inline constexpr std::uint32_t kMaxInitialPeersRange = 120;

struct TransportFindings {
  Errors problems;      // empty: the participant would stay on 127.0.0.1
  std::string summary;  // what the transports and locators are
};

// `where` prefixes every problem (the profile file).
TransportFindings InspectTransport(const eprosima::fastdds::dds::DomainParticipantQos& qos,
                                   const std::string& where);

// The text for Bus::transport_description(), or every reason the profile may not be used. A
// profile that is not loopback-only is accepted only with allow_lan.
Result<std::string> VerifyTransport(const LoadedProfile& profile, bool allow_lan);

}  // namespace vfleet::transport::fastdds
