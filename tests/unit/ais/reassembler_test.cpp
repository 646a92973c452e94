#include <catch2/catch.hpp>

#include <set>

#include "common/ais/reassembler.hpp"

using namespace vfleet::ais;

namespace {

Sentence Fragment(int count, int number, std::optional<int> seq, char channel, std::string payload,
                  int fill = 0) {
  Sentence s;
  s.talker = "AI";
  s.fragment_count = count;
  s.fragment_number = number;
  s.sequence_id = seq;
  s.channel = channel;
  s.payload = std::move(payload);
  s.fill_bits = fill;
  return s;
}

std::set<std::size_t> LinesOf(const Rejections& r) {
  std::set<std::size_t> out;
  for (const auto& x : r) out.insert(x.line);
  return out;
}

constexpr std::uint64_t kSecond = 1'000'000'000;

}  // namespace

TEST_CASE("Single-fragment sentences pass straight through") {
  Reassembler r;
  const auto out = r.Add(Fragment(1, 1, std::nullopt, 'A', "15RT", 2), 7, 0);
  REQUIRE(out.message);
  CHECK(out.message->payload == "15RT");
  CHECK(out.message->fill_bits == 2);
  CHECK(out.message->lines == std::vector<std::size_t>{7});
  CHECK(out.rejections.empty());
  CHECK(r.pending() == 0);
}

TEST_CASE("Fragments in order join, with the last fragment's fill bits") {
  Reassembler r;
  CHECK_FALSE(r.Add(Fragment(3, 1, 4, 'B', "AAA"), 1, 0).message);
  CHECK_FALSE(r.Add(Fragment(3, 2, 4, 'B', "BBB"), 2, 0).message);
  CHECK(r.pending() == 1);
  const auto out = r.Add(Fragment(3, 3, 4, 'B', "CC", 2), 3, 5);
  REQUIRE(out.message);
  CHECK(out.message->payload == "AAABBBCC");
  CHECK(out.message->fill_bits == 2);
  CHECK(out.message->lines == std::vector<std::size_t>{1, 2, 3});
  CHECK(out.message->origin.channel == 'B');
  CHECK(out.message->origin.sequence_id == std::optional<int>(4));
  CHECK(out.message->received_ns == 5);
  CHECK(r.pending() == 0);
  CHECK(r.Flush().empty());
}

TEST_CASE("Interleaved messages are kept apart by sequence id and by channel") {
  Reassembler r;
  r.Add(Fragment(2, 1, 6, 'B', "B6"), 1, 0);
  r.Add(Fragment(2, 1, 2, 'A', "A2"), 2, 0);
  r.Add(Fragment(2, 1, 2, 'B', "B2"), 3, 0);  // same id, other channel
  const auto a2 = r.Add(Fragment(2, 2, 2, 'A', "a2"), 4, 0);
  const auto b6 = r.Add(Fragment(2, 2, 6, 'B', "b6"), 5, 0);
  const auto b2 = r.Add(Fragment(2, 2, 2, 'B', "b2"), 6, 0);
  REQUIRE(a2.message);
  REQUIRE(b6.message);
  REQUIRE(b2.message);
  CHECK(a2.message->payload == "A2a2");
  CHECK(b6.message->payload == "B6b6");
  CHECK(b2.message->payload == "B2b2");
  CHECK(b6.message->lines == std::vector<std::size_t>{1, 5});
}

TEST_CASE("A fragment without its predecessors is an orphan") {
  Reassembler r;
  const auto out = r.Add(Fragment(2, 2, 3, 'A', "XX"), 9, 0);
  CHECK_FALSE(out.message);
  REQUIRE(out.rejections.size() == 1);
  CHECK(out.rejections[0].line == 9);
  CHECK(out.rejections[0].error.where == "fragment");
  CHECK(out.rejections[0].error.message.find("no fragment 1") != std::string::npos);
  CHECK(r.pending() == 0);
}

TEST_CASE("Out-of-order fragments are not re-sorted") {
  Reassembler r;
  CHECK(LinesOf(r.Add(Fragment(2, 2, 1, 'A', "second"), 1, 0).rejections) == std::set<std::size_t>{1});
  const auto first = r.Add(Fragment(2, 1, 1, 'A', "first"), 2, 0);
  CHECK_FALSE(first.message);
  CHECK(first.rejections.empty());
  // The first fragment now waits for a second that never comes.
  const auto end = r.Flush();
  CHECK(LinesOf(end) == std::set<std::size_t>{2});
  CHECK(end[0].error.message.find("end of input") != std::string::npos);
}

TEST_CASE("A gap in the numbering drops the message and the late fragment") {
  Reassembler r;
  r.Add(Fragment(3, 1, 0, 'A', "one"), 1, 0);
  const auto out = r.Add(Fragment(3, 3, 0, 'A', "three"), 2, 0);
  CHECK_FALSE(out.message);
  CHECK(LinesOf(out.rejections) == std::set<std::size_t>{1, 2});
  CHECK(r.pending() == 0);
}

TEST_CASE("A fragment count that changes mid-message drops both") {
  Reassembler r;
  r.Add(Fragment(2, 1, 5, 'A', "one"), 1, 0);
  const auto out = r.Add(Fragment(3, 2, 5, 'A', "two"), 2, 0);
  CHECK_FALSE(out.message);
  CHECK(LinesOf(out.rejections) == std::set<std::size_t>{1, 2});
}

TEST_CASE("A new fragment 1 supersedes the incomplete message with the same id") {
  Reassembler r;
  r.Add(Fragment(2, 1, 8, 'A', "old"), 1, 0);
  const auto restart = r.Add(Fragment(2, 1, 8, 'A', "new"), 2, 0);
  CHECK(LinesOf(restart.rejections) == std::set<std::size_t>{1});
  CHECK(restart.rejections[0].error.message.find("line 2") != std::string::npos);
  const auto done = r.Add(Fragment(2, 2, 8, 'A', "end"), 3, 0);
  REQUIRE(done.message);
  CHECK(done.message->payload == "newend");
  CHECK(done.message->lines == std::vector<std::size_t>{2, 3});
}

TEST_CASE("An incomplete message times out on the caller's clock") {
  ReassemblyLimits limits;
  limits.timeout_ns = 2 * kSecond;
  Reassembler r(limits);
  r.Add(Fragment(2, 1, 1, 'A', "one"), 1, 10 * kSecond);
  // Not yet: 2 s exactly is still in time.
  CHECK(r.Add(Fragment(1, 1, std::nullopt, 'B', "x"), 2, 12 * kSecond).rejections.empty());
  CHECK(r.pending() == 1);
  const auto late = r.Add(Fragment(2, 2, 1, 'A', "two"), 3, 12 * kSecond + 1);
  CHECK_FALSE(late.message);
  // The waiting fragment expires first, so the late one is an orphan: both lines reported.
  CHECK(LinesOf(late.rejections) == std::set<std::size_t>{1, 3});
  CHECK(late.rejections[0].error.message.find("incomplete after 2000 ms") != std::string::npos);
}

TEST_CASE("A clock that steps back does not expire anything") {
  ReassemblyLimits limits;
  limits.timeout_ns = kSecond;
  Reassembler r(limits);
  r.Add(Fragment(2, 1, 1, 'A', "one"), 1, 100 * kSecond);
  CHECK(r.Add(Fragment(2, 2, 1, 'A', "two"), 2, 3 * kSecond).message);
}

TEST_CASE("An incomplete message expires after too many other sentences") {
  ReassemblyLimits limits;
  limits.max_sentences_between = 3;
  Reassembler r(limits);
  r.Add(Fragment(2, 1, 1, 'A', "one"), 1, 0);
  // Lines 2-4 are three sentences in between: a fragment 2 on line 5 would still be in time.
  for (std::size_t line = 2; line <= 5; ++line) {
    CHECK(r.Add(Fragment(1, 1, std::nullopt, 'B', "x"), line, 0).rejections.empty());
  }
  const auto out = r.Add(Fragment(1, 1, std::nullopt, 'B', "x"), 6, 0);
  CHECK(LinesOf(out.rejections) == std::set<std::size_t>{1});
  CHECK(out.rejections[0].error.message.find("after 4 further sentences") != std::string::npos);
  CHECK(r.pending() == 0);
}

TEST_CASE("The number of pending messages is bounded, the oldest is evicted") {
  ReassemblyLimits limits;
  limits.max_pending = 2;
  Reassembler r(limits);
  r.Add(Fragment(2, 1, 0, 'A', "a"), 1, 0);
  r.Add(Fragment(2, 1, 1, 'A', "b"), 2, 0);
  const auto third = r.Add(Fragment(2, 1, 2, 'A', "c"), 3, 0);
  CHECK(r.pending() == 2);
  CHECK(LinesOf(third.rejections) == std::set<std::size_t>{1});
  CHECK(third.rejections[0].error.message.find("more than 2") != std::string::npos);
  CHECK(r.Add(Fragment(2, 2, 1, 'A', "B"), 4, 0).message);
  CHECK(r.Add(Fragment(2, 2, 2, 'A', "C"), 5, 0).message);
  // Line 1's message is gone: its second fragment is now an orphan.
  CHECK(LinesOf(r.Add(Fragment(2, 2, 0, 'A', "A"), 6, 0).rejections) == std::set<std::size_t>{6});
}

TEST_CASE("Flush reports every waiting fragment once, oldest first") {
  Reassembler r;
  r.Add(Fragment(3, 1, 1, 'A', "a"), 10, 0);
  r.Add(Fragment(3, 2, 1, 'A', "b"), 11, 0);
  r.Add(Fragment(2, 1, 2, 'B', "c"), 12, 0);
  const auto out = r.Flush();
  REQUIRE(out.size() == 3);
  CHECK(out[0].line == 10);
  CHECK(out[1].line == 11);
  CHECK(out[2].line == 12);
  CHECK(out[1].error.message.find("2 of 3 fragments") != std::string::npos);
  CHECK(r.pending() == 0);
}

TEST_CASE("Tag block and metadata come from the first fragment that has them") {
  Reassembler r;
  Sentence first = Fragment(2, 1, 3, 'A', "aa");
  TagBlock tag;
  tag.source = "station-1";
  first.tag_block = tag;
  Sentence second = Fragment(2, 2, 3, 'A', "bb");
  ReceiverMetadata meta;
  meta.station = "uscg";
  second.metadata = meta;
  r.Add(first, 1, 0);
  const auto out = r.Add(second, 2, 0);
  REQUIRE(out.message);
  REQUIRE(out.message->origin.tag_block);
  CHECK(out.message->origin.tag_block->source == std::optional<std::string>("station-1"));
  REQUIRE(out.message->origin.metadata);
  CHECK(out.message->origin.metadata->station == std::optional<std::string>("uscg"));
}

TEST_CASE("Own-ship and other-ship fragments never mix") {
  Reassembler r;
  Sentence vdo = Fragment(2, 1, 1, 'A', "own");
  vdo.own_ship = true;
  r.Add(vdo, 1, 0);
  CHECK_FALSE(r.Add(Fragment(2, 2, 1, 'A', "other"), 2, 0).message);
}
