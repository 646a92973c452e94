#pragma once
// The bus cases that need a second process (transport_peer): run against this build's peer in
// bus_test.cpp and against the other backend's build in interop_test.cpp, so both directions
// of every topic are checked within a vendor and across vendors with the same code.

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "tests/unit/transport/bus_test_support.hpp"
#include "tests/support/peer_process.hpp"
#include "tests/support/sample_messages.hpp"
#include "tests/unit/transport/topic_exchange.hpp"

namespace vfleet::transport::test {

// The peer publishes one sample of every topic; this process must receive each, unchanged.
inline void ExpectEveryTopicFrom(const std::string& peer_program) {
  auto bus = MakeBus("expect-all");
  SampleReaders readers(*bus, Topics::kAll);
  PeerProcess peer(peer_program, {"publish", std::to_string(TestDomainId()), "all"});
  const bool matched = readers.WaitMatched(*bus, Clock::now() + kPatience);
  if (matched) peer.Send("go");
  const bool all = matched && readers.WaitAll(*bus, Clock::now() + kPatience);
  peer.Release();
  const int status = peer.Finish(std::chrono::seconds(10));
  INFO("peer output: " << peer.output());
  REQUIRE(matched);
  CHECK(readers.missing().empty());
  CHECK(all);
  CHECK(readers.rejected() == 0);
  CHECK(status == 0);
}

// This process publishes one sample of every topic; the peer must receive each (its exit code).
inline void PublishEveryTopicTo(const std::string& peer_program) {
  auto bus = MakeBus("publish-all");
  SampleWriters writers(*bus, Topics::kAll);
  PeerProcess peer(peer_program, {"expect", std::to_string(TestDomainId()), "all"});
  const bool ready = peer.WaitForLine("ready", kPatience);  // its readers know our writers
  const bool matched = ready && writers.WaitMatched(*bus, Clock::now() + kPatience);
  if (matched) CHECK(writers.WriteAll().empty());
  const int status = peer.Finish(kPatience);
  INFO("peer output: " << peer.output());
  REQUIRE(ready);
  REQUIRE(matched);
  CHECK(status == 0);
}

// This process writes the transient-local topics before the peer exists; the peer gets them all.
inline void LateJoinerGetsTransientLocal(const std::string& peer_program) {
  auto bus = MakeBus("late-joiner-source");
  SampleWriters writers(*bus, Topics::kTransientLocal);
  REQUIRE(writers.min_matched() == 0);  // written before anyone listens
  REQUIRE(writers.WriteAll().empty());
  PeerProcess peer(peer_program, {"expect", std::to_string(TestDomainId()), "transient-local"});
  const int status = peer.Finish(kPatience);
  INFO("peer output: " << peer.output());
  CHECK(status == 0);
  CHECK_THAT(peer.output(), Catch::Matchers::Contains("received all"));
}

// The peer writes the transient-local topics and only then does this process join.
inline void JoinLateToPeersTransientLocal(const std::string& peer_program) {
  PeerProcess peer(peer_program, {"offer", std::to_string(TestDomainId()), "transient-local"});
  const bool published = peer.WaitForLine("published", kPatience);
  INFO("peer output: " << peer.output());
  REQUIRE(published);
  auto bus = MakeBus("late-joiner");
  SampleReaders readers(*bus, Topics::kTransientLocal);
  const bool all = readers.WaitAll(*bus, Clock::now() + kPatience);
  peer.Release();
  const int status = peer.Finish(std::chrono::seconds(10));
  INFO("missing: " << readers.missing());
  CHECK(all);
  CHECK(readers.rejected() == 0);
  CHECK(status == 0);
}

// A Fast DDS peer (bad_sample_peer) sends a BoatStatus with an impossible mode, then a good one
// of another boat: only the good one may be delivered. Returns this reader's rejected() count
// (how the bad one was dropped differs by vendor: the caller checks it).
inline std::uint64_t OnlyTheGoodSampleArrives(const std::string& bad_sample_peer) {
  auto bus = MakeBus("rejects");
  auto reader = MakeReader(*bus, kBoatStatusTopic);
  PeerProcess peer(bad_sample_peer, {std::to_string(TestDomainId())});
  const bool published = peer.WaitForLine("published", kPatience);
  INFO("peer output: " << peer.output());
  REQUIRE(published);
  std::vector<msgs::BoatStatus> delivered;
  CHECK(WaitUntil(
      *bus,
      [&] {
        for (auto& s : reader->Take()) delivered.push_back(s);
        return !delivered.empty();  // the bad one, written first, was handled by then
      },
      Clock::now() + kPatience));
  peer.Release();
  CHECK(peer.Finish(std::chrono::seconds(10)) == 0);
  REQUIRE(delivered.size() == 1);
  CHECK(delivered.front().vehicle_id == "boat-08");
  return reader->rejected();
}

}  // namespace vfleet::transport::test
