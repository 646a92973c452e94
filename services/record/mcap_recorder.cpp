#include "services/record/mcap_recorder.hpp"

#include <algorithm>
#include <map>

#include "common/transport/topics.hpp"
#include "services/record/wire_topics.hpp"

namespace vfleet::record {

Result<std::unique_ptr<McapRecorder>> McapRecorder::Create(transport::RawBus& bus, McapWriter& out,
                                                           const std::vector<std::string>& topics) {
  for (const auto& name : topics) {
    if (FindWireTopic(name) == nullptr) {
      std::string known;
      for (const auto& t : WireTopics()) known += (known.empty() ? "" : ", ") + t.name;
      return Error{"--topics", "no topic '" + name + "' (known: " + known + ")"};
    }
  }
  std::unique_ptr<McapRecorder> r(new McapRecorder(out));
  std::map<std::string, std::uint16_t> schemas;
  for (const auto& t : WireTopics()) {
    if (!topics.empty() && std::find(topics.begin(), topics.end(), t.name) == topics.end()) continue;
    auto schema = schemas.find(t.type);
    if (schema == schemas.end()) schema = schemas.emplace(t.type, out.AddSchema(t.type, "omgidl", transport::WireIdlText())).first;
    std::map<std::string, std::string> metadata;
    if (transport::PartitionedByKey(t.name)) {
      metadata["partition"] = "the sample's " + std::string(transport::PartitionKeyField(t.name));
    }
    const auto id = out.AddChannel(schema->second, t.name, "cdr", metadata);
    r->channels_.push_back({t.name, id, t.open_reader(bus)});
  }
  return r;
}

// In the order of arrival across topics (each reader's own order kept): the file reads as the
// fleet was heard, which is what a replay feeds a controller.
Result<std::size_t> McapRecorder::Pump() {
  struct Arrived {
    std::uint16_t channel;
    transport::RawSample sample;
  };
  std::vector<Arrived> arrived;
  for (auto& c : channels_) {
    for (auto& s : c.reader->Take()) arrived.push_back({c.id, std::move(s)});
  }
  std::stable_sort(arrived.begin(), arrived.end(),
                   [](const Arrived& a, const Arrived& b) { return a.sample.received_ns < b.sample.received_ns; });
  for (const auto& a : arrived) {
    auto written = out_.Write(a.channel, a.sample.received_ns, a.sample.source_ns, a.sample.cdr.data(), a.sample.cdr.size());
    if (!written) return written.errors();
  }
  return arrived.size();
}

int McapRecorder::matched_writers(const std::string& topic) const {
  for (const auto& c : channels_) {
    if (c.topic == topic) return c.reader->matched_writers();
  }
  return 0;
}

std::uint64_t McapRecorder::dropped() const {
  std::uint64_t n = 0;
  for (const auto& c : channels_) n += c.reader->dropped();
  return n;
}

}  // namespace vfleet::record

namespace vfleet::record {

std::string McapRecorder::Losses() const {
  std::string out;
  for (const auto& c : channels_) {
    if (const auto n = c.reader->lost(); n > 0) out += (out.empty() ? "" : ", ") + c.topic + " " + std::to_string(n);
  }
  return out;
}

}  // namespace vfleet::record
