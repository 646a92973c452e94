#pragma once
// Finding, reading and verifying the Cyclone DDS XML configuration a bus starts from.
//
// The file is read here, checked, and exactly that text is handed to dds_create_domain (as a
// private file copy, which Cyclone parses strictly: no trailing fragments, no abbreviated
// element names), so the configuration that was verified is the one Cyclone runs with
// ($CYCLONEDDS_URI plays no part). Cyclone refuses unknown elements itself.
// Cyclone merges what a file says over its defaults, which send multicast on the machine's
// external interface: so the settings that keep traffic on loopback must be present, not merely
// not contradicted (docs/dds.md §0, §1.3).
//
// Loopback-only means all of, in the one <Domain> that applies:
//  - General/Interfaces lists only NetworkInterface name="lo" (or address="127.0.0.1"), with no
//    autodetermine, and the deprecated NetworkInterfaceAddress, if present, says the same;
//  - General/AllowMulticast is false; ExternalNetworkAddress, if present, is 127.0.0.1;
//  - General/Transport, if present, is udp; TCP and SharedMemory are not enabled;
//  - Discovery/ParticipantIndex is auto or a number (Cyclone's default, none, finds nobody without
//    multicast), MaxAutoParticipantIndex in [kMinAutoParticipantIndex, kMaxAutoParticipantIndex],
//    and every Discovery/Peers/Peer is 127.0.0.1 or localhost;
//  - no checked value refers to an environment variable (${...}), which Cyclone would expand, or
//    is split by a comment or CDATA section (Cyclone joins the pieces);
//  - element and attribute names are matched regardless of case, as Cyclone matches them.

#include <string>

#include "common/core/result.hpp"
#include "common/transport/bus.hpp"

namespace vfleet::transport::cyclonedds {

inline constexpr const char* kConfigEnvironmentVariable = "VFLEET_CYCLONEDDS_CONFIG";

// Fast DDS's loopback profile reaches participant ids 0..119; a Cyclone process must reach (and
// be able to take) the indices of a fleet of 30+ boats plus services on one host,
inline constexpr int kMinAutoParticipantIndex = 63;
// ... and no further than the ports of its own domain: index i listens on 7400 + 250 * domain +
// 10 + 2 * i (and + 1), so up to 119 it stays below the next domain's first port (250 on).
inline constexpr int kMaxAutoParticipantIndex = 119;

// deploy/dds/cyclonedds-loopback.xml of the source tree this library was built from.
std::string DefaultConfigPath();

// BusOptions::profile_path, else $VFLEET_CYCLONEDDS_CONFIG, else DefaultConfigPath().
std::string ResolveConfigPath(const BusOptions& options);

struct LoadedConfig {
  std::string path;  // canonical
  std::string text;  // what dds_create_domain gets
};

// Reads `path` and checks that it is well-formed Cyclone XML: one root <CycloneDDS> holding only
// one <Domain>, whose Id is "any" or `domain_id`; no byte-order mark.
Result<LoadedConfig> LoadConfig(const std::string& path, int domain_id);

struct ConfigFindings {
  Errors problems;      // empty: the domain would stay on 127.0.0.1
  std::string summary;  // what the interfaces and peers are
  int highest_participant_index = 0;  // the largest index a participant may take
};

// `text` must be a configuration LoadConfig accepted.
ConfigFindings InspectConfig(const std::string& text, const std::string& where);

// The largest participant index `text` allows (MaxAutoParticipantIndex, or the fixed index).
int HighestParticipantIndex(const std::string& text);

// The text for Bus::transport_description(), or every reason the configuration may not be used.
// One that is not loopback-only is accepted only with allow_lan.
Result<std::string> VerifyConfig(const LoadedConfig& config, bool allow_lan);

}  // namespace vfleet::transport::cyclonedds
