// The in-process bus (common/transport/memory/): the conversion properties every bus has
// (convert_properties.hpp: its bound checks refuse what the DDS backends refuse, saying the same),
// and the DDS behaviour the services rely on: reliable delivery in order, transient-local history
// per instance for late readers, volatile topics that give late readers nothing, matching, one
// type per topic name, the unread-sample bound, and Wait waking on data.
#include <catch2/catch.hpp>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "common/transport/memory/memory_bus.hpp"
#include "common/transport/partition_readers.hpp"
#include "tests/support/convert_properties.hpp"

namespace vfleet::transport::test {
namespace {

using memory::MemoryDomain;

template <typename T>
const Topic<T>& TopicOf();
template <> const Topic<msgs::VehicleState>& TopicOf() { return kVehicleStateTopic; }
template <> const Topic<msgs::FleetState>& TopicOf() { return kFleetStateTopic; }
template <> const Topic<msgs::ActuatorCommand>& TopicOf() { return kActuatorCommandTopic; }
template <> const Topic<msgs::Wind>& TopicOf() { return kWindTopic; }
template <> const Topic<msgs::SimClock>& TopicOf() { return kSimClockTopic; }
template <> const Topic<msgs::ContactList>& TopicOf() { return kContactListTopic; }
template <> const Topic<msgs::Mission>& TopicOf() { return kMissionTopic; }
template <> const Topic<msgs::BoatStatus>& TopicOf() { return kBoatStatusTopic; }
template <> const Topic<msgs::FleetCommand>& TopicOf() { return kFleetCommandTopic; }
template <> const Topic<msgs::Heartbeat>& TopicOf() { return kShoreHeartbeatTopic; }
template <> const Topic<msgs::Event>& TopicOf() { return kEventTopic; }

// The properties of convert_properties.hpp, through a writer and a reader on two participants.
struct MemoryWire {
  template <typename T>
  static Errors SendErrors(const T& value) {
    MemoryDomain domain;
    auto bus = domain.Join("sender");
    auto writer = MakeWriter(*bus, TopicOf<T>());
    Result<bool> sent = writer->Write(value);
    return sent.ok() ? Errors{} : sent.errors();
  }
  template <typename T>
  static Result<T> RoundTrip(const T& value) {
    MemoryDomain domain;
    auto a = domain.Join("sender");
    auto b = domain.Join("receiver");
    auto reader = MakeReader(*b, TopicOf<T>());
    auto writer = MakeWriter(*a, TopicOf<T>());
    Result<bool> sent = writer->Write(value);
    if (!sent) return sent.errors();
    std::vector<T> got = reader->Take();
    if (got.size() != 1) return Error{"RoundTrip", std::to_string(got.size()) + " samples received, expected 1"};
    return got.front();
  }
};

VFLEET_CONVERSION_PROPERTY_TESTS(MemoryWire)

msgs::BoatStatus Status(const std::string& id, std::uint64_t stamp) {
  msgs::BoatStatus s;
  s.vehicle_id = id;
  s.stamp_ns = stamp;
  return s;
}

TEST_CASE("memory bus: every reader of a topic gets every sample, in write order, on every participant",
          "[transport][memory]") {
  MemoryDomain domain;
  auto physics = domain.Join("physics");
  auto boat1 = domain.Join("boat-1");
  auto boat2 = domain.Join("boat-2");
  auto r1 = MakeReader(*boat1, kSimClockTopic);
  auto r2 = MakeReader(*boat2, kSimClockTopic);
  auto own = MakeReader(*physics, kSimClockTopic);  // a participant hears its own writers
  auto w = MakeWriter(*physics, kSimClockTopic);
  CHECK(w->matched_readers() == 3);
  CHECK(r1->matched_writers() == 1);
  for (std::uint64_t k = 0; k < 5; ++k) {
    msgs::SimClock c;
    c.step = k;
    REQUIRE(w->Write(c).ok());
  }
  CHECK(w->WaitForAcknowledgments(std::chrono::seconds(0)));
  for (auto* r : {r1.get(), r2.get(), own.get()}) {
    const auto got = r->Take();
    REQUIRE(got.size() == 5);
    for (std::uint64_t k = 0; k < 5; ++k) CHECK(got[k].step == k);
    CHECK(r->Take().empty());  // taken once
  }
}

TEST_CASE("memory bus: a late reader of a transient-local topic gets the last samples of each instance",
          "[transport][memory]") {
  MemoryDomain domain;
  auto boats = domain.Join("boats");
  auto shore = domain.Join("shore");
  auto w = MakeWriter(*boats, kBoatStatusTopic);  // depth 1 per instance
  REQUIRE(w->Write(Status("m1", 1)).ok());
  REQUIRE(w->Write(Status("m2", 2)).ok());
  REQUIRE(w->Write(Status("m1", 3)).ok());
  auto late = MakeReader(*shore, kBoatStatusTopic);
  const auto got = late->Take();
  REQUIRE(got.size() == 2);
  CHECK(got[0].vehicle_id == "m2");  // oldest first: m1's first status was replaced by its third
  CHECK(got[1].vehicle_id == "m1");
  CHECK(got[1].stamp_ns == 3);

  SECTION("deeper histories keep that many per instance") {
    auto events = MakeWriter(*boats, kEventTopic);  // depth 64, one instance
    for (int i = 0; i < 70; ++i) {
      msgs::Event e;
      e.stamp_ns = static_cast<std::uint64_t>(i);
      REQUIRE(events->Write(e).ok());
    }
    auto recorder = MakeReader(*shore, kEventTopic);
    const auto kept = recorder->Take();
    REQUIRE(kept.size() == 64);
    CHECK(kept.front().stamp_ns == 6);
    CHECK(kept.back().stamp_ns == 69);
  }
  SECTION("a writer's history goes with it") {
    w.reset();
    auto later = MakeReader(*shore, kBoatStatusTopic);
    CHECK(later->Take().empty());
  }
}

TEST_CASE("memory bus: a late reader of a volatile topic gets nothing written before it", "[transport][memory]") {
  MemoryDomain domain;
  auto bus = domain.Join("one");
  auto w = MakeWriter(*bus, kFleetCommandTopic);
  msgs::FleetCommand c;
  c.target = "*";
  REQUIRE(w->Write(c).ok());
  auto late = MakeReader(*bus, kFleetCommandTopic);
  CHECK(late->Take().empty());
  REQUIRE(w->Write(c).ok());
  CHECK(late->Take().size() == 1);
}

TEST_CASE("memory bus: partitions match by name, a wildcard reader hears every named one", "[transport][memory]") {
  MemoryDomain domain;
  auto boats = domain.Join("boats");
  auto shore = domain.Join("shore");
  auto m1 = MakeWriter(*boats, StatusTopicOf("m1"));
  auto m2 = MakeWriter(*boats, StatusTopicOf("m2"));
  auto plain = MakeWriter(*boats, kBoatStatusTopic);
  REQUIRE(m1->Write(Status("m1", 1)).ok());
  // Transient local: late readers get what each writer of their partition kept.
  auto of_m1 = MakeReader(*shore, StatusTopicOf("m1"));
  auto any = MakeReader(*shore, InPartition(kBoatStatusTopic, kAnyPartition));
  auto default_only = MakeReader(*shore, kBoatStatusTopic);
  CHECK(of_m1->matched_writers() == 1);
  CHECK(any->matched_writers() == 2);  // m1's and m2's, not the default partition's
  CHECK(default_only->matched_writers() == 1);
  REQUIRE(m2->Write(Status("m2", 2)).ok());
  REQUIRE(plain->Write(Status("x", 3)).ok());
  const auto first = of_m1->Take();
  REQUIRE(first.size() == 1);
  CHECK(first[0].vehicle_id == "m1");
  std::vector<std::string> heard;
  for (const auto& s : any->Take()) heard.push_back(s.vehicle_id);
  CHECK(heard == std::vector<std::string>{"m1", "m2"});
  const auto rest = default_only->Take();
  REQUIRE(rest.size() == 1);
  CHECK(rest[0].vehicle_id == "x");
}

TEST_CASE("partition readers: each boat's partition on its own, a sample naming another boat dropped and counted",
          "[transport][memory]") {
  MemoryDomain domain;
  auto boats = domain.Join("boats");
  auto shore = domain.Join("shore");
  std::vector<std::string> dropped;
  PartitionReaders<msgs::BoatStatus> of_fleet(*shore, kBoatStatusTopic, {"m1", "m2"},
                                              [&](const msgs::BoatStatus& s, const std::string& partition,
                                                  std::uint64_t /*dropped so far*/) {
                                                dropped.push_back(s.vehicle_id + " in " + partition);
                                              });
  PartitionReaders<msgs::BoatStatus> of_any(*shore, kBoatStatusTopic, {});
  auto m2 = MakeWriter(*boats, StatusTopicOf("m2"));
  auto m3 = MakeWriter(*boats, StatusTopicOf("m3"));
  REQUIRE(m2->Write(Status("m2", 1)).ok());
  REQUIRE(m2->Write(Status("m1", 2)).ok());  // m2's writer speaking for m1
  REQUIRE(m3->Write(Status("m3", 3)).ok());  // a boat this reader was not told of
  std::vector<std::string> kept;
  for (const auto& s : of_fleet.Take()) kept.push_back(s.vehicle_id);
  CHECK(kept == std::vector<std::string>{"m2"});
  CHECK(of_fleet.foreign() == 1);
  CHECK(dropped == std::vector<std::string>{"m1 in m2"});
  CHECK(of_fleet.matched_writers() == 1);
  // Without boats named: every partition, every sample, no way to tell the forgery.
  CHECK(of_any.Take().size() == 3);
  CHECK(of_any.foreign() == 0);
}

TEST_CASE("partition readers: an empty id reads the default partition, whose samples must name no one",
          "[transport][memory]") {
  MemoryDomain domain;
  auto ais = domain.Join("ais");
  auto boat = domain.Join("boat");
  std::vector<std::string> dropped;
  const auto note = [&](const msgs::ContactList& l, const std::string& partition, std::uint64_t) {
    dropped.push_back(l.recipient_id + " in '" + partition + "'");
  };
  PartitionReaders<msgs::ContactList> of_all(*boat, kContactListTopic, {""}, note);
  PartitionReaders<msgs::ContactList> of_m1(*boat, kBoatContactsTopic, {"m1"}, note);
  auto every = MakeWriter(*ais, kContactListTopic);
  auto to_m1 = MakeWriter(*ais, BoatContactsTopicOf("m1"));
  auto to_m2 = MakeWriter(*ais, BoatContactsTopicOf("m2"));
  const auto list = [](std::string recipient, std::uint64_t step) {
    msgs::ContactList l;
    l.recipient_id = std::move(recipient);
    l.step = step;
    return l;
  };
  REQUIRE(every->Write(list("", 1)).ok());
  REQUIRE(every->Write(list("m2", 2)).ok());  // a list cut for m2, sent to every boat
  REQUIRE(to_m1->Write(list("m1", 3)).ok());
  REQUIRE(to_m1->Write(list("", 4)).ok());  // the list of every contact in m1's partition
  REQUIRE(to_m2->Write(list("m2", 5)).ok());  // another partition: never heard
  std::vector<std::uint64_t> kept;
  for (const auto& l : of_all.Take()) kept.push_back(l.step);
  for (const auto& l : of_m1.Take()) kept.push_back(l.step);
  CHECK(kept == std::vector<std::uint64_t>{1, 3});
  CHECK(dropped == std::vector<std::string>{"m2 in ''", " in 'm1'"});
  CHECK(of_all.foreign() == 1);
  CHECK(of_m1.foreign() == 1);
}

TEST_CASE("memory bus: a topic name carries one message type", "[transport][memory]") {
  MemoryDomain domain;
  auto bus = domain.Join("one");
  auto clock = MakeReader(*bus, kSimClockTopic);
  const Topic<msgs::Wind> clash{kSimClockTopic.name, {}};
  CHECK_THROWS_AS(MakeWriter(*bus, clash), std::invalid_argument);
  // The same type under two names (the clock and the run state) is fine.
  CHECK_NOTHROW(MakeWriter(*bus, kRunStateTopic));
}

TEST_CASE("memory bus: a reader that is not taking keeps the newest samples and counts the dropped ones",
          "[transport][memory]") {
  MemoryDomain domain;
  auto bus = domain.Join("one");
  auto r = MakeReader(*bus, kVehicleStateTopic);
  auto w = MakeWriter(*bus, kVehicleStateTopic);
  msgs::VehicleState s;
  for (std::size_t i = 0; i < memory::kMaxUnreadSamples + 10; ++i) {
    s.step = i;
    REQUIRE(w->Write(s).ok());
  }
  const auto got = r->Take();
  REQUIRE(got.size() == memory::kMaxUnreadSamples);
  CHECK(got.front().step == 10);
  CHECK(r->rejected() == 10);
}

TEST_CASE("memory bus: Wait returns at once with data pending and wakes another thread when data comes",
          "[transport][memory]") {
  MemoryDomain domain;
  auto a = domain.Join("a");
  auto b = domain.Join("b");
  auto r = MakeReader(*b, kWindTopic);
  auto w = MakeWriter(*a, kWindTopic);
  CHECK_FALSE(b->Wait(std::chrono::milliseconds(0)));
  REQUIRE(w->Write(msgs::Wind{}).ok());
  CHECK(b->Wait(std::chrono::milliseconds(0)));
  CHECK_FALSE(a->Wait(std::chrono::milliseconds(0)));  // a has no reader: nothing woke it
  std::thread writer([&] { (void)w->Write(msgs::Wind{}); });
  CHECK(b->Wait(std::chrono::seconds(30)));  // woken by the write, long before the timeout
  writer.join();
  CHECK(r->Take().size() == 2);
}

TEST_CASE("memory bus: a reader that does not wake keeps its samples, wakes once turned on or after a batch",
          "[transport][memory]") {
  MemoryDomain domain;
  auto bus = domain.Join("one");
  auto quiet = MakeReader(*bus, kVehicleStateTopic);
  auto w = MakeWriter(*bus, kVehicleStateTopic);
  quiet->SetWakes(false);
  msgs::VehicleState s;
  REQUIRE(w->Write(s).ok());
  CHECK_FALSE(bus->Wait(std::chrono::milliseconds(0)));  // buffered, but no wake-up
  quiet->SetWakes(true);                                  // samples unread: Wait returns at once
  CHECK(bus->Wait(std::chrono::milliseconds(0)));
  CHECK(quiet->Take().size() == 1);
  quiet->SetWakes(false);
  for (std::size_t i = 0; i + 1 < Reader<msgs::VehicleState>::kWakeBatch; ++i) REQUIRE(w->Write(s).ok());
  CHECK_FALSE(bus->Wait(std::chrono::milliseconds(0)));
  REQUIRE(w->Write(s).ok());  // the batch is full: it wakes
  CHECK(bus->Wait(std::chrono::milliseconds(0)));
  CHECK(quiet->Take().size() == Reader<msgs::VehicleState>::kWakeBatch);
}

TEST_CASE("memory bus: WaitForSamples wakes once that many samples came, not before", "[transport][memory]") {
  MemoryDomain domain;
  auto a = domain.Join("a");
  auto b = domain.Join("b");
  auto r = MakeReader(*b, kWindTopic);
  auto w = MakeWriter(*a, kWindTopic);
  REQUIRE(w->Write(msgs::Wind{}).ok());
  REQUIRE(w->Write(msgs::Wind{}).ok());
  CHECK_FALSE(b->WaitForSamples(3, std::chrono::milliseconds(0)));  // two of three: not woken
  REQUIRE(w->Write(msgs::Wind{}).ok());
  REQUIRE(w->Write(msgs::Wind{}).ok());
  std::thread writer([&] { (void)w->Write(msgs::Wind{}); });
  CHECK(b->WaitForSamples(3, std::chrono::seconds(30)));  // the count starts again at each Wait
  writer.join();
  CHECK(r->Take().size() == 5);
}

TEST_CASE("memory bus: endpoints outlive the domain object: unmatched when the other side goes", "[transport][memory]") {
  auto domain = std::make_unique<MemoryDomain>();
  auto bus = domain->Join("one");
  auto r = MakeReader(*bus, kWindTopic);
  {
    auto w = MakeWriter(*bus, kWindTopic);
    CHECK(r->matched_writers() == 1);
  }
  CHECK(r->matched_writers() == 0);
  domain.reset();
  auto w = MakeWriter(*bus, kWindTopic);
  REQUIRE(w->Write(msgs::Wind{}).ok());
  CHECK(r->Take().size() == 1);
}

}  // namespace
}  // namespace vfleet::transport::test
