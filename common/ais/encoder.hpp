#pragma once
// The other direction: messages into AIVDM sentences, as a transponder sends them, for the
// traffic simulator (traffic.hpp) and for tools that feed a receiver. Fields follow ITU-R
// M.1371's layouts, the same offsets the decoders read; unknown values (std::nullopt) go out as
// the "not available" codes. Text fields take six-bit ASCII: lower case is sent upper case, as
// transponders do, and any other character outside the table as '?'.

#include <string>
#include <string_view>
#include <vector>

#include "common/ais/messages/class_a_position.hpp"
#include "common/ais/messages/class_b_position.hpp"
#include "common/ais/messages/class_b_static.hpp"
#include "common/ais/messages/static_voyage.hpp"

namespace vfleet::ais {

// A message's bits in armour characters, with the fill bits that complete the last one.
struct Payload {
  std::string armoured;
  int fill_bits = 0;
};

Payload Encode(const ClassAPositionReport& m);  // types 1-3: header.type says which
Payload Encode(const StaticVoyageData& m);      // type 5
Payload Encode(const ClassBPositionReport& m);  // type 18
Payload Encode(const ClassBStaticA& m);         // type 24 part A
Payload Encode(const ClassBStaticB& m);         // type 24 part B

// The payload as `!<talker>VDM` sentences of at most 60 armour characters each, checksummed; a
// message that takes more than one sentence carries the sequential message id `sequence` (0-9).
std::vector<std::string> ToSentences(const Payload& payload, char channel = 'A', int sequence = 0,
                                     std::string_view talker = "AI");

}  // namespace vfleet::ais
