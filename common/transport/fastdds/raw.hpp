#pragma once
// Raw (CDR bytes) endpoints over Fast DDS. RawPubSubType<T> carries T's type name, key kind and
// size bound, so it matches T's writers and readers of any vendor, but its samples are the
// serialized payload itself: serialize and deserialize copy bytes. A key, where Fast DDS needs
// one, is read from the bytes by T's own type support.

#include <atomic>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "common/transport/fastdds/endpoint_qos.hpp"
#include "common/transport/fastdds/participant.hpp"
#include "common/transport/fastdds/wire_types.hpp"
#include "common/transport/fastdds/writer.hpp"
#include "common/transport/raw_bus.hpp"
#include "common/transport/raw_sample_buffer.hpp"

namespace vfleet::transport::fastdds {

using eprosima::fastrtps::rtps::SerializedPayload_t;

// The bytes of one sample, the form RawPubSubType's samples take.
struct RawFrame {
  std::vector<std::uint8_t> cdr;
};

// Why `cdr` is not a plain-CDR sample of Wire ("" if it is one); on success `wire` holds it.
template <typename T>
std::string DeserializeWire(const std::vector<std::uint8_t>& cdr, typename WireOf<T>::Type& wire) {
  // Both vendors send plain CDR (final types, XCDR1): encapsulation 0x0000 (big-endian) or 0x0001.
  if (cdr.size() < 4) return "shorter than the 4-byte CDR encapsulation header";
  if (cdr[0] != 0 || cdr[1] > 1) {
    return "encapsulation 0x" + std::to_string(cdr[0]) + "/" + std::to_string(cdr[1]) + " is not plain CDR";
  }
  SerializedPayload_t payload;
  payload.data = const_cast<std::uint8_t*>(cdr.data());  // only read; released before ~payload frees it
  payload.length = static_cast<std::uint32_t>(cdr.size());
  payload.max_size = payload.length;
  std::string why;
  try {
    typename WireOf<T>::PubSubType type;
    if (!type.deserialize(&payload, &wire)) why = "ends before the sample does";
  } catch (const std::exception& e) {
    why = std::string("does not decode: ") + e.what();
  } catch (...) {
    why = "does not decode";
  }
  payload.data = nullptr;
  return why;
}

template <typename T>
class RawPubSubType final : public dds::TopicDataType {
  using Inner = typename WireOf<T>::PubSubType;

 public:
  RawPubSubType() {
    setName(inner_.getName());
    m_typeSize = inner_.m_typeSize;
    m_isGetKeyDefined = inner_.m_isGetKeyDefined;
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& cdr = static_cast<RawFrame*>(data)->cdr;
    if (cdr.size() < 4 || cdr.size() > payload->max_size) return false;
    std::memcpy(payload->data, cdr.data(), cdr.size());
    payload->length = static_cast<std::uint32_t>(cdr.size());
    payload->encapsulation = cdr[1] == 1 ? CDR_LE : CDR_BE;
    return true;
  }
  bool deserialize(SerializedPayload_t* payload, void* data) override {
    auto& cdr = static_cast<RawFrame*>(data)->cdr;
    cdr.assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<RawFrame*>(data)->cdr.size()); };
  }
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5) override {
    typename WireOf<T>::Type wire;
    if (!DeserializeWire<T>(static_cast<RawFrame*>(data)->cdr, wire).empty()) return false;
    return inner_.getKey(&wire, handle, force_md5);
  }
  void* createData() override { return new RawFrame(); }
  void deleteData(void* data) override { delete static_cast<RawFrame*>(data); }

 private:
  Inner inner_;
};

// A recorder keeps what arrives: deeper than any writer's history, so a burst is not overwritten.
inline Qos RecorderQos(Qos qos) {
  qos.history_depth = std::max(qos.history_depth, 64);
  return qos;
}

template <typename T>
class FastRawReader final : public RawReader {
 public:
  FastRawReader(std::shared_ptr<Participant> participant, const Topic<T>& topic)
      : participant_(std::move(participant)), listener_(*this) {
    dds::Topic* dds_topic = participant_->TopicFor<RawPubSubType<T>>(topic.name);
    const auto max_size = participant_->TypeSize(dds_topic);
    reader_ = participant_->CreateReader(dds_topic, MakeReaderQos(RecorderQos(topic.qos), max_size), &listener_,
                                         topic.partition);
  }
  ~FastRawReader() override { participant_->Delete(reader_); }
  FastRawReader(const FastRawReader&) = delete;
  FastRawReader& operator=(const FastRawReader&) = delete;

  std::vector<RawSample> Take() override { return buffer_.Take(); }
  int matched_writers() const override {
    dds::SubscriptionMatchedStatus status;
    if (reader_->get_subscription_matched_status(status) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) return 0;
    return status.current_count;
  }
  std::uint64_t dropped() const override { return buffer_.dropped(); }
  std::uint64_t lost() const override { return buffer_.lost(); }

 private:
  class Listener final : public dds::DataReaderListener {
   public:
    explicit Listener(FastRawReader& owner) : owner_(owner) {}
    void on_data_available(dds::DataReader* reader) override { owner_.Receive(*reader); }
    void on_sample_lost(dds::DataReader*, const dds::SampleLostStatus& status) override {
      owner_.buffer_.SetLost(static_cast<std::uint64_t>(status.total_count));
    }

   private:
    FastRawReader& owner_;
  };

  void Receive(dds::DataReader& reader) noexcept {
    bool received = false;
    try {
      RawFrame frame;
      dds::SampleInfo info;
      while (reader.take_next_sample(&frame, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        RawSample s;
        s.cdr = std::move(frame.cdr);
        s.source_ns = static_cast<std::uint64_t>(info.source_timestamp.to_ns());
        s.received_ns = WallClockNs();
        buffer_.Push(std::move(s));
        received = true;
      }
    } catch (...) {
      buffer_.CountDropped();
    }
    if (received) participant_->notifier().Notify();
  }

  std::shared_ptr<Participant> participant_;
  Listener listener_;
  dds::DataReader* reader_ = nullptr;
  RawSampleBuffer buffer_;
};

template <typename T>
class FastRawWriter final : public RawWriter {
 public:
  FastRawWriter(std::shared_ptr<Participant> participant, const Topic<T>& topic)
      : participant_(std::move(participant)), topic_name_(topic.name) {
    dds::Topic* dds_topic = participant_->TopicFor<RawPubSubType<T>>(topic.name);
    const auto max_size = participant_->TypeSize(dds_topic);
    writer_ = participant_->CreateWriter(dds_topic, MakeWriterQos(topic.qos, max_size), topic.partition);
  }
  ~FastRawWriter() override { participant_->Delete(writer_); }
  FastRawWriter(const FastRawWriter&) = delete;
  FastRawWriter& operator=(const FastRawWriter&) = delete;

  Result<bool> Write(const std::vector<std::uint8_t>& cdr) override {
    auto checked = DecodeCdr<T>(cdr);
    if (!checked) return checked.errors();
    RawFrame frame{cdr};
    const auto rc = writer_->write(&frame, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
    if (rc != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      return Error{topic_name_, "Fast DDS write failed: " + ReturnCodeName(rc)};
    }
    return true;
  }
  bool WaitForAcknowledgments(std::chrono::nanoseconds timeout) override { return WaitForAcks(*writer_, timeout); }
  int matched_readers() const override { return MatchedReaders(*writer_); }

 private:
  std::shared_ptr<Participant> participant_;
  std::string topic_name_;
  dds::DataWriter* writer_ = nullptr;
};

}  // namespace vfleet::transport::fastdds
