#pragma once
// Raw (CDR bytes) endpoints over Cyclone DDS. A raw reader is an ordinary reader of the topic's
// type whose samples are taken serialized (dds_takecdr): the bytes as they came off the wire.
// A raw writer checks and converts the bytes to the message and writes it as the typed writer
// does (Cyclone 0.10 has no public way to a topic's sertype for dds_writecdr): the same content,
// serialized again by Cyclone.

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "common/transport/cyclonedds/endpoint_qos.hpp"
#include "common/transport/cyclonedds/participant.hpp"
#include "common/transport/cyclonedds/wire_types.hpp"
#include "common/transport/cyclonedds/writer.hpp"
#include "common/transport/raw_bus.hpp"
#include "common/transport/raw_sample_buffer.hpp"
#include "common/transport/security_policy.hpp"

namespace vfleet::transport::cyclonedds {

template <typename T>
class CycloneRawReader final : public RawReader {
 public:
  CycloneRawReader(std::shared_ptr<Participant> participant, const Topic<T>& topic)
      : participant_(std::move(participant)) {
    const dds_entity_t dds_topic = participant_->TopicFor(topic.name, WireOf<T>::Descriptor());
    Qos deep = topic.qos;
    deep.history_depth = std::max(deep.history_depth, 64);  // a recorder keeps bursts
    const QosPtr qos = MakeReaderQos(deep);
    const std::string partition(topic.partition);
    if (!partition.empty()) dds_qset_partition1(qos.get(), partition.c_str());
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, &CycloneRawReader::OnDataAvailable);
    dds_lset_sample_lost(listener, &CycloneRawReader::OnSampleLost);
    reader_ = dds_create_reader(participant_->entity(), dds_topic, qos.get(), listener);
    dds_delete_listener(listener);
    if (reader_ < 0) {
      throw EndpointRefused("vfleet transport: creating a raw reader on '" + std::string(topic.name) +
                            "' failed: " + ReturnCodeName(reader_) +
                            PermissionHint(participant_->security_role(), std::string(topic.name), partition, false));
    }
  }
  ~CycloneRawReader() override { dds_delete(reader_); }
  CycloneRawReader(const CycloneRawReader&) = delete;
  CycloneRawReader& operator=(const CycloneRawReader&) = delete;

  std::vector<RawSample> Take() override { return buffer_.Take(); }
  int matched_writers() const override {
    dds_subscription_matched_status_t status{};
    if (dds_get_subscription_matched_status(reader_, &status) < 0) return 0;
    return static_cast<int>(status.current_count);
  }
  std::uint64_t dropped() const override { return buffer_.dropped(); }
  std::uint64_t lost() const override { return buffer_.lost(); }

 private:
  static void OnDataAvailable(dds_entity_t reader, void* self) { static_cast<CycloneRawReader*>(self)->Receive(reader); }
  static void OnSampleLost(dds_entity_t, const dds_sample_lost_status_t status, void* self) {
    static_cast<CycloneRawReader*>(self)->buffer_.SetLost(status.total_count);
  }

  void Receive(dds_entity_t reader) noexcept {
    bool received = false;
    try {
      for (;;) {
        ddsi_serdata* data = nullptr;
        dds_sample_info_t info;
        if (dds_takecdr(reader, &data, 1, &info, DDS_ANY_STATE) <= 0) break;
        if (info.valid_data) {
          RawSample s;
          s.cdr.resize(ddsi_serdata_size(data));
          ddsi_serdata_to_ser(data, 0, s.cdr.size(), s.cdr.data());
          s.source_ns = static_cast<std::uint64_t>(info.source_timestamp);
          s.received_ns = WallClockNs();
          buffer_.Push(std::move(s));
          received = true;
        }
        ddsi_serdata_unref(data);
      }
    } catch (...) {
      buffer_.CountDropped();
    }
    if (received) participant_->notifier().Notify();
  }

  std::shared_ptr<Participant> participant_;
  dds_entity_t reader_ = 0;
  RawSampleBuffer buffer_;
};

template <typename T>
class CycloneRawWriter final : public RawWriter {
 public:
  CycloneRawWriter(std::shared_ptr<Participant> participant, const Topic<T>& topic)
      : typed_(std::move(participant), topic) {}

  Result<bool> Write(const std::vector<std::uint8_t>& cdr) override {
    auto value = DecodeCdr<T>(cdr);
    if (!value) return value.errors();
    return typed_.Write(*value);
  }
  bool WaitForAcknowledgments(std::chrono::nanoseconds timeout) override { return typed_.WaitForAcknowledgments(timeout); }
  int matched_readers() const override { return typed_.matched_readers(); }

 private:
  CycloneWriter<T> typed_;
};

}  // namespace vfleet::transport::cyclonedds
