// The Cyclone DDS backend of common/transport/bus.hpp: CreateBus, a bus whose writers and
// readers are this backend's, for every message type of topics.hpp.

#include "common/transport/bus.hpp"

#include "common/transport/backend_bus.hpp"
#include "common/transport/cyclonedds/config.hpp"
#include "common/transport/cyclonedds/participant.hpp"
#include "common/transport/cyclonedds/reader.hpp"
#include "common/transport/cyclonedds/writer.hpp"

namespace vfleet::transport {

using cyclonedds::Participant;

std::string_view BackendName() { return "Cyclone DDS"; }

std::string ProfileOptionHelp() {
  return "Cyclone DDS XML configuration (default: $VFLEET_CYCLONEDDS_CONFIG, else " + cyclonedds::DefaultConfigPath() + ")";
}

Result<std::unique_ptr<Bus>> CreateBus(const BusOptions& options) {
  return CreateParticipantBus<Participant, cyclonedds::CycloneWriter, cyclonedds::CycloneReader>(options);
}

Result<std::string> CheckTransport(const BusOptions& options) {
  auto verified = cyclonedds::LoadVerifiedConfig(options);
  if (!verified) return verified.errors();
  return verified->description;
}

}  // namespace vfleet::transport
