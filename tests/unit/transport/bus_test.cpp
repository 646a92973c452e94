// The bus over real loopback DDS, whichever backend it is built on, on this test process's own
// domain id: two processes exchanging every topic, a late joiner getting transient-local data,
// Wait(), bounds on send, and many participants on one host. Every wait has a deadline; none is a
// fixed sleep. Backend-specific cases: bus_fastdds_test.cpp, bus_cyclonedds_test.cpp.
#include <catch2/catch.hpp>

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "common/transport/bus.hpp"
#include "tests/unit/transport/bus_test_support.hpp"
#include "tests/unit/transport/peer_cases.hpp"
#include "tests/support/peer_process.hpp"
#include "tests/support/sample_messages.hpp"
#include "tests/unit/transport/topic_exchange.hpp"

namespace vfleet::transport::test {
namespace {

using Catch::Matchers::Contains;

const std::string kPeer = VFLEET_TRANSPORT_PEER;

TEST_CASE("a topic name cannot carry two message types on one bus", "[transport][bus][integration]") {
  auto bus = MakeBus("topic-types");
  auto missions = MakeWriter(*bus, kMissionTopic);
  const Topic<msgs::Event> events_on_mission_topic{kMissionTopic.name, kEventTopic.qos};
  CHECK_THROWS_WITH(MakeReader(*bus, events_on_mission_topic),
                    Contains("topic 'vf_mission' carries vfleet::wire::Mission, not vfleet::wire::Event"));
}

TEST_CASE("every topic crosses from another process to this one", "[transport][bus][integration]") {
  ExpectEveryTopicFrom(kPeer);
}

TEST_CASE("every topic crosses from this process to another one", "[transport][bus][integration]") {
  PublishEveryTopicTo(kPeer);
}

TEST_CASE("a process that joins late gets the Mission and every transient-local topic",
          "[transport][bus][integration]") {
  LateJoinerGetsTransientLocal(kPeer);
}

TEST_CASE("a process that joins late gets what another process wrote before", "[transport][bus][integration]") {
  JoinLateToPeersTransientLocal(kPeer);
}

TEST_CASE("Wait() times out without data and wakes when a sample arrives", "[transport][bus][integration]") {
  auto bus = MakeBus("wait");
  auto reader = MakeReader(*bus, kVehicleStateTopic);
  auto writer = MakeWriter(*bus, kVehicleStateTopic);
  REQUIRE(WaitUntil(
      *bus, [&] { return writer->matched_readers() > 0 && reader->matched_writers() > 0; },
      Clock::now() + kPatience));
  reader->Take();
  const auto before = Clock::now();
  CHECK_FALSE(bus->Wait(std::chrono::milliseconds(30)));
  CHECK(Clock::now() - before >= std::chrono::milliseconds(30));

  REQUIRE(writer->Write(SampleVehicleState()).ok());
  CHECK(bus->Wait(kPatience));
  const auto taken = reader->Take();
  REQUIRE(taken.size() == 1);
  CHECK(Same(taken.front(), SampleVehicleState()));
  CHECK(reader->Take().empty());
}

TEST_CASE("a reader that does not wake loses no sample and no wake-up when turned back on",
          "[transport][bus][integration]") {
  auto bus = MakeBus("set-wakes");
  auto reader = MakeReader(*bus, kVehicleStateTopic);
  auto writer = MakeWriter(*bus, kVehicleStateTopic);
  REQUIRE(WaitUntil(
      *bus, [&] { return writer->matched_readers() > 0 && reader->matched_writers() > 0; },
      Clock::now() + kPatience));
  reader->Take();
  while (bus->Wait(std::chrono::milliseconds(0))) {
  }
  reader->SetWakes(false);
  REQUIRE(writer->Write(SampleVehicleState()).ok());
  // The sample may be on its way or already buffered: either way turning wakes on must end the
  // wait, long before the patience runs out.
  reader->SetWakes(true);
  CHECK(bus->Wait(kPatience));
  std::vector<msgs::VehicleState> taken = reader->Take();
  for (auto until = Clock::now() + kPatience; taken.empty() && Clock::now() < until;) {
    bus->Wait(std::chrono::milliseconds(50));
    taken = reader->Take();
  }
  REQUIRE(taken.size() == 1);
  CHECK(Same(taken.front(), SampleVehicleState()));
}

TEST_CASE("WaitForSamples returns once that many samples arrived", "[transport][bus][integration]") {
  auto bus = MakeBus("wait-samples");
  auto reader = MakeReader(*bus, kVehicleStateTopic);
  auto writer = MakeWriter(*bus, kVehicleStateTopic);
  REQUIRE(WaitUntil(
      *bus, [&] { return writer->matched_readers() > 0 && reader->matched_writers() > 0; },
      Clock::now() + kPatience));
  reader->Take();
  while (bus->Wait(std::chrono::milliseconds(0))) {
  }
  for (std::uint64_t step = 0; step < 3; ++step) {
    msgs::VehicleState s = SampleVehicleState();
    s.step = step;
    REQUIRE(writer->Write(s).ok());
  }
  CHECK(bus->WaitForSamples(3, kPatience));
  CHECK(reader->Take().size() == 3);  // all three came before it returned
}

TEST_CASE("a writer refuses a value beyond a wire bound and sends nothing", "[transport][bus][integration]") {
  auto bus = MakeBus("bounds");
  auto reader = MakeReader(*bus, kEventTopic);
  auto writer = MakeWriter(*bus, kEventTopic);
  REQUIRE(WaitUntil(
      *bus, [&] { return writer->matched_readers() > 0 && reader->matched_writers() > 0; },
      Clock::now() + kPatience));
  msgs::Event too_long = SampleEvent();
  too_long.detail = std::string(300, 'd');
  const auto refused = writer->Write(too_long);
  REQUIRE_FALSE(refused.ok());
  CHECK_THAT(ToString(refused.errors()),
             Contains("Event.detail: 300 characters exceed the wire bound of 255"));

  msgs::Event fine = SampleEvent();
  fine.stamp_ns = 65;
  REQUIRE(writer->Write(fine).ok());
  std::vector<msgs::Event> got;
  REQUIRE(WaitUntil(
      *bus,
      [&] {
        for (auto& e : reader->Take()) got.push_back(e);
        return !got.empty();
      },
      Clock::now() + kPatience));
  REQUIRE(got.size() == 1);  // the refused one never left
  CHECK(got.front().stamp_ns == 65);
}

// Separate processes, not participants of one process: each takes a participant index (port
// pair) of its own, so this is where a too-small index range (Cyclone's default stops the 11th
// process) or peer range (Fast DDS's stops the 5th) would show.
TEST_CASE("15 processes that join late all get every transient-local topic", "[transport][bus][integration]") {
  constexpr int kProcesses = 15;
  auto bus = MakeBus("many-source");
  SampleWriters writers(*bus, Topics::kTransientLocal);
  REQUIRE(writers.WriteAll().empty());
  std::vector<std::unique_ptr<PeerProcess>> peers;
  for (int i = 0; i < kProcesses; ++i) {
    peers.push_back(std::make_unique<PeerProcess>(
        kPeer, std::vector<std::string>{"expect", std::to_string(TestDomainId()), "transient-local"}));
  }
  int done = 0;
  for (auto& peer : peers) {
    const int status = peer->Finish(std::chrono::seconds(30));
    INFO("peer output: " << peer->output());
    CHECK(status == 0);
    done += status == 0 ? 1 : 0;
  }
  CHECK(done == kProcesses);
}

// A fleet of 30+ boats plus services shares one host: with Fast DDS's default initial peers
// range (4) the 5th participant would never be found (docs/dds.md §1.1).
TEST_CASE("40 participants on one host all find the shore's Mission", "[transport][bus][integration]") {
  constexpr int kBoats = 39;
  auto shore = MakeBus("shore");
  auto mission_writer = MakeWriter(*shore, kMissionTopic);
  REQUIRE(mission_writer->Write(SampleMission()).ok());

  std::vector<std::unique_ptr<Bus>> boats;
  std::vector<std::unique_ptr<Reader<msgs::Mission>>> readers;
  for (int i = 0; i < kBoats; ++i) {
    boats.push_back(MakeBus("boat-" + std::to_string(i)));
    readers.push_back(MakeReader(*boats.back(), kMissionTopic));
  }
  std::vector<bool> got(kBoats, false);
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  int count = 0;
  // The writer's matched count can trail the data: Fast DDS replays transient-local history
  // to a new reader before it updates the count, so wait for both.
  while ((count < kBoats || mission_writer->matched_readers() < kBoats) && Clock::now() < deadline) {
    boats.front()->Wait(std::chrono::milliseconds(20));
    for (int i = 0; i < kBoats; ++i) {
      if (got[i]) continue;
      for (const auto& m : readers[i]->Take()) {
        if (Same(m, SampleMission())) {
          got[i] = true;
          ++count;
        }
      }
    }
  }
  CHECK(count == kBoats);
  CHECK(mission_writer->matched_readers() == kBoats);
}

}  // namespace
}  // namespace vfleet::transport::test
