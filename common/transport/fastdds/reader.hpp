#pragma once
// Reader<T> over a Fast DDS DataReader.
//
// The listener runs on a Fast DDS thread and only moves received wire samples into a
// mutex-protected buffer and raises the bus's notifier; it never throws into the middleware.
// Conversion (and rejection of values the wire bounds or enum ranges forbid) happens in Take(),
// on the service's thread.

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "common/transport/bus.hpp"
#include "common/transport/fastdds/endpoint_qos.hpp"
#include "common/transport/fastdds/participant.hpp"
#include "common/transport/fastdds/wire_types.hpp"
#include "common/transport/unread_samples.hpp"

namespace vfleet::transport::fastdds {

template <typename T>
class FastReader final : public Reader<T> {
  using Wire = typename WireOf<T>::Type;
  using PubSubType = typename WireOf<T>::PubSubType;

 public:
  FastReader(std::shared_ptr<Participant> participant, const Topic<T>& topic)
      : participant_(std::move(participant)),
        topic_name_(topic.name),
        has_lease_(topic.qos.liveliness_lease_ms > 0),
        listener_(*this) {
    dds::Topic* dds_topic = participant_->TopicFor<PubSubType>(topic.name);
    const auto max_size = participant_->TypeSize(dds_topic);
    reader_ = participant_->CreateReader(dds_topic, MakeReaderQos(topic.qos, max_size), &listener_, topic.partition);
  }
  // Fast DDS detaches the listener and removes the RTPS reader (under the lock its callbacks run
  // with) before delete_datareader returns, so the listener outlives its last call.
  ~FastReader() override { participant_->Delete(reader_); }
  FastReader(const FastReader&) = delete;
  FastReader& operator=(const FastReader&) = delete;

  std::vector<T> Take() override {
    const std::vector<Wire> wire = unread_.TakeAll();
    std::vector<T> out;
    out.reserve(wire.size());
    for (const Wire& sample : wire) {
      auto value = FromWire(sample);
      if (value) {
        out.push_back(std::move(value).value());
      } else {
        Reject(ToString(value.errors()));
      }
    }
    return out;
  }

  int matched_writers() const override {
    dds::SubscriptionMatchedStatus status;
    if (reader_->get_subscription_matched_status(status) !=
        eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      return 0;
    }
    return status.current_count;
  }

  // Without a finite lease a Fast DDS reader reports no liveliness at all (docs/dds.md §6.8).
  int alive_writers() const override {
    if (!has_lease_) return matched_writers();
    dds::LivelinessChangedStatus status;
    if (reader_->get_liveliness_changed_status(status) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      return 0;
    }
    return status.alive_count;
  }

  // Samples dropped unread (beyond the buffer's bound), undecodable, or refused on conversion.
  std::uint64_t rejected() const override { return rejected_.load() + unread_.dropped(); }

  void SetWakes(bool wakes) override {
    if (unread_.SetWakes(wakes)) participant_->notifier().Notify();
  }

 private:
  class Listener final : public dds::DataReaderListener {
   public:
    explicit Listener(FastReader& owner) : owner_(owner) {}
    void on_data_available(dds::DataReader* reader) override { owner_.Receive(*reader); }

   private:
    FastReader& owner_;
  };

  void Receive(dds::DataReader& reader) noexcept {
    std::size_t waking = 0;  // samples that wake Wait() (the notifier counts them)
    try {
      Wire sample;
      dds::SampleInfo info;
      while (reader.take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;  // a dispose or unregister notice: no sample
        if (unread_.Push(std::move(sample))) ++waking;
      }
    } catch (...) {
      // A sample Fast DDS could not deserialize (e.g. a bad boolean) throws out of take; drop it.
      ++rejected_;
    }
    if (waking > 0) participant_->notifier().Notify(waking);
  }

  // The first rejection of each reader is printed: later ones only count, so a misbehaving
  // writer cannot flood the log.
  void Reject(const std::string& why) {
    if (rejected_.fetch_add(1) == 0) {
      std::fprintf(stderr, "vfleet transport: dropped a sample on '%s': %s\n", topic_name_.c_str(),
                   why.c_str());
    }
  }

  std::shared_ptr<Participant> participant_;
  std::string topic_name_;
  bool has_lease_;
  Listener listener_;
  dds::DataReader* reader_ = nullptr;
  UnreadSamples<Wire> unread_{kMaxUnreadSamples, Reader<T>::kWakeBatch};
  std::atomic<std::uint64_t> rejected_{0};
};

}  // namespace vfleet::transport::fastdds
