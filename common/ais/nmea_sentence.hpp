#pragma once
// One line of an AIS feed parsed into its NMEA 0183 fields:
//
//   [\tag block*hh\]!ccVDM,count,number,sequence,channel,payload,fill*hh[,receiver metadata]
//
// Nothing is decoded here beyond the sentence structure; the payload is checked to be valid
// six-bit armour so that a bad character is blamed on its own line, not on a later fragment.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/ais/tag_block.hpp"
#include "common/core/result.hpp"

namespace vfleet::ais {

// Longer lines are rejected before any parsing (a sentence is at most 82 characters; tag blocks
// and receiver metadata add a few dozen).
inline constexpr std::size_t kMaxLineLength = 1024;

// What some receivers append after the checksum, comma separated. USCG NAIS style
// ",s123,d-045,T12.3,x1,r003669945,1234567890": 'r' or 'b' names the station, the last field is
// the receive time in UNIX seconds. Other fields are kept only as text.
struct ReceiverMetadata {
  std::string text;  // everything after "*hh,", verbatim
  std::optional<std::string> station;
  std::optional<std::int64_t> unix_time;
};

struct Sentence {
  std::string talker;  // "AI", "AB", "BS", ...: any two upper-case letters
  bool own_ship = false;  // VDO (our own transponder) rather than VDM
  int fragment_count = 1;  // 1..9
  int fragment_number = 1;  // 1..fragment_count
  std::optional<int> sequence_id;  // 0..9; ties the fragments of one message together
  char channel = '\0';  // 'A', 'B', '1', '2' (aliases some receivers use), or '\0' if empty
  std::string payload;  // six-bit armoured characters, validated
  int fill_bits = 0;  // 0..5
  std::optional<TagBlock> tag_block;
  std::optional<ReceiverMetadata> metadata;
};

// Errors name the field at fault in Error::where: "line" (too long, not printable ASCII), "sentence", "tag block", "checksum",
// "after checksum", "fragment count", "fragment number", "sequence id", "channel", "payload",
// "fill bits".
Result<Sentence> ParseSentence(std::string_view line);

// True for '0'..'W' and '`'..'w', the 64 characters of the AIS six-bit armour.
bool IsArmourCharacter(char c) noexcept;

}  // namespace vfleet::ais
