#pragma once
// Reader<T> over a Cyclone DDS reader.
//
// The data-available listener runs on a Cyclone thread: it takes the samples on loan, converts
// them (a value the wire bounds or enum ranges forbid becomes an error, reported by Take() on the
// service's thread), buffers the results and raises the bus's notifier. It never throws into the
// middleware.

#include <dds/dds.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/transport/bus.hpp"
#include "common/transport/cyclonedds/endpoint_qos.hpp"
#include "common/transport/cyclonedds/participant.hpp"
#include "common/transport/security_policy.hpp"
#include "common/transport/cyclonedds/wire_types.hpp"
#include "common/transport/unread_samples.hpp"

namespace vfleet::transport::cyclonedds {

template <typename T>
class CycloneReader final : public Reader<T> {
  using Wire = typename WireOf<T>::Type;

 public:
  CycloneReader(std::shared_ptr<Participant> participant, const Topic<T>& topic)
      : participant_(std::move(participant)), topic_name_(topic.name), has_lease_(topic.qos.liveliness_lease_ms > 0) {
    const dds_entity_t dds_topic = participant_->TopicFor(topic.name, WireOf<T>::Descriptor());
    const QosPtr qos = MakeReaderQos(topic.qos);
    // The implicit publisher or subscriber Cyclone makes for this endpoint takes its partition.
    const std::string partition(topic.partition);
    if (!partition.empty()) dds_qset_partition1(qos.get(), partition.c_str());
    dds_listener_t* listener = dds_create_listener(this);
    dds_lset_data_available(listener, &CycloneReader::OnDataAvailable);
    // The listener may run inside dds_create_reader (for transient-local data already there),
    // before reader_ is set: it uses the reader handle Cyclone passes it.
    reader_ = dds_create_reader(participant_->entity(), dds_topic, qos.get(), listener);
    dds_delete_listener(listener);  // the reader keeps its own copy
    if (reader_ < 0) {
      throw EndpointRefused("vfleet transport: creating a reader on '" + topic_name_ +
                               "' failed: " + ReturnCodeName(reader_) +
                               PermissionHint(participant_->security_role(), topic_name_, partition, false));
    }
  }
  // dds_delete waits for a listener call in progress, so `this` outlives the last one.
  ~CycloneReader() override {
    if (const dds_return_t rc = dds_delete(reader_); rc < 0) {
      std::fprintf(stderr, "vfleet transport: deleting a reader failed: %s\n", dds_strretcode(rc));
    }
  }
  CycloneReader(const CycloneReader&) = delete;
  CycloneReader& operator=(const CycloneReader&) = delete;

  std::vector<T> Take() override {
    std::vector<Result<T>> received = unread_.TakeAll();
    std::vector<T> out;
    out.reserve(received.size());
    for (auto& value : received) {
      if (value) {
        out.push_back(std::move(value).value());
      } else {
        Reject(ToString(value.errors()));
      }
    }
    return out;
  }

  int matched_writers() const override {
    dds_subscription_matched_status_t status{};
    if (dds_get_subscription_matched_status(reader_, &status) < 0) return 0;
    return static_cast<int>(status.current_count);
  }

  int alive_writers() const override {
    if (!has_lease_) return matched_writers();
    dds_liveliness_changed_status_t status{};
    if (dds_get_liveliness_changed_status(reader_, &status) < 0) return 0;
    return static_cast<int>(status.alive_count);
  }

  // Samples dropped unread (beyond the buffer's bound), lost to allocation, or refused on conversion.
  std::uint64_t rejected() const override { return rejected_.load() + unread_.dropped(); }

  void SetWakes(bool wakes) override {
    if (unread_.SetWakes(wakes)) participant_->notifier().Notify();
  }

 private:
  static void OnDataAvailable(dds_entity_t reader, void* self) {
    static_cast<CycloneReader*>(self)->Receive(reader);
  }

  // Returns a batch of loaned samples to Cyclone however the conversion ends.
  struct Loan {
    dds_entity_t reader;
    void** samples;
    dds_return_t count;
    ~Loan() {
      if (count > 0) dds_return_loan(reader, samples, count);
    }
  };

  void Receive(dds_entity_t reader) noexcept {
    constexpr std::size_t kBatch = 16;
    std::size_t waking = 0;  // samples that wake Wait() (the notifier counts them)
    try {
      for (;;) {
        void* samples[kBatch] = {};
        dds_sample_info_t infos[kBatch];
        const Loan loan{reader, samples, dds_take(reader, samples, infos, kBatch, kBatch)};
        if (loan.count <= 0) break;
        for (dds_return_t i = 0; i < loan.count; ++i) {
          if (!infos[i].valid_data) continue;  // a dispose or unregister notice: no sample
          if (unread_.Push(FromWire(*static_cast<const Wire*>(samples[i])))) ++waking;
        }
        if (static_cast<std::size_t>(loan.count) < kBatch) break;
      }
    } catch (...) {
      // Only allocation can fail here; the sample is lost and counted.
      ++rejected_;
    }
    if (waking > 0) participant_->notifier().Notify(waking);
  }

  // The first rejection of each reader is printed: later ones only count, so a misbehaving
  // writer cannot flood the log.
  void Reject(const std::string& why) {
    if (rejected_.fetch_add(1) == 0) {
      std::fprintf(stderr, "vfleet transport: dropped a sample on '%s': %s\n", topic_name_.c_str(), why.c_str());
    }
  }

  std::shared_ptr<Participant> participant_;
  std::string topic_name_;
  bool has_lease_;
  UnreadSamples<Result<T>> unread_{kMaxUnreadSamples, Reader<T>::kWakeBatch};
  std::atomic<std::uint64_t> rejected_{0};
  dds_entity_t reader_ = 0;
};

}  // namespace vfleet::transport::cyclonedds
