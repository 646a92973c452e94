#pragma once
// Reading a topic that is partitioned by key (topics.hpp, PartitionedByKey): boat-ID's samples
// travel in partition ID (a service's events in its name's), where on a secure fleet only that
// identity may write. One reader per writer whose samples count, each on that writer's
// partition: a sample there whose key (PartitionKeyOf) names another is a fault or a forgery (any
// identity of a plain fleet, or boat-ID speaking for another), so it is dropped and counted. An
// empty id is the default partition, whose samples name no one (a boat without a contact range
// reads the list of every contact there, not one cut for a boat). With no ids given, one reader
// of every partition (kAnyPartition), for the tools that list whatever boats there are; that
// reader cannot tell who wrote a sample.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/transport/bus.hpp"
#include "common/transport/topics.hpp"

namespace vfleet::transport {

template <typename T>
class PartitionReaders {
 public:
  // Told of each dropped sample, with the partition it came in and how many were dropped so far
  // (this one included).
  using OnForeign = std::function<void(const T& sample, const std::string& partition, std::uint64_t dropped)>;

  PartitionReaders(Bus& bus, const Topic<T>& topic, const std::vector<std::string>& boats, OnForeign on_foreign = {})
      : on_foreign_(std::move(on_foreign)) {
    if (boats.empty()) readers_.push_back({std::nullopt, MakeReader(bus, InPartition(topic, kAnyPartition))});
    for (const auto& id : boats) readers_.push_back({id, MakeReader(bus, InPartition(topic, id))});
  }

  // Every boat's samples since the last Take(), boat by boat in the order given.
  std::vector<T> Take() {
    std::vector<T> out;
    for (auto& [key, reader] : readers_) {
      for (auto& sample : reader->Take()) {
        if (!key || PartitionKeyOf(sample) == *key) {
          out.push_back(std::move(sample));
          continue;
        }
        ++foreign_;
        if (on_foreign_) on_foreign_(sample, *key, foreign_);
      }
    }
    return out;
  }
  void SetWakes(bool wakes) {
    for (auto& r : readers_) r.reader->SetWakes(wakes);
  }
  int matched_writers() const {
    int n = 0;
    for (const auto& r : readers_) n += r.reader->matched_writers();
    return n;
  }
  std::uint64_t foreign() const noexcept { return foreign_; }

 private:
  struct Partition {
    std::optional<std::string> key;  // what every sample's key must be; none: the reader of every partition
    std::unique_ptr<Reader<T>> reader;
  };
  std::vector<Partition> readers_;
  OnForeign on_foreign_;
  std::uint64_t foreign_ = 0;
};

}  // namespace vfleet::transport
