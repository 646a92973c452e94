#include "services/record/wire_topics.hpp"

#include <algorithm>
#include <type_traits>
#include <utility>

#include "common/transport/topics.hpp"
#include "services/record/csv_rows.hpp"

namespace vfleet::record {
namespace {

// The partition a sample travels in: what transport::PartitionKeyOf says, for the types it knows.
template <typename T, typename = void>
struct HasPartitionKey : std::false_type {};
template <typename T>
struct HasPartitionKey<T, std::void_t<decltype(transport::PartitionKeyOf(std::declval<const T&>()))>> : std::true_type {};

template <typename T>
std::string PartitionOf(const T& sample) {
  if constexpr (HasPartitionKey<T>::value) {
    return transport::PartitionKeyOf(sample);
  } else {
    return {};
  }
}

template <typename T>
WireTopic Entry(const transport::Topic<T>& topic) {
  WireTopic w;
  w.name = std::string(topic.name);
  w.type = transport::WireTypeName<T>();
  const bool by_key = transport::PartitionedByKey(topic.name);
  w.open_reader = [topic, by_key](transport::RawBus& bus) {
    return bus.CreateRawReader(by_key ? transport::InPartition(topic, "*") : topic);
  };
  w.partition_of = [by_key](const std::vector<std::uint8_t>& cdr) -> Result<std::string> {
    auto value = transport::DecodeCdr<T>(cdr);
    if (!value) return value.errors();
    return by_key ? PartitionOf(*value) : std::string();
  };
  // A replayer's writer keeps kReplayHistory samples per instance, so that what it sends in a
  // burst is not overwritten before every reader has it; a lock-step replay waits for the
  // readers' acknowledgements, so it asks for them promptly.
  transport::Topic<T> deep = topic;
  deep.qos.history_depth = std::max(deep.qos.history_depth, kReplayHistory);
  deep.qos.prompt_acknowledgments = true;
  w.open_writer = [deep, partition_of = w.partition_of](transport::RawBus& bus, const std::vector<std::uint8_t>& cdr)
      -> Result<std::unique_ptr<transport::RawWriter>> {
    auto partition = partition_of(cdr);
    if (!partition) return partition.errors();
    return bus.CreateRawWriter(transport::InPartition(deep, *partition));
  };
  w.csv_header = Csv<T>::Header();
  w.csv_rows = [](const std::vector<std::uint8_t>& cdr, std::ostream& out) -> Result<bool> {
    auto value = transport::DecodeCdr<T>(cdr);
    if (!value) return value.errors();
    Csv<T>::Rows(*value, out);
    return true;
  };
  return w;
}

}  // namespace

const std::vector<WireTopic>& WireTopics() {
  static const std::vector<WireTopic> topics = [] {
    std::vector<WireTopic> all;
    transport::ForEachTopic([&](const auto& topic) { all.push_back(Entry(topic)); });
    return all;
  }();
  return topics;
}

const WireTopic* FindWireTopic(std::string_view name) {
  for (const auto& t : WireTopics()) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

}  // namespace vfleet::record
