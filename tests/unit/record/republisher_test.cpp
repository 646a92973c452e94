// vfleet-replay's pacing (services/record/republisher.hpp) against a bus that only records what
// each writer is asked to do: a lock-step replay waits on a writer for its readers'
// acknowledgements after every 60 samples of that writer's, never more outstanding.
#include <catch2/catch.hpp>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "services/record/republisher.hpp"

namespace vfleet::record {
namespace {

// What the writers were asked, in order: "vf_wind write", "vf_wind wait", ...
using Calls = std::vector<std::string>;

class CountingWriter final : public transport::RawWriter {
 public:
  CountingWriter(std::string topic, Calls& calls) : topic_(std::move(topic)), calls_(calls) {}
  Result<bool> Write(const std::vector<std::uint8_t>&) override {
    calls_.push_back(topic_ + " write");
    return true;
  }
  int matched_readers() const override { return 1; }
  bool WaitForAcknowledgments(std::chrono::nanoseconds) override {
    calls_.push_back(topic_ + " wait");
    return true;
  }

 private:
  std::string topic_;
  Calls& calls_;
};

class CountingBus final : public transport::RawBus {
 public:
#define VFLEET_COUNTING_ENDPOINTS(Message)                                                                   \
  std::unique_ptr<transport::RawReader> CreateRawReader(const transport::Topic<msgs::Message>&) override { \
    return nullptr;                                                                                          \
  }                                                                                                          \
  std::unique_ptr<transport::RawWriter> CreateRawWriter(const transport::Topic<msgs::Message>& topic) override { \
    return std::make_unique<CountingWriter>(std::string(topic.name), calls);                                  \
  }
  VFLEET_FOR_EACH_TOPIC_MESSAGE(VFLEET_COUNTING_ENDPOINTS)
#undef VFLEET_COUNTING_ENDPOINTS
  bool Wait(std::chrono::nanoseconds) override { return false; }
  std::string transport_description() const override { return "counting"; }
  Calls calls;
};

// `n` messages of each of two unpartitioned topics, alternating: a wind and a clock of zeros, as
// CDR (the encapsulation header, then the members).
Recording TwoTopics(int n) {
  const std::vector<std::uint8_t> wind = [] {
    std::vector<std::uint8_t> b = {0, 1, 0, 0};
    b.resize(4 + 3 * 8);
    return b;
  }();
  const std::vector<std::uint8_t> clock = [] {
    std::vector<std::uint8_t> b = {0, 1, 0, 0};
    b.resize(4 + 3 * 8 + 4 + 1);
    return b;
  }();
  Recording r;
  r.topics = {"vf_wind", "vf_sim_clock"};
  for (int i = 0; i < 2 * n; ++i) {
    McapMessage m;
    m.channel_id = static_cast<std::uint16_t>(1 + i % 2);
    m.sequence = static_cast<std::uint32_t>(i);
    m.log_time_ns = static_cast<std::uint64_t>(i) * 1000;
    m.data = i % 2 == 0 ? wind : clock;
    r.messages.push_back(m);
  }
  return r;
}

// How many samples each writer had sent without a wait, at most, over the run.
std::map<std::string, int> MostOutstanding(const Calls& calls) {
  std::map<std::string, int> now, most;
  for (const auto& c : calls) {
    const auto space = c.rfind(' ');
    const std::string topic = c.substr(0, space);
    if (c.substr(space + 1) == "wait") now[topic] = 0;
    else most[topic] = std::max(most[topic], ++now[topic]);
  }
  return most;
}

TEST_CASE("a lock-step replay waits on each writer after 60 of its own samples, and on every writer at the end",
          "[record][replay]") {
  CountingBus bus;
  std::ostringstream log;
  RepublishOptions o;
  o.lockstep = true;
  o.progress_every_s = 0;
  const auto report = Republish(TwoTopics(150), bus, o, log);
  REQUIRE(report.ok());
  REQUIRE(report->sent == 300);
  const auto most = MostOutstanding(bus.calls);
  CHECK(most.at("vf_wind") == 60);
  CHECK(most.at("vf_sim_clock") == 60);
  // Two waits each in the run (after 60 and 120 samples), and one each at the end.
  for (const char* topic : {"vf_wind", "vf_sim_clock"}) {
    INFO(topic);
    CHECK(std::count(bus.calls.begin(), bus.calls.end(), std::string(topic) + " wait") == 3);
  }
  CHECK(bus.calls.back().substr(bus.calls.back().rfind(' ') + 1) == "wait");
}

TEST_CASE("a paced replay waits for acknowledgements only at the end", "[record][replay]") {
  CountingBus bus;
  std::ostringstream log;
  RepublishOptions o;
  o.speed = 1e6;  // 300 us of recording: no sleep worth the name
  o.progress_every_s = 0;
  const auto report = Republish(TwoTopics(150), bus, o, log);
  REQUIRE(report.ok());
  REQUIRE(report->sent == 300);
  CHECK(MostOutstanding(bus.calls).at("vf_wind") == 150);
  CHECK(std::count(bus.calls.begin(), bus.calls.end(), std::string("vf_wind wait")) == 1);
}

}  // namespace
}  // namespace vfleet::record
