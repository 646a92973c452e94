#pragma once
// What each DDS backend's bus.cpp shares: the Bus over the backend's participant, whose
// endpoint factories make the backend's writer and reader class templates.

#include <chrono>
#include <memory>
#include <string>
#include <utility>

#include "common/core/result.hpp"
#include "common/transport/bus.hpp"

namespace vfleet::transport {

#define VFLEET_OVERRIDE_ENDPOINTS(Message)                                                           \
  std::unique_ptr<Writer<msgs::Message>> CreateWriter(const Topic<msgs::Message>& topic) override { \
    return std::make_unique<WriterClass<msgs::Message>>(participant_, topic);                     \
  }                                                                                                 \
  std::unique_ptr<Reader<msgs::Message>> CreateReader(const Topic<msgs::Message>& topic) override { \
    return std::make_unique<ReaderClass<msgs::Message>>(participant_, topic);                     \
  }

// `Participant` provides notifier() (a DataNotifier) and transport_description(); WriterClass<T>
// and ReaderClass<T> are constructed from the shared participant and the topic.
template <typename Participant, template <typename> class WriterClass, template <typename> class ReaderClass>
class ParticipantBus final : public Bus {
 public:
  explicit ParticipantBus(std::shared_ptr<Participant> participant) : participant_(std::move(participant)) {}

  bool Wait(std::chrono::nanoseconds timeout) override { return participant_->notifier().Wait(timeout); }
  bool WaitForSamples(std::size_t samples, std::chrono::nanoseconds timeout) override {
    return participant_->notifier().Wait(timeout, samples);
  }
  std::string transport_description() const override { return participant_->transport_description(); }

  VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_OVERRIDE_ENDPOINTS)

 private:
  std::shared_ptr<Participant> participant_;
};

#undef VFLEET_OVERRIDE_ENDPOINTS

// CreateBus for a backend whose Participant::Create(options) gives a shared participant.
template <typename Participant, template <typename> class WriterClass, template <typename> class ReaderClass>
Result<std::unique_ptr<Bus>> CreateParticipantBus(const BusOptions& options) {
  auto participant = Participant::Create(options);
  if (!participant) return participant.errors();
  return std::unique_ptr<Bus>(
      std::make_unique<ParticipantBus<Participant, WriterClass, ReaderClass>>(std::move(participant).value()));
}

}  // namespace vfleet::transport
