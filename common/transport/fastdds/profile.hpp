#pragma once
// Finding and loading the Fast DDS XML profile a bus starts from.
//
// Fast DDS only logs a missing or broken profile and carries on with its defaults (UDP on every
// interface plus multicast; docs/dds.md §0), so each step here is checked and reported as
// an Error naming the file. Whether the loaded QoS is loopback-only is checked separately
// (transport_check.hpp), on the very QoS the participant is then created with.

#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "common/core/result.hpp"
#include "common/transport/bus.hpp"

namespace vfleet::transport::fastdds {

inline constexpr const char* kProfileEnvironmentVariable = "VFLEET_DDS_PROFILE";

// deploy/dds/fastdds-loopback.xml of the source tree this library was built from.
std::string DefaultProfilePath();

// BusOptions::profile_path, else $VFLEET_DDS_PROFILE, else DefaultProfilePath().
std::string ResolveProfilePath(const BusOptions& options);

struct LoadedProfile {
  std::string path;          // canonical
  std::string profile_name;  // the <participant> profile the QoS comes from
  eprosima::fastdds::dds::DomainParticipantQos qos;
};

// Loads `path` into Fast DDS and returns the QoS of its participant profile: the only one in the
// file, or the one marked is_default_profile="true". Fast DDS keeps the profiles and transport ids
// of every file loaded by a process in one table and silently keeps the first definition of a
// name, so a name that another file already defined is refused rather than shadowed.
Result<LoadedProfile> LoadProfile(const std::string& path);

}  // namespace vfleet::transport::fastdds
