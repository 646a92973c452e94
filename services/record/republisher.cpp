#include "services/record/republisher.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <thread>

#include "common/record/mcap_reader.hpp"
#include "common/transport/raw_bus.hpp"
#include "services/common/service_support.hpp"
#include "services/record/wire_topics.hpp"

namespace vfleet::record {
namespace {

// Lock-step: a writer waits for every reader's acknowledgement once it has sent this many samples
// since it last did. So no reader has more outstanding than its history holds (a recorder keeps
// 64 per instance; the writers kReplayHistory). Counted per writer, not over all of them: a wait
// lasts until the writer's next heartbeat, and every writer's wait then falls in the same few
// steps of the recording instead of in every batch of a few samples.
constexpr std::uint64_t kLockstepBatch = 60;

struct Load final : McapVisitor {
  const std::vector<std::string>& wanted;
  std::map<std::uint16_t, std::string> topics;
  std::vector<McapMessage> messages;
  std::string other_contract;
  explicit Load(const std::vector<std::string>& w) : wanted(w) {}
  void OnSchema(const McapSchema& s) override {
    if (other_contract.empty()) other_contract = transport::OtherWireContract(s.name, s.encoding, s.data);
  }
  void OnChannel(const McapChannel& c) override {
    const bool known = FindWireTopic(c.topic) != nullptr;
    const bool chosen = wanted.empty() || std::find(wanted.begin(), wanted.end(), c.topic) != wanted.end();
    topics[c.id] = known && chosen ? c.topic : "";
  }
  void OnMessage(const McapMessage& m) override {
    if (!topics[m.channel_id].empty()) messages.push_back(m);
  }
};

}  // namespace

Result<Recording> LoadRecording(const std::string& path, const std::vector<std::string>& topics) {
  for (const auto& t : topics) {
    if (FindWireTopic(t) == nullptr) return Error{"--topics", "no topic '" + t + "'"};
  }
  Load load(topics);
  auto report = ReadMcap(path, load);
  if (!report) return report.errors();
  Recording r;
  for (const auto& [id, topic] : load.topics) {
    if (r.topics.size() < id) r.topics.resize(id);
    r.topics[id - 1] = topic;
  }
  r.messages = std::move(load.messages);
  r.truncated = report->truncated;
  r.other_contract = std::move(load.other_contract);
  return r;
}

Result<RepublishReport> Republish(const Recording& recording, transport::RawBus& bus, const RepublishOptions& o,
                                  std::ostream& log) {
  // Every writer before the first message, so that readers match them all while we wait.
  std::map<std::pair<std::string, std::string>, std::unique_ptr<transport::RawWriter>> writers;
  std::vector<transport::RawWriter*> by_message(recording.messages.size(), nullptr);
  RepublishReport report;
  for (std::size_t i = 0; i < recording.messages.size(); ++i) {
    const McapMessage& m = recording.messages[i];
    const std::string& topic = recording.topics[m.channel_id - 1];
    const WireTopic* wire = FindWireTopic(topic);
    auto partition = wire->partition_of(m.data);
    if (!partition) {
      if (report.refused++ < 5) log << "vfleet-replay: " << topic << " message " << m.sequence << ": " << ToString(partition.errors()) << "\n";
      continue;
    }
    auto& writer = writers[{topic, *partition}];
    if (!writer) {
      auto made = wire->open_writer(bus, m.data);
      if (!made) return made.errors();
      writer = std::move(made).value();
    }
    by_message[i] = writer.get();
  }
  // Every topic matched before the first message: a volatile topic's samples reach only the
  // readers matched when they are written.
  const auto wait_until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_for_readers_s);
  const auto unmatched = [&] {
    std::set<std::string> out;
    for (const auto& [key, writer] : writers) {
      if (writer->matched_readers() == 0) out.insert(key.first);
    }
    return out;
  };
  while (!unmatched().empty() && std::chrono::steady_clock::now() < wait_until && !service::StopRequested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (const auto missing = unmatched(); !missing.empty()) {
    log << "vfleet-replay: no reader of";
    for (const auto& t : missing) log << " " << t;
    log << " within " << o.wait_for_readers_s << " s; sending anyway\n";
  }
  const auto start = std::chrono::steady_clock::now();
  auto last_progress = start;
  const std::uint64_t t0 = recording.messages.empty() ? 0 : recording.messages.front().log_time_ns;
  std::map<transport::RawWriter*, std::uint64_t> outstanding;  // sent since its last wait for acknowledgments
  for (std::size_t i = 0; i < recording.messages.size() && !service::StopRequested(); ++i) {
    if (by_message[i] == nullptr) continue;
    const McapMessage& m = recording.messages[i];
    if (!o.lockstep && m.log_time_ns > t0) {
      const auto due = start + std::chrono::nanoseconds(static_cast<std::int64_t>(static_cast<double>(m.log_time_ns - t0) / o.speed));
      std::this_thread::sleep_until(due);
    }
    auto written = by_message[i]->Write(m.data);
    if (!written) {
      if (report.refused++ < 5) log << "vfleet-replay: message " << i << ": " << ToString(written.errors()) << "\n";
      continue;
    }
    ++report.sent;
    if (o.lockstep && ++outstanding[by_message[i]] == kLockstepBatch) {
      by_message[i]->WaitForAcknowledgments(std::chrono::seconds(5));
      outstanding[by_message[i]] = 0;
    }
    const auto now = std::chrono::steady_clock::now();
    if (o.progress_every_s > 0 && now - last_progress >= std::chrono::duration<double>(o.progress_every_s)) {
      last_progress = now;
      log << "vfleet-replay: " << report.sent << " of " << recording.messages.size() << " messages, t="
          << service::Seconds(static_cast<double>(m.log_time_ns - t0) * 1e-9) << " s of the recording" << std::endl;
    }
  }
  for (auto& [key, writer] : writers) writer->WaitForAcknowledgments(std::chrono::seconds(2));
  return report;
}

}  // namespace vfleet::record
