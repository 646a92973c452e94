#include "common/ais/reassembler.hpp"

#include <algorithm>
#include <utility>

namespace vfleet::ais {
namespace {

constexpr const char* kWhere = "fragment";

std::string Channel(char c) { return c == '\0' ? std::string("no channel") : std::string("channel ") + c; }

std::string Sequence(const std::optional<int>& seq) {
  return seq ? "sequence " + std::to_string(*seq) : std::string("no sequence id");
}

std::string Fragments(int received, int count) {
  return std::to_string(received) + " of " + std::to_string(count) + " fragments received";
}

SentenceOrigin OriginOf(const Sentence& s) {
  return SentenceOrigin{s.talker, s.own_ship, s.channel, s.sequence_id, s.tag_block, s.metadata};
}

}  // namespace

std::string DescribeFragment(const Sentence& s) {
  return "fragment " + std::to_string(s.fragment_number) + "/" + std::to_string(s.fragment_count) +
         " (" + Sequence(s.sequence_id) + ", " + Channel(s.channel) + ")";
}

Reassembler::Reassembler(ReassemblyLimits limits) : limits_(limits) {}

void Reassembler::Discard(std::map<Key, Partial>::iterator it, const std::string& why, Rejections& out) {
  const Partial& p = it->second;
  for (std::size_t i = 0; i < p.lines.size(); ++i) {
    out.push_back({p.lines[i], Error{kWhere, "fragment " + std::to_string(i + 1) + "/" +
                                                 std::to_string(p.count) + " (" +
                                                 Sequence(p.origin.sequence_id) + ", " +
                                                 Channel(p.origin.channel) + ") discarded: " + why}});
  }
  pending_.erase(it);
}

void Reassembler::Expire(std::uint64_t now_ns, Rejections& out) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    auto next = std::next(it);
    const Partial& p = it->second;
    // A clock that steps back counts as no time elapsed.
    const std::uint64_t age_ns = now_ns > p.first_ns ? now_ns - p.first_ns : 0;
    // Sentences strictly between its latest fragment and the one being added now.
    const std::uint64_t between = sentences_ - p.last_sentence - 1;
    if (age_ns > limits_.timeout_ns) {
      Discard(it, "incomplete after " + std::to_string(age_ns / 1'000'000) + " ms (" +
                      Fragments(p.received, p.count) + ")",
              out);
    } else if (between > limits_.max_sentences_between) {
      Discard(it, "incomplete after " + std::to_string(between) + " further sentences (" +
                      Fragments(p.received, p.count) + ")",
              out);
    }
    it = next;
  }
}

Reassembler::Output Reassembler::Add(const Sentence& s, std::size_t line, std::uint64_t received_ns) {
  Output out;
  ++sentences_;
  Expire(received_ns, out.rejections);

  if (s.fragment_count == 1) {
    out.message = AssembledPayload{s.payload, s.fill_bits, {line}, OriginOf(s), received_ns};
    return out;
  }

  const Key key{s.talker, s.own_ship, s.channel, s.sequence_id.value_or(-1)};
  auto it = pending_.find(key);

  if (s.fragment_number == 1) {
    if (it != pending_.end()) {
      Discard(it, "a new fragment 1 with the same sequence id arrived on line " + std::to_string(line) +
                      " (" + Fragments(it->second.received, it->second.count) + ")",
              out.rejections);
    }
    if (pending_.size() >= limits_.max_pending) {
      auto oldest = std::min_element(pending_.begin(), pending_.end(), [](const auto& a, const auto& b) {
        return a.second.serial < b.second.serial;
      });
      Discard(oldest, "more than " + std::to_string(limits_.max_pending) + " incomplete messages pending",
              out.rejections);
    }
    Partial p;
    p.count = s.fragment_count;
    p.received = 1;
    p.payload = s.payload;
    p.lines = {line};
    p.origin = OriginOf(s);
    p.first_ns = received_ns;
    p.serial = ++serial_;
    p.last_sentence = sentences_;
    pending_.emplace(key, std::move(p));
    return out;
  }

  if (it == pending_.end()) {
    out.rejections.push_back({line, Error{kWhere, DescribeFragment(s) + " has no fragment 1 before it"}});
    return out;
  }
  Partial& p = it->second;
  if (s.fragment_count != p.count || s.fragment_number != p.received + 1) {
    const std::string expected = std::to_string(p.received + 1) + "/" + std::to_string(p.count);
    Discard(it, "fragment " + std::to_string(s.fragment_number) + "/" + std::to_string(s.fragment_count) +
                    " arrived on line " + std::to_string(line) + " where " + expected + " was expected",
            out.rejections);
    out.rejections.push_back({line, Error{kWhere, DescribeFragment(s) + " arrived where " + expected +
                                                      " was expected"}});
    return out;
  }

  p.payload += s.payload;
  p.lines.push_back(line);
  ++p.received;
  p.last_sentence = sentences_;
  if (!p.origin.tag_block) p.origin.tag_block = s.tag_block;
  if (!p.origin.metadata) p.origin.metadata = s.metadata;
  if (p.received == p.count) {
    // Only the last fragment's fill bits count: earlier ones end on whole characters.
    out.message = AssembledPayload{std::move(p.payload), s.fill_bits, std::move(p.lines),
                                   std::move(p.origin), received_ns};
    pending_.erase(it);
  }
  return out;
}

Rejections Reassembler::Flush() {
  Rejections out;
  // Report in line order, as a reader of the log expects.
  std::vector<std::map<Key, Partial>::iterator> all;
  for (auto it = pending_.begin(); it != pending_.end(); ++it) all.push_back(it);
  std::sort(all.begin(), all.end(), [](auto a, auto b) { return a->second.serial < b->second.serial; });
  for (auto it : all) {
    Discard(it, "message incomplete at end of input (" + Fragments(it->second.received, it->second.count) + ")",
            out);
  }
  return out;
}

}  // namespace vfleet::ais
