#include "tests/unit/transport/topic_exchange.hpp"

#include <memory>

#include "tests/support/sample_messages.hpp"

namespace vfleet::transport::test {
namespace {

// Calls f(topic, sample) for every topic of topics.hpp that `which` selects.
template <typename F>
void ForEachTopic(Topics which, F&& f) {
  auto visit = [&](const auto& topic, const auto& sample) {
    if (which == Topics::kAll || topic.qos.durability == Durability::kTransientLocal) f(topic, sample);
  };
  visit(kVehicleStateTopic, SampleVehicleState());
  visit(kFleetStateTopic, SampleFleetState(3));
  visit(kActuatorCommandTopic, SampleActuatorCommand());
  visit(kSimClockTopic, SampleSimClock());
  visit(kWindTopic, SampleWind());
  visit(kContactListTopic, SampleContactList());
  visit(BoatContactsTopicOf("m1"), SampleContactList());
  visit(kMissionTopic, SampleMission());
  visit(kBoatStatusTopic, SampleBoatStatus());
  visit(kFleetCommandTopic, SampleFleetCommand());
  visit(kShoreHeartbeatTopic, SampleHeartbeat());
  visit(kPhysicsHeartbeatTopic, SampleHeartbeat());
  visit(kEventTopic, SampleEvent());
}

}  // namespace

SampleWriters::SampleWriters(Bus& bus, Topics which) {
  ForEachTopic(which, [&](const auto& topic, const auto& sample) {
    std::shared_ptr writer = MakeWriter(bus, topic);
    matched_.push_back([writer] { return writer->matched_readers(); });
    write_.push_back([writer, sample, name = std::string(topic.name)] {
      auto written = writer->Write(sample);
      return written ? std::string() : name + ": " + ToString(written.errors());
    });
  });
}

int SampleWriters::min_matched() const {
  int least = -1;
  for (const auto& matched : matched_) {
    const int n = matched();
    if (least < 0 || n < least) least = n;
  }
  return least;
}

bool SampleWriters::WaitMatched(Bus& bus, std::chrono::steady_clock::time_point deadline) const {
  // Matching raises no data notification: re-check at short intervals, returning as soon as done.
  while (min_matched() < 1) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    bus.Wait(std::chrono::milliseconds(5));
  }
  return true;
}

std::string SampleWriters::WriteAll() const {
  for (const auto& write : write_) {
    if (std::string error = write(); !error.empty()) return error;
  }
  return {};
}

SampleReaders::SampleReaders(Bus& bus, Topics which) {
  ForEachTopic(which, [&](const auto& topic, const auto& sample) {
    std::shared_ptr reader = MakeReader(bus, topic);
    Entry entry;
    entry.topic = std::string(topic.name);
    entry.take = [reader, sample](int& equal, int& different) {
      for (const auto& received : reader->Take()) ++(Same(received, sample) ? equal : different);
    };
    entry.rejected = [reader] { return reader->rejected(); };
    entry.matched = [reader] { return reader->matched_writers(); };
    entries_.push_back(std::move(entry));
  });
}

bool SampleReaders::WaitMatched(Bus& bus, std::chrono::steady_clock::time_point deadline) const {
  auto all_matched = [this] {
    for (const auto& e : entries_) {
      if (e.matched() < 1) return false;
    }
    return true;
  };
  while (!all_matched()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    bus.Wait(std::chrono::milliseconds(5));
  }
  return true;
}

bool SampleReaders::WaitAll(Bus& bus, std::chrono::steady_clock::time_point deadline) {
  for (;;) {
    for (auto& e : entries_) e.take(e.equal, e.different);
    if (missing().empty()) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    bus.Wait(deadline - now);
  }
}

std::string SampleReaders::missing() const {
  std::string out;
  for (const auto& e : entries_) {
    if (e.equal > 0) continue;
    if (!out.empty()) out += ", ";
    out += e.topic;
    if (e.different > 0) out += " (" + std::to_string(e.different) + " differed)";
  }
  return out;
}

std::uint64_t SampleReaders::rejected() const {
  std::uint64_t total = 0;
  for (const auto& e : entries_) total += e.rejected();
  return total;
}

}  // namespace vfleet::transport::test
