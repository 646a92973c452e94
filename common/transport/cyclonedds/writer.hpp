#pragma once
// Writer<T> over a Cyclone DDS writer: converts to the wire type (refusing values that break a
// wire bound) and writes synchronously on the caller's thread.

#include <dds/dds.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/transport/bus.hpp"
#include "common/transport/cyclonedds/endpoint_qos.hpp"
#include "common/transport/cyclonedds/participant.hpp"
#include "common/transport/security_policy.hpp"
#include "common/transport/cyclonedds/wire_arena.hpp"
#include "common/transport/cyclonedds/wire_types.hpp"

namespace vfleet::transport::cyclonedds {

template <typename T>
class CycloneWriter final : public Writer<T> {
  using Wire = typename WireOf<T>::Type;

 public:
  CycloneWriter(std::shared_ptr<Participant> participant, const Topic<T>& topic)
      : participant_(std::move(participant)), topic_name_(topic.name) {
    const dds_entity_t dds_topic = participant_->TopicFor(topic.name, WireOf<T>::Descriptor());
    const QosPtr qos = MakeWriterQos(topic.qos);
    // The implicit publisher or subscriber Cyclone makes for this endpoint takes its partition.
    const std::string partition(topic.partition);
    if (!partition.empty()) dds_qset_partition1(qos.get(), partition.c_str());
    writer_ = dds_create_writer(participant_->entity(), dds_topic, qos.get(), nullptr);
    if (writer_ < 0) {
      throw EndpointRefused("vfleet transport: creating a writer on '" + topic_name_ +
                               "' failed: " + ReturnCodeName(writer_) +
                               PermissionHint(participant_->security_role(), topic_name_, partition, true));
    }
  }
  ~CycloneWriter() override {
    if (const dds_return_t rc = dds_delete(writer_); rc < 0) {
      std::fprintf(stderr, "vfleet transport: deleting a writer failed: %s\n", dds_strretcode(rc));
    }
  }
  CycloneWriter(const CycloneWriter&) = delete;
  CycloneWriter& operator=(const CycloneWriter&) = delete;

  Result<bool> Write(const T& value) override {
    WireArena arena;
    Wire sample{};
    if (Errors errors = ToWire(value, sample, arena); !errors.empty()) return errors;
    if (const dds_return_t rc = dds_write(writer_, &sample); rc < 0) {
      return Error{topic_name_, "Cyclone DDS write failed: " + ReturnCodeName(rc)};
    }
    return true;
  }

  bool WaitForAcknowledgments(std::chrono::nanoseconds timeout) override {
    constexpr std::chrono::nanoseconds kLongest = std::chrono::hours(24 * 365);
    return dds_wait_for_acks(writer_, std::min(timeout, kLongest).count()) == DDS_RETCODE_OK;
  }

  int matched_readers() const override {
    dds_publication_matched_status_t status{};
    if (dds_get_publication_matched_status(writer_, &status) < 0) return 0;
    return static_cast<int>(status.current_count);
  }

 private:
  std::shared_ptr<Participant> participant_;
  std::string topic_name_;
  dds_entity_t writer_ = 0;
};

}  // namespace vfleet::transport::cyclonedds
