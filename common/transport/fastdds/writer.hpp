#pragma once
// Writer<T> over a Fast DDS DataWriter: converts to the wire type (refusing values that break a
// wire bound) and writes synchronously on the caller's thread.

#include <chrono>
#include <memory>
#include <string>
#include <utility>

#include "common/transport/bus.hpp"
#include "common/transport/fastdds/endpoint_qos.hpp"
#include "common/transport/fastdds/participant.hpp"
#include "common/transport/fastdds/wire_types.hpp"

namespace vfleet::transport::fastdds {

// WriterBase's two, for any DataWriter.
inline bool WaitForAcks(dds::DataWriter& writer, std::chrono::nanoseconds timeout) {
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(timeout);
  const auto nanos = timeout - seconds;
  return writer.wait_for_acknowledgments(eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(seconds.count()),
                                                                       static_cast<std::uint32_t>(nanos.count()))) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}
inline int MatchedReaders(dds::DataWriter& writer) {
  dds::PublicationMatchedStatus status;
  if (writer.get_publication_matched_status(status) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) return 0;
  return status.current_count;
}

template <typename T>
class FastWriter final : public Writer<T> {
  using Wire = typename WireOf<T>::Type;
  using PubSubType = typename WireOf<T>::PubSubType;

 public:
  FastWriter(std::shared_ptr<Participant> participant, const Topic<T>& topic)
      : participant_(std::move(participant)), topic_name_(topic.name) {
    dds::Topic* dds_topic = participant_->TopicFor<PubSubType>(topic.name);
    const auto max_size = participant_->TypeSize(dds_topic);
    writer_ = participant_->CreateWriter(dds_topic, MakeWriterQos(topic.qos, max_size), topic.partition);
  }
  ~FastWriter() override { participant_->Delete(writer_); }
  FastWriter(const FastWriter&) = delete;
  FastWriter& operator=(const FastWriter&) = delete;

  Result<bool> Write(const T& value) override {
    auto wire = ToWire(value);
    if (!wire) return wire.errors();
    const auto rc = writer_->write(&wire.value(), eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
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
