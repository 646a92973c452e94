#pragma once
// Wind and SimClock: what physics tells everyone about the world and its time.

#include "common/core/error.hpp"
#include "common/core/result.hpp"
#include "common/msgs/messages.hpp"
#include "common/transport/cyclonedds/wire_arena.hpp"
#include "vfleet_wire_c/vfleet.h"

namespace vfleet::transport::cyclonedds {

// ToWire fills `out` (pointing into `arena`) and returns every problem; empty: ready to write.
Errors ToWire(const msgs::Wind& in, vfleet_wire_Wind& out, WireArena& arena);
Result<msgs::Wind> FromWire(const vfleet_wire_Wind& in);

Errors ToWire(const msgs::SimClock& in, vfleet_wire_SimClock& out, WireArena& arena);
Result<msgs::SimClock> FromWire(const vfleet_wire_SimClock& in);

}  // namespace vfleet::transport::cyclonedds
