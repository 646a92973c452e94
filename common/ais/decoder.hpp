#pragma once
// The whole pipeline for a stream of lines: sentence -> reassembly -> de-armouring -> message.
// Feed it one line at a time; every line ends up in exactly one place: part of a decoded message,
// part of a skipped message (a type not decoded here), a rejection with its reason, or ignored as
// blank or a '#' comment. Nothing in here throws on bad input.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/ais/message.hpp"
#include "common/ais/reassembler.hpp"
#include "common/ais/rejection.hpp"

namespace vfleet::ais {

// Where a message came from.
struct Provenance {
  std::vector<std::size_t> lines;  // of all its fragments, in order
  std::string talker;
  bool own_ship = false;  // VDO: our own transponder's report
  char channel = '\0';
  std::optional<std::string> source;     // tag block s:, else a USCG-style 'r'/'b' station
  std::optional<std::int64_t> unix_time;  // tag block c:, else the USCG-style trailing time
  std::uint64_t received_ns = 0;          // the caller's clock, at the last fragment
};

struct DecodedMessage {
  Message message;
  Provenance provenance;
};

struct SkippedMessage {
  MessageHeader header;
  std::vector<std::size_t> lines;
};

struct FeedResult {
  std::vector<DecodedMessage> messages;  // supported types only
  std::vector<SkippedMessage> skipped;
  Rejections rejections;
};

// Orders type labels as numbers, then by part: "1" < "2" < "5" < "18" < "24A" < "24B".
struct TypeLabelLess {
  bool operator()(const std::string& a, const std::string& b) const;
};

struct DecoderStatistics {
  std::size_t lines = 0;
  std::size_t ignored_lines = 0;  // blank or '#' comments
  std::size_t sentences = 0;      // lines accepted as AIS sentences
  std::size_t messages = 0;       // decoded, of a supported type
  std::size_t skipped = 0;        // decoded header, type not supported
  std::size_t rejected_lines = 0;
  std::map<std::string, std::size_t, TypeLabelLess> decoded_by_type;
  std::map<int, std::size_t> skipped_by_type;
  std::map<std::string, std::size_t> rejected_by_cause;  // Error::where -> lines
};

class Decoder {
 public:
  explicit Decoder(ReassemblyLimits limits = {});

  // `line_number` is only echoed in reports; `received_ns` is a monotonic clock used for the
  // reassembly timeout.
  FeedResult Feed(std::string_view line, std::size_t line_number, std::uint64_t received_ns);

  // End of input: fragments still waiting are rejected.
  FeedResult Finish();

  const DecoderStatistics& statistics() const noexcept { return stats_; }

 private:
  void Record(FeedResult& result, Rejections rejections);
  void DecodeAssembled(AssembledPayload assembled, FeedResult& result);

  Reassembler reassembler_;
  DecoderStatistics stats_;
};

}  // namespace vfleet::ais
