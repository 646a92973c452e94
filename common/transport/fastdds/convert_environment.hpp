#pragma once
// Wind and SimClock: what physics tells everyone about the world and its time.

#include "common/core/result.hpp"
#include "common/msgs/messages.hpp"
#include "vfleet_wire/vfleet.h"

namespace vfleet::transport::fastdds {

Result<wire::Wind> ToWire(const msgs::Wind& in);
Result<msgs::Wind> FromWire(const wire::Wind& in);

Result<wire::SimClock> ToWire(const msgs::SimClock& in);
Result<msgs::SimClock> FromWire(const wire::SimClock& in);

}  // namespace vfleet::transport::fastdds
