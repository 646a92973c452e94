// The Fast DDS backend of common/transport/bus.hpp: CreateBus, and MakeWriter/MakeReader for every
// message type of topics.hpp.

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
  auto participant = Participant::Create(options);
  if (!participant) return participant.errors();
  return std::unique_ptr<Bus>(std::make_unique<ParticipantBus<Participant>>(std::move(participant).value()));
}

template <typename T>
std::unique_ptr<Writer<T>> MakeWriter(Bus& bus, const Topic<T>& topic) {
  return std::make_unique<fastdds::FastWriter<T>>(ParticipantOf<Participant>(bus), topic);
}

template <typename T>
std::unique_ptr<Reader<T>> MakeReader(Bus& bus, const Topic<T>& topic) {
  return std::make_unique<fastdds::FastReader<T>>(ParticipantOf<Participant>(bus), topic);
}

#define VFLEET_INSTANTIATE_ENDPOINTS(Message)                                                    \
  template std::unique_ptr<Writer<msgs::Message>> MakeWriter(Bus&, const Topic<msgs::Message>&); \
  template std::unique_ptr<Reader<msgs::Message>> MakeReader(Bus&, const Topic<msgs::Message>&);

VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_INSTANTIATE_ENDPOINTS)

#undef VFLEET_INSTANTIATE_ENDPOINTS

}  // namespace vfleet::transport
