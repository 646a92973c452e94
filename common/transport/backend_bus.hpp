#pragma once
// What each backend's bus.cpp shares: the Bus over the backend's participant, finding that
// participant again from a Bus&, and the list of message types that have a topic.

#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/core/result.hpp"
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

// CreateBus for a backend whose Participant::Create(options) gives a shared participant.
template <typename Participant>
Result<std::unique_ptr<Bus>> CreateParticipantBus(const BusOptions& options) {
  auto participant = Participant::Create(options);
  if (!participant) return participant.errors();
  return std::unique_ptr<Bus>(std::make_unique<ParticipantBus<Participant>>(std::move(participant).value()));
}

// Defines MakeWriter and MakeReader (bus.hpp) for every topic message, over the backend's
// Participant and its writer and reader class templates (constructed from the participant and
// the topic).
#define VFLEET_DEFINE_ENDPOINTS(Participant, WriterClass, ReaderClass)                                \
  template <typename T>                                                                             \
  std::unique_ptr<Writer<T>> MakeWriter(Bus& bus, const Topic<T>& topic) {                          \
    return std::make_unique<WriterClass<T>>(ParticipantOf<Participant>(bus), topic);               \
  }                                                                                                 \
  template <typename T>                                                                             \
  std::unique_ptr<Reader<T>> MakeReader(Bus& bus, const Topic<T>& topic) {                          \
    return std::make_unique<ReaderClass<T>>(ParticipantOf<Participant>(bus), topic);               \
  }                                                                                                 \
  VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_INSTANTIATE_ENDPOINTS_OF)

#define VFLEET_INSTANTIATE_ENDPOINTS_OF(Message)                                                 \
  template std::unique_ptr<Writer<msgs::Message>> MakeWriter(Bus&, const Topic<msgs::Message>&); \
  template std::unique_ptr<Reader<msgs::Message>> MakeReader(Bus&, const Topic<msgs::Message>&);

}  // namespace vfleet::transport
