// The Fast DDS backend of common/transport/bus.hpp: CreateBus, a bus whose writers and
// readers are this backend's, for every message type of topics.hpp.

#include "common/transport/bus.hpp"

#include "common/transport/backend_bus.hpp"
#include "common/transport/fastdds/profile.hpp"
#include "common/transport/fastdds/participant.hpp"
#include "common/transport/fastdds/reader.hpp"
#include "common/transport/fastdds/writer.hpp"

namespace vfleet::transport {

using fastdds::Participant;

std::string_view BackendName() { return "Fast DDS"; }

std::string ProfileOptionHelp() {
  return "Fast DDS XML configuration (default: $VFLEET_DDS_PROFILE, else " + fastdds::DefaultProfilePath() + ")";
}

Result<std::unique_ptr<Bus>> CreateBus(const BusOptions& options) {
  return CreateParticipantBus<Participant, fastdds::FastWriter, fastdds::FastReader>(options);
}

Result<std::string> CheckTransport(const BusOptions& options) {
  auto verified = fastdds::LoadVerifiedProfile(options);
  if (!verified) return verified.errors();
  return verified->description;
}

}  // namespace vfleet::transport
