#pragma once
// NMEA 4.0 tag blocks: the "\s:station,c:1418169601*55\" prefix some receivers and aggregators put
// before a sentence to say who heard it and when.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "common/core/result.hpp"

namespace vfleet::ais {

struct TagBlock {
  std::optional<std::string> source;          // s: receiving station
  std::optional<std::int64_t> unix_time;      // c: as transmitted (seconds in NMEA 4.0; a few
                                              //    feeds send milliseconds, so no conversion)
  std::optional<std::string> destination;     // d:
  std::optional<std::int64_t> line_count;     // n:
  std::optional<std::int64_t> relative_time;  // r:
  std::optional<std::string> text;            // t:
  struct Group {
    int sentence = 0;  // this sentence's place in the group, 1-based
    int total = 0;
    std::int64_t id = 0;
  };
  std::optional<Group> group;  // g: sentence-total-id
};

// `content` is everything between the two backslashes, checksum included, e.g.
// "s:rORBCOMM104,q:u,c:1418172113*55". Unknown parameter codes (vendors add their own, such as
// ORBCOMM's q: and T:) are accepted and ignored.
Result<TagBlock> ParseTagBlock(std::string_view content);

}  // namespace vfleet::ais
