#pragma once
// A line the decoder could not use, and why. `error.where` names the part of the line at fault
// ("checksum", "tag block", "fragment", "message type 5", ...) so that reports can be grouped by
// cause; `error.message` says what is wrong with it.

#include <cstddef>
#include <vector>

#include "common/core/error.hpp"

namespace vfleet::ais {

struct Rejection {
  std::size_t line = 0;  // 1-based line number given by the caller
  Error error;
};

using Rejections = std::vector<Rejection>;

}  // namespace vfleet::ais
