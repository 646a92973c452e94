// The Fast DDS bus over real loopback DDS, on this test process's own domain id: two processes
// exchanging every topic, a late joiner getting transient-local data, Wait(), bounds on send,
// rejection on receive, and many participants on one host. Every wait has a deadline; none is a
// fixed sleep.
#include <catch2/catch.hpp>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "common/transport/bus.hpp"
#include "common/transport/fastdds/endpoint_qos.hpp"
#include "common/transport/fastdds/profile.hpp"
#include "common/transport/fastdds/wire_types.hpp"
#include "tests/unit/transport/peer_process.hpp"
#include "tests/unit/transport/sample_messages.hpp"
#include "tests/unit/transport/topic_exchange.hpp"

namespace vfleet::transport::test {
namespace {

using Catch::Matchers::Contains;
using Clock = std::chrono::steady_clock;

constexpr auto kPatience = std::chrono::seconds(15);
const std::string kPeer = VFLEET_TRANSPORT_PEER;

std::unique_ptr<Bus> MakeBus(const std::string& name) {
  BusOptions options;
  options.domain_id = TestDomainId();
  options.participant_name = name;
  auto bus = CreateBus(options);
  INFO((bus ? std::string() : ToString(bus.errors())));
  REQUIRE(bus.ok());
  return std::move(bus).value();
}

// Waits on the bus until `done()` or the deadline; true if done.
template <typename Done>
bool WaitUntil(Bus& bus, Done done, Clock::time_point deadline) {
  while (!done()) {
    if (Clock::now() >= deadline) return false;
    bus.Wait(std::chrono::milliseconds(5));
  }
  return true;
}

TEST_CASE("the bus reports the transport it verified", "[transport][bus][integration]") {
  auto bus = MakeBus("describe");
  CHECK_THAT(bus->transport_description(), Contains("UDPv4 on 127.0.0.1"));
  CHECK_THAT(bus->transport_description(), Contains("[verified]"));
}

// The UDP sockets this process owns, as "address:port" in /proc/net/udp's hex form (0100007F is
// 127.0.0.1), from both /proc/net/udp and /proc/net/udp6.
std::vector<std::string> OwnUdpSockets() {
  std::set<std::string> inodes;
  for (const auto& fd : std::filesystem::directory_iterator("/proc/self/fd")) {
    std::error_code ec;
    const std::string target = std::filesystem::read_symlink(fd.path(), ec).string();
    if (!ec && target.rfind("socket:[", 0) == 0) inodes.insert(target.substr(8, target.size() - 9));
  }
  std::vector<std::string> sockets;
  for (const char* table : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state, queues, timer, retransmits, uid, timeout, inode;
      fields >> slot >> local >> remote >> state >> queues >> timer >> retransmits >> uid >> timeout >> inode;
      if (inodes.count(inode) != 0) sockets.push_back(local);
    }
  }
  return sockets;
}

TEST_CASE("a bus binds its UDP sockets to 127.0.0.1 only", "[transport][bus][integration]") {
  {
    // The helper itself sees a socket bound to every interface (bound only: nothing is sent).
    const int probe = ::socket(AF_INET, SOCK_DGRAM, 0);
    REQUIRE(probe >= 0);
    sockaddr_in any{};
    any.sin_family = AF_INET;
    any.sin_addr.s_addr = htonl(INADDR_ANY);
    REQUIRE(::bind(probe, reinterpret_cast<sockaddr*>(&any), sizeof any) == 0);
    const auto seen = OwnUdpSockets();
    ::close(probe);
    CHECK(std::any_of(seen.begin(), seen.end(),
                      [](const std::string& s) { return s.rfind("00000000:", 0) == 0; }));
  }
  auto bus = MakeBus("sockets");
  auto writer = MakeWriter(*bus, kVehicleStateTopic);
  auto reader = MakeReader(*bus, kVehicleStateTopic);
  const std::vector<std::string> sockets = OwnUdpSockets();
  REQUIRE_FALSE(sockets.empty());
  for (const auto& local : sockets) {
    INFO("socket bound to " << local << " (hex address:port)");
    CHECK(local.rfind("0100007F:", 0) == 0);
  }
}

// A test double of Bus (as the lead's service tests use) cannot make DDS endpoints.
TEST_CASE("MakeWriter refuses a bus that this backend did not create", "[transport][bus][integration]") {
  struct FakeBus final : Bus {
    bool Wait(std::chrono::nanoseconds) override { return false; }
    std::string transport_description() const override { return "fake"; }
  } fake;
  CHECK_THROWS_WITH(MakeWriter(fake, kEventTopic), Contains("need a bus made by this backend's CreateBus"));
}

TEST_CASE("a topic name cannot carry two message types on one bus", "[transport][bus][integration]") {
  auto bus = MakeBus("topic-types");
  auto missions = MakeWriter(*bus, kMissionTopic);
  const Topic<msgs::Event> events_on_mission_topic{kMissionTopic.name, kEventTopic.qos};
  CHECK_THROWS_WITH(MakeReader(*bus, events_on_mission_topic),
                    Contains("topic 'vf_mission' carries vfleet::wire::Mission, not vfleet::wire::Event"));
}

TEST_CASE("every topic crosses from another process to this one", "[transport][bus][integration]") {
  auto bus = MakeBus("expect-all");
  SampleReaders readers(*bus, Topics::kAll);
  PeerProcess peer(kPeer, {"publish", std::to_string(TestDomainId()), "all"});
  REQUIRE(readers.WaitMatched(*bus, Clock::now() + kPatience));
  peer.Send("go");
  const bool all = readers.WaitAll(*bus, Clock::now() + kPatience);
  peer.Release();
  const int status = peer.Finish(std::chrono::seconds(10));
  INFO("peer output: " << peer.output());
  CHECK(readers.missing().empty());
  CHECK(all);
  CHECK(readers.rejected() == 0);
  CHECK(status == 0);
}

TEST_CASE("every topic crosses from this process to another one", "[transport][bus][integration]") {
  auto bus = MakeBus("publish-all");
  SampleWriters writers(*bus, Topics::kAll);
  PeerProcess peer(kPeer, {"expect", std::to_string(TestDomainId()), "all"});
  INFO("peer output: " << peer.output());
  REQUIRE(peer.WaitForLine("ready", kPatience));  // its readers know our writers
  REQUIRE(writers.WaitMatched(*bus, Clock::now() + kPatience));
  CHECK(writers.WriteAll().empty());
  const int status = peer.Finish(kPatience);
  INFO("peer output: " << peer.output());
  CHECK(status == 0);
}

TEST_CASE("a process that joins late gets the Mission and every transient-local topic",
          "[transport][bus][integration]") {
  auto bus = MakeBus("late-joiner-source");
  SampleWriters writers(*bus, Topics::kTransientLocal);
  REQUIRE(writers.min_matched() == 0);  // written before anyone listens
  REQUIRE(writers.WriteAll().empty());
  PeerProcess peer(kPeer, {"expect", std::to_string(TestDomainId()), "transient-local"});
  const int status = peer.Finish(kPatience);
  INFO("peer output: " << peer.output());
  CHECK(status == 0);
  CHECK_THAT(peer.output(), Contains("received all"));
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

// A raw Fast DDS writer (as another vendor or a broken peer would be) sending an enumerator the
// IDL does not have: the bus must count the sample in rejected() and not deliver it.
TEST_CASE("a received sample with an out-of-range enumerator is rejected and counted",
          "[transport][bus][integration]") {
  namespace dds = eprosima::fastdds::dds;
  auto bus = MakeBus("rejects");
  auto reader = MakeReader(*bus, kBoatStatusTopic);

  auto loaded = fastdds::LoadProfile(fastdds::ResolveProfilePath(BusOptions{}));
  REQUIRE(loaded.ok());
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipant* raw = factory->create_participant(TestDomainId(), loaded->qos);
  REQUIRE(raw != nullptr);
  dds::TypeSupport type(new wire::BoatStatusPubSubType());
  REQUIRE(type.register_type(raw) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  dds::Topic* topic =
      raw->create_topic(std::string(kBoatStatusTopic.name), type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  dds::Publisher* publisher = raw->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  REQUIRE((topic != nullptr && publisher != nullptr));
  dds::DataWriter* writer =
      publisher->create_datawriter(topic, fastdds::MakeWriterQos(kBoatStatusTopic.qos, type->m_typeSize));
  REQUIRE(writer != nullptr);

  REQUIRE(WaitUntil(
      *bus,
      [&] {
        dds::PublicationMatchedStatus matched;
        return reader->matched_writers() > 0 &&
               writer->get_publication_matched_status(matched) ==
                   eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK &&
               matched.current_count > 0;
      },
      Clock::now() + kPatience));
  wire::BoatStatus bad = *fastdds::ToWire(SampleBoatStatus());
  bad.mode(static_cast<wire::BoatMode>(9));
  wire::BoatStatus good = *fastdds::ToWire(SampleBoatStatus());
  good.vehicle_id("boat-08");  // another instance: KEEP_LAST 1 must not replace the bad one
  REQUIRE(writer->write(&bad));
  REQUIRE(writer->write(&good));

  std::vector<msgs::BoatStatus> delivered;
  const bool both = WaitUntil(
      *bus,
      [&] {
        for (auto& s : reader->Take()) delivered.push_back(s);
        return !delivered.empty() && reader->rejected() >= 1;
      },
      Clock::now() + kPatience);
  CHECK(both);
  REQUIRE(delivered.size() == 1);
  CHECK(delivered.front().vehicle_id == "boat-08");
  CHECK(reader->rejected() == 1);

  CHECK(raw->delete_contained_entities() == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
  CHECK(factory->delete_participant(raw) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK);
}

// A fleet of 30+ boats plus services shares one host: with Fast DDS's default initial peers
// range (4) the 5th participant would never be found (shared/dds-notes.md §1.1).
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
  while (count < kBoats && Clock::now() < deadline) {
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
