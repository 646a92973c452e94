// The Fast DDS backend of common/transport/bus.hpp: CreateBus, and MakeWriter/MakeReader for every
// message type of topics.hpp.

#include "common/transport/bus.hpp"

#include <stdexcept>
#include <typeinfo>

#include "common/transport/fastdds/profile.hpp"
#include "common/transport/fastdds/participant.hpp"
#include "common/transport/fastdds/reader.hpp"
#include "common/transport/fastdds/writer.hpp"

namespace vfleet::transport {
namespace fastdds {
namespace {

class FastBus final : public Bus {
 public:
  explicit FastBus(std::shared_ptr<Participant> participant) : participant_(std::move(participant)) {}

  bool Wait(std::chrono::nanoseconds timeout) override { return participant_->notifier().Wait(timeout); }
  std::string transport_description() const override { return participant_->transport_description(); }

  const std::shared_ptr<Participant>& participant() const { return participant_; }

 private:
  std::shared_ptr<Participant> participant_;
};

const std::shared_ptr<Participant>& ParticipantOf(Bus& bus) {
  auto* fast = dynamic_cast<FastBus*>(&bus);
  if (fast == nullptr) {
    throw std::invalid_argument(
        "vfleet transport: MakeWriter/MakeReader need a bus made by this backend's CreateBus");
  }
  return fast->participant();
}

}  // namespace
}  // namespace fastdds

std::string_view BackendName() { return "Fast DDS"; }

std::string ProfileOptionHelp() {
  return "Fast DDS XML configuration (default: $VFLEET_DDS_PROFILE, else " + fastdds::DefaultProfilePath() + ")";
}

Result<std::unique_ptr<Bus>> CreateBus(const BusOptions& options) {
  auto participant = fastdds::Participant::Create(options);
  if (!participant) return participant.errors();
  return std::unique_ptr<Bus>(std::make_unique<fastdds::FastBus>(std::move(participant).value()));
}

template <typename T>
std::unique_ptr<Writer<T>> MakeWriter(Bus& bus, const Topic<T>& topic) {
  return std::make_unique<fastdds::FastWriter<T>>(fastdds::ParticipantOf(bus), topic);
}

template <typename T>
std::unique_ptr<Reader<T>> MakeReader(Bus& bus, const Topic<T>& topic) {
  return std::make_unique<fastdds::FastReader<T>>(fastdds::ParticipantOf(bus), topic);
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
