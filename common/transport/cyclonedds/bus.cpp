// The Cyclone DDS backend of common/transport/bus.hpp: CreateBus, and MakeWriter/MakeReader for every
// message type of topics.hpp.

#include "common/transport/bus.hpp"

#include <stdexcept>
#include <typeinfo>

#include "common/transport/cyclonedds/config.hpp"
#include "common/transport/cyclonedds/participant.hpp"
#include "common/transport/cyclonedds/reader.hpp"
#include "common/transport/cyclonedds/writer.hpp"

namespace vfleet::transport {
namespace cyclonedds {
namespace {

class CycloneBus final : public Bus {
 public:
  explicit CycloneBus(std::shared_ptr<Participant> participant) : participant_(std::move(participant)) {}

  bool Wait(std::chrono::nanoseconds timeout) override { return participant_->notifier().Wait(timeout); }
  std::string transport_description() const override { return participant_->transport_description(); }

  const std::shared_ptr<Participant>& participant() const { return participant_; }

 private:
  std::shared_ptr<Participant> participant_;
};

const std::shared_ptr<Participant>& ParticipantOf(Bus& bus) {
  auto* bus_of_backend = dynamic_cast<CycloneBus*>(&bus);
  if (bus_of_backend == nullptr) {
    throw std::invalid_argument(
        "vfleet transport: MakeWriter/MakeReader need a bus made by this backend's CreateBus");
  }
  return bus_of_backend->participant();
}

}  // namespace
}  // namespace cyclonedds

std::string_view BackendName() { return "Cyclone DDS"; }

std::string ProfileOptionHelp() {
  return "Cyclone DDS XML configuration (default: $VFLEET_CYCLONEDDS_CONFIG, else " + cyclonedds::DefaultConfigPath() + ")";
}

Result<std::unique_ptr<Bus>> CreateBus(const BusOptions& options) {
  auto participant = cyclonedds::Participant::Create(options);
  if (!participant) return participant.errors();
  return std::unique_ptr<Bus>(std::make_unique<cyclonedds::CycloneBus>(std::move(participant).value()));
}

template <typename T>
std::unique_ptr<Writer<T>> MakeWriter(Bus& bus, const Topic<T>& topic) {
  return std::make_unique<cyclonedds::CycloneWriter<T>>(cyclonedds::ParticipantOf(bus), topic);
}

template <typename T>
std::unique_ptr<Reader<T>> MakeReader(Bus& bus, const Topic<T>& topic) {
  return std::make_unique<cyclonedds::CycloneReader<T>>(cyclonedds::ParticipantOf(bus), topic);
}

#define VFLEET_INSTANTIATE_ENDPOINTS(Message)                                                    \
  template std::unique_ptr<Writer<msgs::Message>> MakeWriter(Bus&, const Topic<msgs::Message>&); \
  template std::unique_ptr<Reader<msgs::Message>> MakeReader(Bus&, const Topic<msgs::Message>&)

VFLEET_INSTANTIATE_ENDPOINTS(VehicleState);
VFLEET_INSTANTIATE_ENDPOINTS(FleetState);
VFLEET_INSTANTIATE_ENDPOINTS(ActuatorCommand);
VFLEET_INSTANTIATE_ENDPOINTS(SimClock);
VFLEET_INSTANTIATE_ENDPOINTS(Wind);
VFLEET_INSTANTIATE_ENDPOINTS(ContactList);
VFLEET_INSTANTIATE_ENDPOINTS(Mission);
VFLEET_INSTANTIATE_ENDPOINTS(BoatStatus);
VFLEET_INSTANTIATE_ENDPOINTS(FleetCommand);
VFLEET_INSTANTIATE_ENDPOINTS(Event);

#undef VFLEET_INSTANTIATE_ENDPOINTS

}  // namespace vfleet::transport
