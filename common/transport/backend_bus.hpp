#pragma once
// What each backend's bus.cpp shares: the Bus over the backend's participant, finding that
// participant again from a Bus&, and the list of message types that have a topic.

#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/transport/bus.hpp"

namespace vfleet::transport {

// X(Message) for every message type of topics.hpp: the backends instantiate their endpoints and
// map their wire types with it.
#define VFLEET_FOR_EACH_TOPIC_MESSAGE(X) \
  X(VehicleState)                        \
  X(FleetState)                          \
  X(ActuatorCommand)                     \
  X(SimClock)                            \
  X(Wind)                                \
  X(ContactList)                         \
  X(Mission)                             \
  X(BoatStatus)                          \
  X(FleetCommand)                        \
  X(Event)

// `Participant` provides notifier() (a DataNotifier) and transport_description().
template <typename Participant>
class ParticipantBus final : public Bus {
 public:
  explicit ParticipantBus(std::shared_ptr<Participant> participant) : participant_(std::move(participant)) {}

  bool Wait(std::chrono::nanoseconds timeout) override { return participant_->notifier().Wait(timeout); }
  std::string transport_description() const override { return participant_->transport_description(); }

  const std::shared_ptr<Participant>& participant() const { return participant_; }

 private:
  std::shared_ptr<Participant> participant_;
};

// The participant behind a bus this backend created; std::invalid_argument for any other Bus.
template <typename Participant>
const std::shared_ptr<Participant>& ParticipantOf(Bus& bus) {
  auto* ours = dynamic_cast<ParticipantBus<Participant>*>(&bus);
  if (ours == nullptr) {
    throw std::invalid_argument(
        "vfleet transport: MakeWriter/MakeReader need a bus made by this backend's CreateBus");
  }
  return ours->participant();
}

}  // namespace vfleet::transport
