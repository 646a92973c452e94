// The Fast DDS backend of raw_bus.hpp: CreateRawBus and DecodeCdr.

#include "common/transport/raw_bus.hpp"

#include "common/transport/fastdds/raw.hpp"

namespace vfleet::transport {

namespace {

#define VFLEET_OVERRIDE_RAW_ENDPOINTS(Message)                                                   \
  std::unique_ptr<RawReader> CreateRawReader(const Topic<msgs::Message>& topic) override {     \
    return std::make_unique<fastdds::FastRawReader<msgs::Message>>(participant_, topic);       \
  }                                                                                            \
  std::unique_ptr<RawWriter> CreateRawWriter(const Topic<msgs::Message>& topic) override {     \
    return std::make_unique<fastdds::FastRawWriter<msgs::Message>>(participant_, topic);       \
  }

class FastRawBus final : public RawBus {
 public:
  explicit FastRawBus(std::shared_ptr<fastdds::Participant> participant) : participant_(std::move(participant)) {}
  VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_OVERRIDE_RAW_ENDPOINTS)
  bool Wait(std::chrono::nanoseconds timeout) override { return participant_->notifier().Wait(timeout); }
  std::string transport_description() const override { return participant_->transport_description(); }

 private:
  std::shared_ptr<fastdds::Participant> participant_;
};

#undef VFLEET_OVERRIDE_RAW_ENDPOINTS

}  // namespace

Result<std::unique_ptr<RawBus>> CreateRawBus(const BusOptions& options) {
  auto participant = fastdds::Participant::Create(options);
  if (!participant) return participant.errors();
  return std::unique_ptr<RawBus>(std::make_unique<FastRawBus>(std::move(participant).value()));
}

#define VFLEET_DEFINE_DECODE(Message)                                                       \
  template <>                                                                               \
  Result<msgs::Message> DecodeCdr<msgs::Message>(const std::vector<std::uint8_t>& cdr) {  \
    fastdds::WireOf<msgs::Message>::Type wire;                                              \
    const std::string why = fastdds::DeserializeWire<msgs::Message>(cdr, wire);             \
    if (!why.empty()) return Error{WireTypeName<msgs::Message>(), why};                     \
    return fastdds::FromWire(wire);                                                         \
  }
VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_DEFINE_DECODE)
#undef VFLEET_DEFINE_DECODE

}  // namespace vfleet::transport
