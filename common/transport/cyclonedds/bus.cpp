// The Cyclone DDS backend of common/transport/bus.hpp: CreateBus, and MakeWriter/MakeReader for every
// message type of topics.hpp.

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
  auto participant = Participant::Create(options);
  if (!participant) return participant.errors();
  return std::unique_ptr<Bus>(std::make_unique<ParticipantBus<Participant>>(std::move(participant).value()));
}

template <typename T>
std::unique_ptr<Writer<T>> MakeWriter(Bus& bus, const Topic<T>& topic) {
  return std::make_unique<cyclonedds::CycloneWriter<T>>(ParticipantOf<Participant>(bus), topic);
}

template <typename T>
std::unique_ptr<Reader<T>> MakeReader(Bus& bus, const Topic<T>& topic) {
  return std::make_unique<cyclonedds::CycloneReader<T>>(ParticipantOf<Participant>(bus), topic);
}

#define VFLEET_INSTANTIATE_ENDPOINTS(Message)                                                    \
  template std::unique_ptr<Writer<msgs::Message>> MakeWriter(Bus&, const Topic<msgs::Message>&); \
  template std::unique_ptr<Reader<msgs::Message>> MakeReader(Bus&, const Topic<msgs::Message>&);

VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_INSTANTIATE_ENDPOINTS)

#undef VFLEET_INSTANTIATE_ENDPOINTS

}  // namespace vfleet::transport
