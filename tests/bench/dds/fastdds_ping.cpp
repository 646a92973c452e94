// vfleet-bench-ddsping's Fast DDS endpoints (ddsping.hpp).

#include <atomic>
#include <cstdio>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "common/transport/fastdds/endpoint_qos.hpp"
#include "common/transport/fastdds/profile.hpp"
#include "common/transport/fastdds/transport_check.hpp"
#include "common/transport/topics.hpp"
#include "tests/bench/dds/ddsping.hpp"
#include "vfleet_wire/vfleetPubSubTypes.h"

namespace vfleet::bench {

const char* const kPingVendor = "Fast DDS";
const char* const kPingProfileHelp = "Fast DDS profile (default: $VFLEET_DDS_PROFILE, else deploy/dds/fastdds-loopback.xml)";

namespace {

namespace dds = eprosima::fastdds::dds;
namespace fastdds = transport::fastdds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

void Check(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error(what + " failed");
}

wire::ActuatorCommand AnswerTo(const wire::VehicleState& state) {
  wire::ActuatorCommand command;
  command.vehicle_id(state.vehicle_id());
  command.stamp_ns(state.stamp_ns());
  command.step(state.step());
  command.thrust_n(1.0);
  return command;
}

// The reader's listener. The ping's hands each command to a Mailbox; the pong's answers each
// state from the middleware thread once a writer is set (the way ddsperf and docs/dds.md's
// fast_pp do), and until then (or in --pong-thread mode) hands states to a Mailbox.
class Listener final : public dds::DataReaderListener {
 public:
  explicit Listener(bool ping) : ping_(ping) {}
  void on_data_available(dds::DataReader* reader) override {
    dds::SampleInfo info;
    if (ping_) {
      wire::ActuatorCommand command;
      while (reader->take_next_sample(&command, &info) == ReturnCode::RETCODE_OK) {
        if (info.valid_data) commands.Put(command);
      }
      return;
    }
    wire::VehicleState state;
    while (reader->take_next_sample(&state, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      dds::DataWriter* writer = answer_with.load();
      if (writer == nullptr) {
        states.Put(state);
        continue;
      }
      wire::ActuatorCommand command = AnswerTo(state);
      writer->write(&command);
    }
  }

  std::atomic<dds::DataWriter*> answer_with{nullptr};
  Mailbox<wire::ActuatorCommand> commands;
  Mailbox<wire::VehicleState> states;

 private:
  bool ping_;
};

// Deletes a participant and everything in it, also when FastEndpoints' constructor throws halfway.
struct ParticipantDeleter {
  void operator()(dds::DomainParticipant* p) const {
    if (p->delete_contained_entities() != ReturnCode::RETCODE_OK ||
        dds::DomainParticipantFactory::get_instance()->delete_participant(p) != ReturnCode::RETCODE_OK) {
      std::fprintf(stderr, "vfleet-bench-ddsping: deleting the participant failed\n");
    }
  }
};

class FastEndpoints final : public PingEndpoints {
 public:
  FastEndpoints(const PingOptions& o, bool ping) : listener_(ping) {
    auto loaded = fastdds::LoadProfile(o.profile.empty() ? fastdds::ResolveProfilePath({}) : o.profile);
    if (!loaded) throw std::invalid_argument(ToString(loaded.errors()));
    auto verified = fastdds::VerifyTransport(*loaded, false);
    if (!verified) throw std::invalid_argument(ToString(verified.errors()));
    description_ = *verified;
    dds::DomainParticipantQos qos = loaded->qos;
    qos.name(ping ? "ddsping-ping" : "ddsping-pong");
    participant_.reset(dds::DomainParticipantFactory::get_instance()->create_participant(o.domain, qos));
    Check(participant_ != nullptr, "create_participant");

    dds::TypeSupport state_type(new wire::VehicleStatePubSubType());
    dds::TypeSupport command_type(new wire::ActuatorCommandPubSubType());
    Check(state_type.register_type(participant_.get()) == ReturnCode::RETCODE_OK, "register VehicleState");
    Check(command_type.register_type(participant_.get()) == ReturnCode::RETCODE_OK, "register ActuatorCommand");
    const auto& state_topic = transport::kVehicleStateTopic;
    const auto& command_topic = transport::kActuatorCommandTopic;
    dds::Topic* states = participant_->create_topic(std::string(state_topic.name), state_type.get_type_name(),
                                                    dds::TOPIC_QOS_DEFAULT);
    dds::Topic* commands = participant_->create_topic(std::string(command_topic.name), command_type.get_type_name(),
                                                      dds::TOPIC_QOS_DEFAULT);
    Check(states != nullptr && commands != nullptr, "create_topic");
    dds::Publisher* publisher = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    Check(publisher != nullptr && subscriber_ != nullptr, "create_publisher/subscriber");

    // The ping writes states and reads commands; the pong the other way round.
    dds::Topic* out = ping ? states : commands;
    dds::Topic* in = ping ? commands : states;
    const auto& out_qos = ping ? state_topic.qos : command_topic.qos;
    const auto& in_qos = ping ? command_topic.qos : state_topic.qos;
    const auto out_size = (ping ? state_type : command_type)->m_typeSize;
    const auto in_size = (ping ? command_type : state_type)->m_typeSize;
    writer_ = publisher->create_datawriter(out, fastdds::MakeWriterQos(out_qos, out_size));
    reader_ = subscriber_->create_datareader(in, fastdds::MakeReaderQos(in_qos, in_size), &listener_,
                                             dds::StatusMask::data_available());
    Check(writer_ != nullptr && reader_ != nullptr, "create_datawriter/datareader");
    state_.vehicle_id("boat-00");
    state_.kind(wire::VEHICLE_MOTORBOAT);
    state_.fleet_count(1);
  }

  ~FastEndpoints() override {
    // The reader first: its listener may be answering through the writer.
    listener_.answer_with.store(nullptr);
    if (reader_ != nullptr && subscriber_->delete_datareader(reader_) != ReturnCode::RETCODE_OK) {
      std::fprintf(stderr, "vfleet-bench-ddsping: deleting the reader failed\n");
    }
  }

  bool Matched() const override {
    dds::PublicationMatchedStatus pub;
    dds::SubscriptionMatchedStatus sub;
    return writer_->get_publication_matched_status(pub) == ReturnCode::RETCODE_OK && pub.current_count > 0 &&
           reader_->get_subscription_matched_status(sub) == ReturnCode::RETCODE_OK && sub.current_count > 0;
  }
  std::string Description() const override { return description_; }
  bool WriteState(std::uint64_t step, std::uint64_t stamp_ns) override {
    state_.step(step);
    state_.stamp_ns(stamp_ns);
    return writer_->write(&state_);
  }
  bool WaitForCommand(std::uint64_t min_step, std::chrono::milliseconds timeout) override {
    return listener_.commands.WaitFor([min_step](const auto& c) { return c.step() >= min_step; }, timeout).has_value();
  }
  void AnswerInListener(bool on) override { listener_.answer_with.store(on ? writer_ : nullptr); }
  bool AnswerNextState(std::chrono::milliseconds timeout) override {
    const auto state = listener_.states.WaitFor([](const auto&) { return true; }, timeout);
    if (!state) return false;
    wire::ActuatorCommand command = AnswerTo(*state);
    return writer_->write(&command);
  }

 private:
  Listener listener_;
  std::string description_;
  std::unique_ptr<dds::DomainParticipant, ParticipantDeleter> participant_;
  dds::Subscriber* subscriber_ = nullptr;
  dds::DataWriter* writer_ = nullptr;
  dds::DataReader* reader_ = nullptr;
  wire::VehicleState state_;
};

}  // namespace

std::unique_ptr<PingEndpoints> MakePingEndpoints(const PingOptions& options, bool ping) {
  return std::make_unique<FastEndpoints>(options, ping);
}

}  // namespace vfleet::bench
