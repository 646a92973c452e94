#pragma once
// Joins the fragments of multi-sentence AIS messages (type 5 always takes two sentences).
//
// Fragments belong together when they share talker, VDM/VDO, channel and sequence id, and must
// arrive in order, 1 to N. (Not the receiving station: NMEA 4.0 sentence groups name it only in
// the tag block of their first sentence.) Fragments of different messages may interleave.
// Everything that cannot become a message is reported, one Rejection per line: an orphan (a
// fragment n > 1 with nothing before it), a gap or a count mismatch, a message superseded by a new
// fragment 1, one that waited too long (time or further sentences), one evicted because too many
// were pending, and, at Flush(), whatever is still incomplete.
//
// Out-of-order fragments are not re-sorted: sequence ids are reused every few seconds, and a stale
// fragment glued to a new one would make a well-formed but wrong message.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "common/ais/nmea_sentence.hpp"
#include "common/ais/rejection.hpp"

namespace vfleet::ais {

struct ReassemblyLimits {
  std::uint64_t timeout_ns = 10'000'000'000;  // from the first fragment to the last
  std::size_t max_sentences_between = 40;     // other sentences tolerated between two fragments
  std::size_t max_pending = 32;               // incomplete messages held at once
};

// Where a message came from, taken from its first fragment (tag block and metadata from the first
// fragment that has one).
struct SentenceOrigin {
  std::string talker;
  bool own_ship = false;
  char channel = '\0';
  std::optional<int> sequence_id;
  std::optional<TagBlock> tag_block;
  std::optional<ReceiverMetadata> metadata;
};

struct AssembledPayload {
  std::string payload;  // armoured characters of all fragments, in order
  int fill_bits = 0;    // of the last fragment
  std::vector<std::size_t> lines;
  SentenceOrigin origin;
  std::uint64_t received_ns = 0;  // when the last fragment arrived
};

class Reassembler {
 public:
  explicit Reassembler(ReassemblyLimits limits = {});

  struct Output {
    std::optional<AssembledPayload> message;
    Rejections rejections;
  };

  // `line` and `received_ns` are the caller's (line number, monotonic time); they are echoed in
  // the output and used for the limits. Single-fragment sentences pass straight through.
  Output Add(const Sentence& sentence, std::size_t line, std::uint64_t received_ns);

  // Ends the input: every incomplete message is rejected.
  Rejections Flush();

  std::size_t pending() const noexcept { return pending_.size(); }
  const ReassemblyLimits& limits() const noexcept { return limits_; }

 private:
  // talker, own ship, channel, sequence id (-1 if none)
  using Key = std::tuple<std::string, bool, char, int>;
  struct Partial {
    int count = 0;
    int received = 0;
    std::string payload;
    std::vector<std::size_t> lines;
    SentenceOrigin origin;
    std::uint64_t first_ns = 0;
    std::uint64_t serial = 0;       // order of arrival, for eviction
    std::uint64_t last_sentence = 0;  // sentence counter at the latest fragment
  };

  void Expire(std::uint64_t now_ns, Rejections& out);
  void Discard(std::map<Key, Partial>::iterator it, const std::string& why, Rejections& out);

  ReassemblyLimits limits_;
  std::map<Key, Partial> pending_;
  std::uint64_t sentences_ = 0;
  std::uint64_t serial_ = 0;
};

// "fragment 1/2 (sequence 3, channel A)": how reports name a fragment.
std::string DescribeFragment(const Sentence& sentence);

}  // namespace vfleet::ais
