// vfleet-bench-ddsping's Cyclone DDS endpoints (ddsping.hpp): the C API on the idlc-generated
// types, with the participant made and verified by the backend (common/transport/cyclonedds/).

#include <dds/dds.h>

#include <atomic>
#include <cstring>
#include <stdexcept>

#include "common/transport/cyclonedds/endpoint_qos.hpp"
#include "common/transport/cyclonedds/participant.hpp"
#include "common/transport/topics.hpp"
#include "tests/bench/dds/ddsping.hpp"
#include "vfleet_wire_c/vfleet.h"

namespace vfleet::bench {

const char* const kPingVendor = "Cyclone DDS";
const char* const kPingProfileHelp =
    "Cyclone DDS configuration (default: $VFLEET_CYCLONEDDS_CONFIG, else deploy/dds/cyclonedds-loopback.xml)";

namespace {

namespace cyclone = transport::cyclonedds;

void Check(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error(what + " failed");
}

vfleet_wire_ActuatorCommand AnswerTo(const vfleet_wire_VehicleState& state) {
  vfleet_wire_ActuatorCommand command{};
  std::memcpy(command.vehicle_id, state.vehicle_id, sizeof command.vehicle_id);
  command.stamp_ns = state.stamp_ns;
  command.step = state.step;
  command.thrust_n = 1.0;
  return command;
}

class CycloneEndpoints final : public PingEndpoints {
 public:
  CycloneEndpoints(const PingOptions& o, bool ping) : ping_(ping) {
    transport::BusOptions options;
    options.domain_id = o.domain;
    options.participant_name = ping ? "ddsping-ping" : "ddsping-pong";
    options.profile_path = o.profile;
    auto participant = cyclone::Participant::Create(options);
    if (!participant) throw std::invalid_argument(ToString(participant.errors()));
    participant_ = std::move(participant.value());
    const auto& state_topic = transport::kVehicleStateTopic;
    const auto& command_topic = transport::kActuatorCommandTopic;
    const dds_entity_t states = participant_->TopicFor(state_topic.name, vfleet_wire_VehicleState_desc);
    const dds_entity_t commands = participant_->TopicFor(command_topic.name, vfleet_wire_ActuatorCommand_desc);
    // The ping writes states and reads commands; the pong the other way round.
    const cyclone::QosPtr writer_qos = cyclone::MakeWriterQos(ping ? state_topic.qos : command_topic.qos);
    const cyclone::QosPtr reader_qos = cyclone::MakeReaderQos(ping ? command_topic.qos : state_topic.qos);
    writer_ = dds_create_writer(participant_->entity(), ping ? states : commands, writer_qos.get(), nullptr);
    Check(writer_ > 0, "dds_create_writer");
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, &CycloneEndpoints::OnData);
    reader_ = dds_create_reader(participant_->entity(), ping ? commands : states, reader_qos.get(), listener);
    dds_delete_listener(listener);
    Check(reader_ > 0, "dds_create_reader");
    std::strncpy(state_.vehicle_id, "boat-00", sizeof state_.vehicle_id - 1);
    state_.kind = vfleet_wire_VEHICLE_MOTORBOAT;
    state_.fleet_count = 1;
  }

  ~CycloneEndpoints() override {
    // The reader first: its listener may be answering through the writer.
    answer_.store(false);
    if (reader_ > 0) dds_delete(reader_);
    if (writer_ > 0) dds_delete(writer_);
  }

  bool Matched() const override {
    dds_publication_matched_status_t pub{};
    dds_subscription_matched_status_t sub{};
    return dds_get_publication_matched_status(writer_, &pub) == DDS_RETCODE_OK && pub.current_count > 0 &&
           dds_get_subscription_matched_status(reader_, &sub) == DDS_RETCODE_OK && sub.current_count > 0;
  }
  std::string Description() const override { return participant_->transport_description(); }
  bool WriteState(std::uint64_t step, std::uint64_t stamp_ns) override {
    state_.step = step;
    state_.stamp_ns = stamp_ns;
    return dds_write(writer_, &state_) == DDS_RETCODE_OK;
  }
  bool WaitForCommand(std::uint64_t min_step, std::chrono::milliseconds timeout) override {
    return commands_.WaitFor([min_step](const auto& c) { return c.step >= min_step; }, timeout).has_value();
  }
  void AnswerInListener(bool on) override { answer_.store(on); }
  bool AnswerNextState(std::chrono::milliseconds timeout) override {
    const auto state = states_.WaitFor([](const auto&) { return true; }, timeout);
    if (!state) return false;
    const vfleet_wire_ActuatorCommand command = AnswerTo(*state);
    return dds_write(writer_, &command) == DDS_RETCODE_OK;
  }

 private:
  // The ping hands each command to a Mailbox; the pong answers each state from Cyclone's
  // listener thread (as ddsperf does), or in --pong-thread mode hands it to a Mailbox.
  static void OnData(dds_entity_t reader, void* arg) {
    auto* self = static_cast<CycloneEndpoints*>(arg);
    dds_sample_info_t info;
    if (self->ping_) {
      vfleet_wire_ActuatorCommand command{};
      void* samples[1] = {&command};
      while (dds_take(reader, samples, &info, 1, 1) > 0) {
        if (info.valid_data) self->commands_.Put(command);
      }
      return;
    }
    vfleet_wire_VehicleState state{};
    void* samples[1] = {&state};
    while (dds_take(reader, samples, &info, 1, 1) > 0) {
      if (!info.valid_data) continue;
      if (!self->answer_.load()) {
        self->states_.Put(state);
        continue;
      }
      const vfleet_wire_ActuatorCommand command = AnswerTo(state);
      dds_write(self->writer_, &command);
    }
  }

  bool ping_;
  std::shared_ptr<cyclone::Participant> participant_;
  dds_entity_t writer_ = 0;
  dds_entity_t reader_ = 0;
  std::atomic<bool> answer_{false};
  Mailbox<vfleet_wire_ActuatorCommand> commands_;
  Mailbox<vfleet_wire_VehicleState> states_;
  vfleet_wire_VehicleState state_{};
};

}  // namespace

std::unique_ptr<PingEndpoints> MakePingEndpoints(const PingOptions& options, bool ping) {
  return std::make_unique<CycloneEndpoints>(options, ping);
}

}  // namespace vfleet::bench
